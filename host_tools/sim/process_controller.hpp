#pragma once
/// A controller that is another process speaking the `mdptrack guide` line protocol: e.g.
/// the guide firmware in QEMU (host_tools/qemu-guide) or `mdptrack guide` itself.
///
/// Reset() starts the child (fork + execvp, its stdin and stdout on a pipe pair, stderr
/// inherited). Each Decide() writes one protocol line `t,obs_x,obs_y,uav_x,uav_y,uav_heading[,...]`
/// (FormatStepLine) to the child's stdin and waits, bounded by the reply timeout, for exactly
/// one reply line before the next step. A reply `t,<change>[,...]` gives the heading change;
/// an error line, a fault reply (`t,0.0,fault,<reason>`), a malformed reply, a timeout or the
/// child's death set error() (the first one is kept), and Decide() then returns 0 (hold
/// heading) for this and every later step. Finish() closes the child's stdin and collects
/// its exit status. The destructor kills a child that is still running.

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/controller.hpp"

namespace mdptrack::sim {

struct ProcessOptions {
  std::vector<std::string> argv;  ///< Program and arguments; argv[0] is looked up in PATH.
  int reply_timeout_ms = 20000;   ///< Longest wait for one reply line (includes start-up).
  int exit_timeout_ms = 10000;    ///< Longest wait for the exit after stdin is closed.
};

/// The protocol line of one observation: every number as the shortest decimal that
/// round-trips its double; empty observation fields on a dropout; columns 7-8 the wind
/// estimate when there is one (or when a sigma follows, then empty), column 9 the
/// observation sigma when known. No '\n'.
[[nodiscard]] std::string FormatStepLine(const StepInput& in);

class ProcessController final : public Controller {
 public:
  explicit ProcessController(ProcessOptions options, std::string name = "process");
  ~ProcessController() override;
  ProcessController(const ProcessController&) = delete;
  ProcessController& operator=(const ProcessController&) = delete;

  [[nodiscard]] std::string Name() const override { return name_; }
  /// Ends any running child (as Finish) and starts a fresh one.
  void Reset(const ControllerSetup& setup) override;
  [[nodiscard]] double Decide(const StepInput& in) override;

  /// Closes the child's stdin and waits (bounded) for it to exit. Returns its exit status,
  /// or -1 if it was killed, timed out or never started (error() then says why).
  int Finish();

  /// Empty while every reply was well formed.
  [[nodiscard]] const std::string& error() const { return error_; }
  /// The raw reply lines of the current run (without '\n'), one per Decide().
  [[nodiscard]] const std::vector<std::string>& replies() const { return replies_; }
  /// The lines sent in the current run (without '\n'), one per Decide().
  [[nodiscard]] const std::vector<std::string>& requests() const { return requests_; }

 private:
  void Fail(const std::string& why);
  bool ReadReplyLine(std::string* line);
  void KillChild();

  ProcessOptions options_;
  std::string name_;
  pid_t pid_ = -1;
  int to_child_fd_ = -1;
  int from_child_fd_ = -1;
  std::string pending_;  ///< Bytes read past the last reply line.
  std::string error_;
  std::vector<std::string> replies_;
  std::vector<std::string> requests_;
};

}  // namespace mdptrack::sim
