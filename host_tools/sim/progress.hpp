#pragma once
/// Progress of a long batch on stderr, only when stderr is a terminal (isatty): one line
/// `sim: <label> <done>/<total> runs (<p>%)` rewritten in place at most every 0.5 s, from 2 s
/// after the start, and cleared at the end. Never written when stderr is a file or a pipe, so
/// logs and captured output stay clean. Thread-safe: workers call Advance().

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace mdptrack::sim {

class Progress {
 public:
  /// `enabled` false: silent whatever stderr is (tests, nested batches).
  Progress(std::string label, size_t total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// One more run done.
  void Advance();

  /// True when stderr is a terminal.
  [[nodiscard]] static bool StderrIsTerminal();

 private:
  std::string label_;
  size_t total_;
  bool enabled_;
  std::atomic<size_t> done_{0};
  std::mutex mu_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  bool printed_ = false;
};

}  // namespace mdptrack::sim
