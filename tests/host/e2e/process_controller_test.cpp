// sim::ProcessController against small shell children: the one-line-per-step exchange, the
// formatted request, and clean errors for a child that dies, hangs, refuses or never starts.
#include <string>
#include <vector>

#include "sim/process_controller.hpp"

// CppUTest last: its operator new macros must not reach the standard headers.
#include <CppUTest/TestHarness.h>

namespace sim = mdptrack::sim;

namespace {

sim::ProcessOptions Shell(const std::string& script, int timeout_ms = 5000) {
  sim::ProcessOptions o;
  o.argv = {"sh", "-c", script};
  o.reply_timeout_ms = timeout_ms;
  o.exit_timeout_ms = 5000;
  return o;
}

sim::StepInput Step(double t, bool obs) {
  sim::StepInput in;
  in.t_s = t;
  if (obs) in.obs_m = sim::Vec2{1.5, -2.25};
  in.uav_position_m = {100.0, 0.1};
  in.uav_heading_rad = 0.5;
  return in;
}

}  // namespace

TEST_GROUP(ProcessController){};

TEST(ProcessController, FormatsTheProtocolLine) {
  STRCMP_EQUAL("3,1.5,-2.25,100,0.1,0.5", sim::FormatStepLine(Step(3.0, true)).c_str());
  STRCMP_EQUAL("3,,,100,0.1,0.5", sim::FormatStepLine(Step(3.0, false)).c_str());
}

TEST(ProcessController, OneReplyPerStepThenCleanExit) {
  // Replies t,<number of the line>*0.25 so that each answer belongs to its own request.
  sim::ProcessController c(
      Shell("n=0; while IFS= read -r l; do n=$((n+1)); echo \"${l%%,*},0.$((n*25))\"; done"));
  c.Reset({});
  DOUBLES_EQUAL(0.25, c.Decide(Step(0.0, true)), 0.0);  // Exact decimal of a double.
  DOUBLES_EQUAL(0.5, c.Decide(Step(1.0, false)), 0.0);
  DOUBLES_EQUAL(0.75, c.Decide(Step(2.0, true)), 0.0);
  LONGS_EQUAL(0, c.Finish());
  STRCMP_EQUAL("", c.error().c_str());
  LONGS_EQUAL(3, c.replies().size());
  STRCMP_EQUAL("1,0.50", c.replies()[1].c_str());
  STRCMP_EQUAL("1,,,100,0.1,0.5", c.requests()[1].c_str());
}

TEST(ProcessController, ChildThatDiesIsACleanError) {
  sim::ProcessController c(Shell("read l; echo 0,0.1; exit 3"));
  c.Reset({});
  DOUBLES_EQUAL(0.1, c.Decide(Step(0.0, true)), 0.0);
  DOUBLES_EQUAL(0.0, c.Decide(Step(1.0, true)), 0.0);  // Held: the child is gone.
  CHECK(c.error().find("died") != std::string::npos);
  DOUBLES_EQUAL(0.0, c.Decide(Step(2.0, true)), 0.0);
  LONGS_EQUAL(3, c.Finish());
}

TEST(ProcessController, HangingChildTimesOut) {
  sim::ProcessController c(Shell("exec sleep 30", 200));
  c.Reset({});
  DOUBLES_EQUAL(0.0, c.Decide(Step(0.0, true)), 0.0);
  CHECK(c.error().find("no reply within 200 ms") != std::string::npos);
}  // The destructor kills the sleeping child.

TEST(ProcessController, ErrorFaultAndGarbageRepliesAreErrors) {
  const char* const replies[] = {"0,error,field_count", "0,0.0,fault,bad_crc", "0,abc", "zzz"};
  for (const char* reply : replies) {
    sim::ProcessController c(Shell(std::string("read l; echo '") + reply + "'; cat >/dev/null"));
    c.Reset({});
    DOUBLES_EQUAL(0.0, c.Decide(Step(0.0, true)), 0.0);
    CHECK_FALSE(c.error().empty());
    LONGS_EQUAL(0, c.Finish());
  }
}

TEST(ProcessController, MissingProgramIsAnError) {
  sim::ProcessOptions o;
  o.argv = {"/nonexistent/mdptrack-guide-child"};
  sim::ProcessController c(o);
  c.Reset({});
  DOUBLES_EQUAL(0.0, c.Decide(Step(0.0, true)), 0.0);
  CHECK_FALSE(c.error().empty());
  LONGS_EQUAL(127, c.Finish());  // execvp failed in the child.
  sim::ProcessController empty(sim::ProcessOptions{});
  empty.Reset({});
  CHECK_FALSE(empty.error().empty());
}
