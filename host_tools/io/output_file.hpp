#pragma once
/// Output files of the host tools: checked before work starts, written whole or not at all.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace mdptrack::io {

/// One path named on a command line: the option that named it and the path.
struct NamedPath {
  std::string option;  ///< e.g. "--out-bin"
  std::filesystem::path path;
};

/// True when `a` and `b` name the same file: equal after std::filesystem::weakly_canonical
/// (so `./a`, `a` and `dir/../a` agree), or the same existing file (hard links).
[[nodiscard]] bool SamePath(const std::filesystem::path& a, const std::filesystem::path& b);

/// Refuses an output that is one of the inputs or another output. On a clash returns false and
/// sets *error to one line naming both options, e.g.
/// "--out-bin v.policy is the same file as --policy v.policy".
[[nodiscard]] bool CheckDistinctOutputs(const std::vector<NamedPath>& inputs,
                                        const std::vector<NamedPath>& outputs, std::string* error);

/// Checks, before any long work, that a file can be written at `path`: its folder exists and
/// is writable, and `path` is not a folder. Returns false and sets *error otherwise.
[[nodiscard]] bool CheckWritableFile(const std::filesystem::path& path, std::string* error);

/// Creates the folder `dir` (and its parents) when missing and checks that it is writable.
[[nodiscard]] bool PrepareOutputFolder(const std::filesystem::path& dir, std::string* error);

/// Writes a file whole or not at all: `produce` writes the content to a temporary file in the
/// folder of `path`; only when it returns true and every write, flush and close succeeded is
/// the temporary renamed onto `path`. On any failure the temporary is removed, a file that was
/// at `path` is left as it was, and *error says what failed.
[[nodiscard]] bool WriteFileAtomically(const std::filesystem::path& path,
                                       const std::function<bool(std::ostream&)>& produce,
                                       std::string* error);

/// WriteFileAtomically with fixed content.
[[nodiscard]] bool WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes,
                                       std::string* error);

/// Flushes std::cout and stdout; false (with a line on stderr, prefixed by `tool`) when a reply
/// or a report line could not be written (e.g. stdout is a full disk or a closed pipe).
[[nodiscard]] bool FlushStandardOutput(const char* tool);

}  // namespace mdptrack::io
