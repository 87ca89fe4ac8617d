#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "guide/protocol.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::guide;

TEST_GROUP(Protocol){};

TEST(Protocol, NumbersFollowTheGrammar) {
  struct Good {
    const char* text;
    double value;
  };
  for (const Good g :
       {Good{"1", 1.0}, Good{"-1.5", -1.5}, Good{"+2", 2.0}, Good{".5", 0.5}, Good{"5.", 5.0},
        Good{"1e3", 1000.0}, Good{"1E-3", 0.001}, Good{"-0", 0.0}, Good{"007", 7.0}}) {
    const auto v = ParseNumber(g.text, nullptr, nullptr);
    CHECK_TEXT(v.has_value(), g.text);
    DOUBLES_EQUAL(g.value, *v, 0.0);  // from_chars is correctly rounded
  }
  for (const char* bad : {"", "abc", "1e", "e5", "0x10", "1.2.3", "1 2", "--1", "+-1", "1e+", ".",
                          "-", "1,0", "1d", "١"}) {
    bool nf = true, of = true;
    CHECK_TEXT(!ParseNumber(bad, &nf, &of).has_value(), bad);
    CHECK_FALSE(nf);
    CHECK_FALSE(of);
  }
  for (const char* nonfinite : {"nan", "NaN", "-nan", "inf", "+Inf", "-infinity", "nan(0x1)"}) {
    bool nf = false;
    CHECK_TEXT(!ParseNumber(nonfinite, &nf, nullptr).has_value(), nonfinite);
    CHECK_TEXT(nf, nonfinite);
  }
  bool of = false;
  CHECK_FALSE(ParseNumber("1e400", nullptr, &of).has_value());
  CHECK(of);
}

TEST(Protocol, WellFormedLines) {
  ParseResult r = ParseGuideLine("12.50,100,-20.5,0,-150,1.5707963");
  CHECK(r.line.has_value());
  STRCMP_EQUAL("12.50", r.line->t_text.c_str());
  DOUBLES_EQUAL(12.5, r.line->t_s, 0.0);
  CHECK(r.line->has_obs);
  DOUBLES_EQUAL(-20.5, r.line->obs_y_m, 0.0);
  DOUBLES_EQUAL(-150.0, r.line->uav_y_m, 0.0);
  DOUBLES_EQUAL(1.5707963, r.line->uav_heading_rad, 0.0);
  // Dropout: both observation fields empty; spaces around fields and a CR are fine.
  r = ParseGuideLine(" 3 , ,\t, 1 ,2 , -0.5 \r");
  CHECK(r.line.has_value());
  CHECK_FALSE(r.line->has_obs);
  STRCMP_EQUAL("3", r.line->t_text.c_str());
  DOUBLES_EQUAL(-0.5, r.line->uav_heading_rad, 0.0);
  // Boundaries are inclusive.
  CHECK(ParseGuideLine("0,1e7,-1e7,1e7,-1e7,1e4").line.has_value());
  CHECK(ParseGuideLine("1e9,,,0,0,-1e4").line.has_value());
}

TEST(Protocol, MalformedLinesGetAReasonAndTheirTime) {
  struct Case {
    const char* line;
    const char* t_echo;
    const char* reason;
  };
  const Case cases[] = {
      {"", "-1", "empty_line"},
      {"  \r", "-1", "empty_line"},
      {"1,2,3,4,5", "1", "field_count"},
      {"1,2,3,4,5,6,7", "1", "field_count"},
      {"1,2,3,4,5,6,", "1", "field_count"},
      {"x,2,3,4,5,6", "-1", "not_a_number:t"},
      {"nan,2,3,4,5,6", "-1", "not_finite:t"},
      {"-1,2,3,4,5,6", "-1", "out_of_range:t"},
      {"1e10,2,3,4,5,6", "-1", "out_of_range:t"},
      {"4,nan,3,4,5,6", "4", "not_finite:obs_x"},
      {"4,2,inf,4,5,6", "4", "not_finite:obs_y"},
      {"4,2,3,-inf,5,6", "4", "not_finite:uav_x"},
      {"4,2,3,4,NaN,6", "4", "not_finite:uav_y"},
      {"4,2,3,4,5,nan", "4", "not_finite:uav_heading"},
      {"4,2,3,4,5,", "4", "not_a_number:uav_heading"},
      {"4,2,3,,5,6", "4", "not_a_number:uav_x"},
      {"4,2,,4,5,6", "4", "half_observation"},
      {"4,,3,4,5,6", "4", "half_observation"},
      {"4,2e7,3,4,5,6", "4", "out_of_range:obs_x"},
      {"4,2,3,4,5,1e5", "4", "out_of_range:uav_heading"},
      {"4,2,3,4,5,1e999", "4", "out_of_range:uav_heading"},
      {"4,2,3,4,5,0x1p3", "4", "not_a_number:uav_heading"},
      {"4;2;3;4;5;6", "-1", "field_count"},
  };
  for (const Case& c : cases) {
    const ParseResult r = ParseGuideLine(c.line);
    CHECK_TEXT(!r.line.has_value(), c.line);
    STRCMP_EQUAL_TEXT(c.reason, r.reason.c_str(), c.line);
    STRCMP_EQUAL_TEXT(c.t_echo, r.t_echo.c_str(), c.line);
    const std::string out = FormatError(r.t_echo, r.reason);
    STRCMP_EQUAL((std::string(c.t_echo) + ",error," + c.reason).c_str(), out.c_str());
  }
}

