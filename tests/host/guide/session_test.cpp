#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "guide/protocol.hpp"
#include "guide/session.hpp"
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
  // The answers are actions: parse them back.
  const double step = 2.0 * 3.14159265358979323846 / 64.0;
  for (const size_t i : {size_t{0}, size_t{1}, size_t{4}, size_t{9}}) {
    const auto v = guide::ParseNumber(lines[i].substr(lines[i].find(',') + 1), nullptr, nullptr);
    CHECK_TEXT(v.has_value(), lines[i].c_str());
    const double k = *v / step;
    // Integral number of heading steps up to the rounding of k * step.
    DOUBLES_EQUAL(std::round(k), k, 1e-9);
    CHECK(std::abs(k) <= 2.0);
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
    STRCMP_EQUAL(guide::FormatAnswer(std::to_string(k), want).c_str(), got.c_str());
  }
}
