#include "sim/process_controller.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <string_view>
#include <utility>

namespace mdptrack::sim {
namespace {

void AppendNumber(std::string* out, double v) {
  std::array<char, 64> buf{};
  const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec == std::errc()) out->append(buf.data(), ptr);
}

using Clock = std::chrono::steady_clock;

int RemainingMs(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left < 0 ? 0 : static_cast<int>(left);
}

}  // namespace

std::string FormatStepLine(const StepInput& in) {
  std::string line;
  AppendNumber(&line, in.t_s);
  line.push_back(',');
  if (in.obs_m) AppendNumber(&line, in.obs_m->x);
  line.push_back(',');
  if (in.obs_m) AppendNumber(&line, in.obs_m->y);
  line.push_back(',');
  AppendNumber(&line, in.uav_position_m.x);
  line.push_back(',');
  AppendNumber(&line, in.uav_position_m.y);
  line.push_back(',');
  AppendNumber(&line, in.uav_heading_rad);
  if (in.wind_m_s || in.obs_sigma_m > 0.0) {
    line.push_back(',');
    if (in.wind_m_s) AppendNumber(&line, in.wind_m_s->x);
    line.push_back(',');
    if (in.wind_m_s) AppendNumber(&line, in.wind_m_s->y);
  }
  if (in.obs_sigma_m > 0.0) {
    line.push_back(',');
    AppendNumber(&line, in.obs_sigma_m);
  }
  return line;
}

ProcessController::ProcessController(ProcessOptions options, std::string name)
    : options_(std::move(options)), name_(std::move(name)) {}

ProcessController::~ProcessController() { KillChild(); }

void ProcessController::Fail(const std::string& why) {
  if (error_.empty()) error_ = why;
}

void ProcessController::KillChild() {
  if (to_child_fd_ >= 0) close(to_child_fd_);
  if (from_child_fd_ >= 0) close(from_child_fd_);
  to_child_fd_ = -1;
  from_child_fd_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  pid_ = -1;
}

void ProcessController::Reset(const ControllerSetup& setup) {
  static_cast<void>(setup);
  if (pid_ > 0) static_cast<void>(Finish());
  KillChild();
  error_.clear();
  pending_.clear();
  replies_.clear();
  requests_.clear();
  if (options_.argv.empty()) {
    Fail("process: no command");
    return;
  }
  int to_child[2] = {-1, -1};
  int from_child[2] = {-1, -1};
  if (pipe2(to_child, O_CLOEXEC) != 0 || pipe2(from_child, O_CLOEXEC) != 0) {
    Fail(std::string("process: pipe: ") + std::strerror(errno));
    for (const int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) {
      if (fd >= 0) close(fd);
    }
    return;
  }
  std::vector<char*> args;
  for (std::string& a : options_.argv) args.push_back(a.data());
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    dup2(to_child[0], STDIN_FILENO);
    dup2(from_child[1], STDOUT_FILENO);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(to_child[0]);
  close(from_child[1]);
  if (pid < 0) {
    close(to_child[1]);
    close(from_child[0]);
    Fail(std::string("process: fork: ") + std::strerror(errno));
    return;
  }
  pid_ = pid;
  to_child_fd_ = to_child[1];
  from_child_fd_ = from_child[0];
  // A child that dies must not kill us with SIGPIPE on the next write.
  signal(SIGPIPE, SIG_IGN);
}

bool ProcessController::ReadReplyLine(std::string* line) {
  const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
  // Bounded by the deadline: each pass either finds a line, reads bytes, or waits.
  while (true) {
    const size_t nl = pending_.find('\n');
    if (nl != std::string::npos) {
      *line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      return true;
    }
    pollfd pfd{from_child_fd_, POLLIN, 0};
    const int ready = poll(&pfd, 1, RemainingMs(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      Fail("process: no reply within " + std::to_string(options_.reply_timeout_ms) + " ms");
      return false;
    }
    std::array<char, 4096> buf{};
    const ssize_t n = read(from_child_fd_, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Fail("process: the child closed its output (died?) before replying");
      return false;
    }
    pending_.append(buf.data(), static_cast<size_t>(n));
  }
}

double ProcessController::Decide(const StepInput& in) {
  const std::string request = FormatStepLine(in);
  requests_.push_back(request);
  if (!error_.empty() || pid_ <= 0) {
    replies_.emplace_back();
    return 0.0;
  }
  const std::string out = request + "\n";
  size_t written = 0;
  while (written < out.size()) {  // Bounded: each pass writes >= 1 byte or fails.
    const ssize_t n = write(to_child_fd_, out.data() + written, out.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Fail(std::string("process: write to the child failed (died?): ") + std::strerror(errno));
      replies_.emplace_back();
      return 0.0;
    }
    written += static_cast<size_t>(n);
  }
  std::string reply;
  if (!ReadReplyLine(&reply)) {
    replies_.emplace_back();
    return 0.0;
  }
  replies_.push_back(reply);
  const size_t comma = reply.find(',');
  if (comma == std::string::npos) {
    Fail("process: malformed reply '" + reply + "'");
    return 0.0;
  }
  const std::string_view rest = std::string_view(reply).substr(comma + 1);
  const std::string_view value = rest.substr(0, rest.find(','));
  if (rest.find(",fault,") != std::string_view::npos || value == "error") {
    Fail("process: refused '" + request + "': '" + reply + "'");
    return 0.0;
  }
  double change = 0.0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), change);
  if (ec != std::errc() || ptr != value.data() + value.size()) {
    Fail("process: malformed reply '" + reply + "'");
    return 0.0;
  }
  return change;
}

int ProcessController::Finish() {
  if (pid_ <= 0) {
    Fail("process: not running");
    return -1;
  }
  close(to_child_fd_);
  to_child_fd_ = -1;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::milliseconds(options_.exit_timeout_ms);
  int status = 0;
  // Bounded by the deadline, polling every 10 ms.
  while (true) {
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) break;
    if (r < 0 || RemainingMs(deadline) == 0) {
      Fail("process: the child did not exit after end of input");
      KillChild();
      return -1;
    }
    usleep(10000);
  }
  pid_ = -1;
  close(from_child_fd_);
  from_child_fd_ = -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  Fail("process: the child was killed by signal " + std::to_string(WTERMSIG(status)));
  return -1;
}

}  // namespace mdptrack::sim
