#pragma once
/// Starting a helper program (gnuplot) without a shell: an argument vector, never a command
/// string, so no file or folder name is ever interpreted.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mdptrack::io {

/// The first executable file called `name` in the folders of $PATH, or nullopt.
[[nodiscard]] std::optional<std::filesystem::path> FindProgram(const std::string& name);

/// Runs argv[0] (looked up in $PATH) with the arguments argv[1..] in the working folder
/// `cwd` (the caller's when empty), stdin and stdout from /dev/null and stderr to /dev/null
/// when `quiet`. Waits for it; returns its exit status, or -1 when it could not be started or
/// did not exit normally.
[[nodiscard]] int RunProgram(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                             bool quiet);

}  // namespace mdptrack::io
