#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "guide/protocol.hpp"
#include "guide/session.hpp"
#include "mdptrack/fixed/angle.hpp"
#include "sim/baselines.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack;

namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

guide::GuideSession MakeSession() {
  sim::ControllerSetup setup;
  setup.airframe = sim::AirframeFromModel(model::Table1Params());
  return guide::GuideSession(std::make_unique<sim::HeuristicController>(), setup);
}

}  // namespace

TEST_GROUP(Session){};

TEST(Session, OneAnswerPerLineAndTheStreamContinues) {
  const std::string input =
      "0,0,0,0,-150,0\n"
      "1,1,0,12,-150,0\n"
      "garbage\n"
      "\n"
      "2,,,24,-150,0\n"      // dropout
      "2,2,0,24,-150,0\n"    // time not increasing
      "1.5,2,0,24,-150,0\n"  // time going back
      + std::string(3000, '9') +
      "\n"  // too long
      "3,nan,0,36,-150,0\n"
      "4,4,0,48,-150,0";  // no final newline
  guide::GuideSession s = MakeSession();
  std::istringstream in(input);
  std::ostringstream out;
  LONGS_EQUAL(10, s.Run(in, out));
  const auto lines = Lines(out.str());
  LONGS_EQUAL(10, lines.size());
  const char* expect_prefix[] = {"0,",
                                 "1,",
                                 "-1,error,field_count",
                                 "-1,error,empty_line",
                                 "2,",
                                 "2,error,time_not_increasing",
                                 "1.5,error,time_not_increasing",
                                 "-1,error,line_too_long",
                                 "3,error,not_finite:obs_x",
                                 "4,"};
  for (size_t i = 0; i < lines.size(); ++i) {
    CHECK_TEXT(lines[i].rfind(expect_prefix[i], 0) == 0, lines[i].c_str());
  }
  // The answers are actions: the exact decimals of the lib's Q16 heading changes.
  std::vector<std::string> actions;
  for (int32_t k = -2; k <= 2; ++k) {
    const std::string a =
        guide::FormatAnswer("", mdptrack::fixed::Angle::FromHeadingIndex(k, 64).ToRadQ16().raw());
    actions.push_back(a.substr(1));
  }
  for (const size_t i : {size_t{0}, size_t{1}, size_t{4}, size_t{9}}) {
    const std::string change = lines[i].substr(lines[i].find(',') + 1);
    CHECK_TEXT(std::find(actions.begin(), actions.end(), change) != actions.end(),
               lines[i].c_str());
  }
}

TEST(Session, SameAnswersAsTheControllerDirectly) {
  guide::GuideSession s = MakeSession();
  sim::HeuristicController direct;
  sim::ControllerSetup setup;
  setup.airframe = sim::AirframeFromModel(model::Table1Params());
  direct.Reset(setup);
  for (int k = 0; k < 30; ++k) {
    const double t = k;
    const double ox = 3.0 * k;
    const double ux = 10.0 * k - 100.0;
    const double h = 0.05 * k;
    std::ostringstream line;
    line.precision(17);
    line << t << ',' << ox << ",5," << ux << ",-80," << h;
    const std::string got = s.Process(line.str());
    const double want = direct.Decide({t, sim::Vec2{ox, 5.0}, {ux, -80.0}, h});
    const int32_t steps = sim::NearestActionSteps(want, setup.airframe);
    const int32_t want_q16 = mdptrack::fixed::Angle::FromHeadingIndex(steps, 64).ToRadQ16().raw();
    STRCMP_EQUAL(guide::FormatAnswer(std::to_string(k), want_q16).c_str(), got.c_str());
  }
}

/// Turns one action left at each decision, counts the calls of each kind.
class CountingController final : public sim::Controller {
 public:
  explicit CountingController(std::vector<bool>* decisions) : decisions_(decisions) {}
  [[nodiscard]] std::string Name() const override { return "counting"; }
  void Reset(const sim::ControllerSetup&) override {}
  [[nodiscard]] double Decide(const sim::StepInput& in) override {
    decisions_->push_back(in.decision);
    return in.decision ? 2.0 * 3.14159265358979323846 / 64.0 : -1.0;
  }

 private:
  std::vector<bool>* decisions_;
};

std::vector<bool> DecisionsOf(const std::vector<double>& times_s,
                              std::vector<std::string>* replies) {
  std::vector<bool> decisions;
  sim::ControllerSetup setup;
  setup.airframe = sim::AirframeFromModel(model::Table1Params());
  guide::GuideSession s(std::make_unique<CountingController>(&decisions), setup);
  for (const double t : times_s) {
    std::ostringstream line;
    line.precision(17);
    line << t << ",1,1,0,-80,0";
    replies->push_back(s.Process(line.str()));
  }
  return decisions;
}

TEST(Session, LinesBetweenDecisionInstantsGetTheCommandInForce) {
  // 10 Hz lines: decisions at t = 0, 1, 2, ... as a 1 Hz caller's; every line between is
  // passed on to fuse and answered with the decision in force (one action left: 6434 Q16).
  std::vector<double> fast;
  for (int i = 0; i <= 30; ++i) fast.push_back(0.1 * i);
  std::vector<std::string> replies;
  const std::vector<bool> decisions = DecisionsOf(fast, &replies);
  LONGS_EQUAL(fast.size(), decisions.size());
  for (size_t i = 0; i < fast.size(); ++i) {
    CHECK_EQUAL(i % 10 == 0, decisions[i]);
    const std::string value = replies[i].substr(replies[i].find(',') + 1);
    STRCMP_EQUAL("0.098175048828125", value.c_str());
  }
  // A jittery 1 Hz caller (up to 40 ms early or late) decides on every line; after a gap the
  // grid resumes (6.0), and a line half a step later is between decisions.
  replies.clear();
  const std::vector<bool> jitter = DecisionsOf({0.0, 0.96, 2.03, 2.97, 6.0, 6.5, 7.0}, &replies);
  const std::vector<bool> want = {true, true, true, true, true, false, true};
  LONGS_EQUAL(want.size(), jitter.size());
  for (size_t i = 0; i < want.size(); ++i) CHECK_EQUAL(want[i], jitter[i]);
}
