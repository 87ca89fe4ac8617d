#pragma once
// Streams for the UTM-position tests (utm_positions_test.cpp, e2e_qemu_test.cpp): a closed-loop
// stream near the world origin with every position in whole mm, its exact shift, and a runner
// that pipes a stream through a guide process.
#include <cstdint>
#include <string>
#include <vector>

namespace mdptrack::e2e {

inline constexpr int64_t kUtmShiftMm = 5000000000LL;  ///< 5e6 m: a UTM northing.

/// The line with its positions in whole mm, shifted by shift_mm on both axes (exact: decimal
/// text in, decimal text out).
[[nodiscard]] std::string ShiftedLine(const std::string& line, int64_t shift_mm);

/// The cycloid flown closed loop (online; the firmware's parser and the host-built Tracker):
/// its request lines with positions in whole mm, dropouts included.
[[nodiscard]] std::vector<std::string> NearOriginStream();

/// Runs argv with `lines` on stdin (files under MDPTRACK_E2E_RECORD_DIR named by tag);
/// returns its stdout lines and sets *status to its exit code (-1 if it did not exit).
[[nodiscard]] std::vector<std::string> RunOnLines(const std::vector<std::string>& argv,
                                                  const std::vector<std::string>& lines,
                                                  const std::string& tag, int* status);

/// The near-origin stream and its 5e6 m twin through `argv`: asserts the same replies, none
/// an error, exit 0, and enough turns to mean something. Returns the twin's replies.
std::vector<std::string> CheckSameRepliesAt5e6(const std::vector<std::string>& argv,
                                               const std::string& tag);

}  // namespace mdptrack::e2e