TEST(Protocol, AnswersAreTheExactDecimalOfTheQ16Change) {
  // The firmware's bytes: the Q16 action of 2 pi / 64 per step (6434 / 65536 rad).
  STRCMP_EQUAL("17.0,0.19635009765625", FormatAnswer("17.0", 12868).c_str());
  STRCMP_EQUAL("17.0,-0.098175048828125", FormatAnswer("17.0", -6434).c_str());
  STRCMP_EQUAL("3,0.0", FormatAnswer("3", 0).c_str());
  for (int32_t q16 = -13000; q16 <= 13000; q16 += 17) {
    const std::string out = FormatAnswer("1", q16);
    const auto back = ParseNumber(out.substr(2), nullptr, nullptr);
    CHECK(back.has_value());
    DOUBLES_EQUAL(q16 / 65536.0, *back, 0.0);  // exact: q16 / 2^16 is a double
  }
}

TEST(Protocol, WindAndSigmaColumns) {
  const ParseResult r = ParseGuideLine("2,1,2,3,4,0.5,-6,1.5,2.25");
  CHECK(r.line.has_value());
  CHECK(r.line->has_wind);
  DOUBLES_EQUAL(-6.0, r.line->wind_x_m_s, 0.0);
  DOUBLES_EQUAL(1.5, r.line->wind_y_m_s, 0.0);
  DOUBLES_EQUAL(2.25, r.line->obs_sigma_m, 0.0);
  const ParseResult still = ParseGuideLine("2,1,2,3,4,0.5, , ,");
  CHECK(still.line.has_value());
  CHECK_FALSE(still.line->has_wind);
  DOUBLES_EQUAL(0.0, still.line->obs_sigma_m, 0.0);  // empty: unknown
  const ParseResult eight = ParseGuideLine("2,,,3,4,0.5,1,1");
  CHECK(eight.line.has_value());
  CHECK(eight.line->has_wind);
  CHECK_FALSE(eight.line->has_obs);
  struct Case {
    const char* line;
    const char* reason;
  };
  const Case cases[] = {
      {"2,1,2,3,4,0.5,1", "field_count"},
      {"2,1,2,3,4,0.5,1,1,1,1", "field_count"},
      {"2,1,2,3,4,0.5,1,", "half_wind"},
      {"2,1,2,3,4,0.5,,1,3", "half_wind"},
      {"2,1,2,3,4,0.5,101,0", "out_of_range:wind_x"},
      {"2,1,2,3,4,0.5,0,-100.5", "out_of_range:wind_y"},
      {"2,1,2,3,4,0.5,nan,0", "not_finite:wind_x"},
      {"2,1,2,3,4,0.5,0,x", "not_a_number:wind_y"},
      {"2,1,2,3,4,0.5,0,0,-1", "out_of_range:obs_sigma"},
      {"2,1,2,3,4,0.5,,,1e5", "out_of_range:obs_sigma"},
      {"2,1,2,3,4,0.5,,,inf", "not_finite:obs_sigma"},
      {"2,1,2,3,4,0.5,,,s", "not_a_number:obs_sigma"},
  };
  for (const Case& c : cases) {
    const ParseResult e = ParseGuideLine(c.line);
    CHECK_TEXT(!e.line.has_value(), c.line);
    STRCMP_EQUAL_TEXT(c.reason, e.reason.c_str(), c.line);
    STRCMP_EQUAL_TEXT("2", e.t_echo.c_str(), c.line);
  }
}

TEST(Protocol, BoundedLineReader) {
  std::istringstream in("abc\n" + std::string(5000, 'x') + "\nlast");
  std::string line;
  bool too_long = true;
  CHECK(ReadBoundedLine(in, line, 16, &too_long));
  STRCMP_EQUAL("abc", line.c_str());
  CHECK_FALSE(too_long);
  CHECK(ReadBoundedLine(in, line, 16, &too_long));
  CHECK(too_long);
  LONGS_EQUAL(16, line.size());
  CHECK(ReadBoundedLine(in, line, 16, &too_long));  // final line without '\n'
  STRCMP_EQUAL("last", line.c_str());
  CHECK_FALSE(too_long);
  CHECK_FALSE(ReadBoundedLine(in, line, 16, &too_long));
  std::istringstream empty_lines("\n\n");
  CHECK(ReadBoundedLine(empty_lines, line, 16, &too_long));
  STRCMP_EQUAL("", line.c_str());
  CHECK(ReadBoundedLine(empty_lines, line, 16, &too_long));
  CHECK_FALSE(ReadBoundedLine(empty_lines, line, 16, &too_long));
}
