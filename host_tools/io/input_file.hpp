#pragma once
/// Input files of the host tools: read whole, but never more than the format allows.
///
/// Every reader names the largest file its format can hold; a file beyond it (or a device
/// that never ends, such as /dev/zero) is refused after reading at most that many bytes plus
/// one, before anything is parsed or allocated from its contents.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mdptrack::io {

/// The largest file each format can hold (the readers' caps).
/// A model config or sub-config: a few hundred bytes of JSON in practice; 1 MiB leaves room
/// for inline sub-configs and comments-as-descriptions.
inline constexpr size_t kMaxConfigFileBytes = size_t{1} << 20;
/// A packed table set: at most 32 speeds of a 256 x 63 x 256 folded grid at 4 bits per state
/// (lib/table limits: kMaxGridX, kMaxFoldedRows, kMaxHeadings, kMaxTargetSpeeds) is 64 MiB;
/// 2 MiB more for the headers and indexes.
inline constexpr size_t kMaxTableFileBytes = size_t{66} << 20;
/// A CSV track: 1e6 rows of `t,x,y` at up to 64 bytes each.
inline constexpr size_t kMaxTrackFileBytes = size_t{64} << 20;

/// Reads the file at `path` whole. Refuses, with one line in *error naming the file and the
/// reason, a path that cannot be opened, a folder, a read error, or more than `max_bytes`
/// bytes (`what` names the format in that message, e.g. "table"). Never throws for I/O.
[[nodiscard]] std::optional<std::vector<uint8_t>> ReadFileBounded(const std::filesystem::path& path,
                                                                  size_t max_bytes,
                                                                  std::string_view what,
                                                                  std::string* error);

/// The same, as text.
[[nodiscard]] std::optional<std::string> ReadTextFileBounded(const std::filesystem::path& path,
                                                             size_t max_bytes,
                                                             std::string_view what,
                                                             std::string* error);

}  // namespace mdptrack::io
