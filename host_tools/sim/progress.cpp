#include "sim/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace mdptrack::sim {
namespace {

constexpr auto kQuiet = std::chrono::seconds(2);
constexpr auto kEvery = std::chrono::milliseconds(500);

}  // namespace

Progress::Progress(std::string label, size_t total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled && StderrIsTerminal()),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress::~Progress() {
  if (printed_) std::fputs("\r\033[K", stderr);
}

bool Progress::StderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

void Progress::Advance() {
  const size_t done = done_.fetch_add(1) + 1;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const std::lock_guard<std::mutex> lock(mu_);
  if (now - start_ < kQuiet || now - last_print_ < kEvery) return;
  last_print_ = now;
  printed_ = true;
  const double pct =
      total_ == 0 ? 100.0 : 100.0 * static_cast<double>(done) / static_cast<double>(total_);
  std::fprintf(stderr, "\r\033[Ksim: %s %zu/%zu runs (%.0f%%)", label_.c_str(), done, total_, pct);
  std::fflush(stderr);
}

}  // namespace mdptrack::sim
