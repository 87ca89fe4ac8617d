// The guide firmware's integer protocol parser (firmware/apps/guide/guide_protocol.cpp),
// built for the host: grammar, rounding, ranges and error reasons, against the host guide's
// double parser (host_tools/guide/protocol.hpp) where both apply.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "guide/protocol.hpp"
#include "guide_protocol.hpp"
#include "mdptrack/fixed/decimal.hpp"

// CppUTest last: its operator new macros must not reach the standard headers.
#include <CppUTest/TestHarness.h>

namespace fw = mdptrack::guide_fw;

namespace {

fw::ParsedLine Parse(const std::string& s) { return fw::ParseLine(s.data(), s.size()); }

std::string Reason(const fw::ParsedLine& p) {
  std::string r = fw::ErrorName(p.error);
  if (p.error == fw::LineError::kNotANumber || p.error == fw::LineError::kNotFinite ||
      p.error == fw::LineError::kOutOfRange) {
    r += std::string(":") + fw::FieldName(p.field);
  }
  return r;
}

std::string Q16Text(int32_t v) {
  char buf[32];
  const size_t n = mdptrack::fixed::FormatQ16Decimal(v, buf, sizeof(buf));
  return std::string(buf, n);
}

}  // namespace

TEST_GROUP(GuideFwProtocol){};

TEST(GuideFwProtocol, ParsesAWellFormedLineIntoIntegerUnits) {
  // t_text points into the parsed buffer: keep it alive.
  const std::string text = " 12.5 ,100.0005,-3.25,7,-0.0004, 1.5707963267948966\r";
  const fw::ParsedLine p = Parse(text);
  CHECK(p.error == fw::LineError::kNone);
  CHECK(p.t_valid);
  STRCMP_EQUAL("12.5", std::string(p.t_text, p.t_length).c_str());
  LONGS_EQUAL(12500000000LL, p.t_ns);
  CHECK(p.has_obs);
  LONGS_EQUAL(100001, p.obs_x_mm);  // 100000.5 mm: tie, away from zero
  LONGS_EQUAL(-3250, p.obs_y_mm);
  LONGS_EQUAL(7000, p.uav_x_mm);
  LONGS_EQUAL(0, p.uav_y_mm);              // -0.4 mm rounds to 0
  LONGS_EQUAL(102944, p.uav_heading_q16);  // round(pi/2 * 65536)
}

TEST(GuideFwProtocol, ExponentsAndLongMantissasAreExact) {
  int64_t v = 0;
  CHECK(fw::ParseScaled("1.5e3", 5, 1000, 10000000000ULL, &v) == fw::NumberStatus::kOk);
  LONGS_EQUAL(1500000, v);
  CHECK(fw::ParseScaled("-.25E-2", 7, 1000, 10000000000ULL, &v) == fw::NumberStatus::kOk);
  LONGS_EQUAL(-3, v);  // -2.5 mm, tie away from zero
  const std::string longest = "123.4564999999999999999999999";
  CHECK(fw::ParseScaled(longest.data(), longest.size(), 1000, 10000000000ULL, &v) ==
        fw::NumberStatus::kOk);
  LONGS_EQUAL(123456, v);  // Digits past the 19th are dropped: still below the tie.
  CHECK(fw::ParseScaled("1e-400", 6, 1000, 10, &v) == fw::NumberStatus::kOk);
  LONGS_EQUAL(0, v);
  CHECK(fw::ParseScaled("1e400", 5, 1000, 10, &v) == fw::NumberStatus::kOutOfRange);
}

TEST(GuideFwProtocol, RangesAreCheckedOnTheExactValue) {
  int64_t v = 0;
  // limit 1e10 mm = 1e7 m: the limit itself is in, anything above it is out.
  CHECK(fw::ParseScaled("10000000", 8, 1000, 10000000000ULL, &v) == fw::NumberStatus::kOk);
  CHECK(fw::ParseScaled("10000000.0000001", 16, 1000, 10000000000ULL, &v) ==
        fw::NumberStatus::kOutOfRange);
  // Positions up to 1e7 m (UTM-sized; beyond int32 mm: the local origin brings them into
  // the library's range, ToLocal).
  CHECK(Reason(Parse("0,-1e7,1e7,10000000,-10000000,0")) == "");
  LONGS_EQUAL(-10000000000LL, Parse("0,-1e7,1e7,10000000,-10000000,0").obs_x_mm);
  STRCMP_EQUAL("out_of_range:uav_x", Reason(Parse("0,,,10000000.0005,0,0")).c_str());
  STRCMP_EQUAL("out_of_range:obs_y", Reason(Parse("0,1,-10000000.001,0,0,0")).c_str());
  STRCMP_EQUAL("out_of_range:uav_heading", Reason(Parse("0,,,0,0,10000.00001")).c_str());
  STRCMP_EQUAL("out_of_range:t", Reason(Parse("-1e-30,,,0,0,0")).c_str());
  CHECK(Parse("-0,,,0,0,0").error == fw::LineError::kNone);
  STRCMP_EQUAL("out_of_range:t", Reason(Parse("1000000000.000001,,,0,0,0")).c_str());
}

// The local origin: the nearest 100 km of the first line's uav position per axis (ties away
// from zero), fixed once; every position then less it, within the library's +-1e6 m.
TEST(GuideFwProtocol, TheFirstLineFixesTheLocalOriginToTheNearest100km) {
  struct Case {
    const char* first;
    int64_t origin_x_mm;
    int64_t origin_y_mm;
  };
  const Case cases[] = {
      {"0,,,0,0,0", 0, 0},
      {"0,,,49999.999,-49999.999,0", 0, 0},
      {"0,,,50000,-50000,0", 100000000, -100000000},  // Ties away from zero.
      {"0,,,5000040.2,-3000020,0", 5000000000LL, -3000000000LL},
      {"0,,,9999999,-9950000.001,0", 10000000000LL, -10000000000LL},
  };
  for (const Case& c : cases) {
    fw::LocalFrame frame;
    fw::ParsedLine p = Parse(c.first);
    fw::LocalPositions local;
    CHECK_TRUE_TEXT(fw::ToLocal(&frame, &p, &local), c.first);
    CHECK_TRUE(frame.fixed);
    LONGS_EQUAL(c.origin_x_mm, frame.origin_x_mm);
    LONGS_EQUAL(c.origin_y_mm, frame.origin_y_mm);
    LONGS_EQUAL(p.uav_x_mm - c.origin_x_mm, local.uav_x_mm);
    LONGS_EQUAL(p.uav_y_mm - c.origin_y_mm, local.uav_y_mm);
  }
  // Later lines keep the first origin, and the library's range is measured from it.
  fw::LocalFrame frame;
  fw::LocalPositions local;
  fw::ParsedLine first = Parse("0,5000100,-3000000,5000040,-3000020,0");
  CHECK_TRUE(fw::ToLocal(&frame, &first, &local));
  LONGS_EQUAL(100000, local.obs_x_mm);
  LONGS_EQUAL(40000, local.uav_x_mm);
  const struct {
    const char* line;
    const char* reason;
  } later[] = {
      {"1,6000000,-2000000,4000000,-4000000,0", ""},  // Exactly 1e6 m off: in.
      {"1,6000000.001,-3000000,5000000,-3000000,0", "out_of_range:obs_x"},
      {"1,5000000,-1999999.999,5000000,-3000000,0", "out_of_range:obs_y"},
      {"1,5000000,-3000000,3999999.999,-3000000,0", "out_of_range:uav_x"},
      {"1,,,5000000,-4000000.001,0", "out_of_range:uav_y"},  // A dropout: uav checked.
      {"1,1e7,1e7,1e7,1e7,0", "out_of_range:obs_x"},         // The first bad field.
  };
  for (const auto& l : later) {
    fw::ParsedLine p = Parse(l.line);
    CHECK(p.error == fw::LineError::kNone);
    const bool ok = fw::ToLocal(&frame, &p, &local);
    CHECK_EQUAL(std::string(l.reason).empty(), ok);
    STRCMP_EQUAL(l.reason, Reason(p).c_str());
  }
  LONGS_EQUAL(5000000000LL, frame.origin_x_mm);
}

TEST(GuideFwProtocol, ErrorReasonsMatchTheHostGuide) {
  const char* const lines[] = {"",
                               "   ",
                               "1",
                               "1,2,3,4,5",
                               "1,2,3,4,5,6,7",
                               "1,,3,4,5,6",
                               "1,2,,4,5,6",
                               "x,2,3,4,5,6",
                               "1,2,3,4,5,nan",
                               "1,inf,3,4,5,6",
                               "1,2,3,4,5,1e999",
                               "1,2,3,4,5,1e5",
                               "1,2,3,+-4,5,6",
                               "1,2,3,4,5,6.",
                               "1,2,3,4,5,.e1",
                               "1,2,3,4,5,0x10",
                               "-5,2,3,4,5,6",
                               "1,2,3,4,5,6e",
                               "2e9,2,3,4,5,6",
                               "1,  ,  ,4,5,6",
                               "1,2,3,4,5,-Infinity",
                               "1,2,3,1e8,5,6",
                               "1,2,3,4,5,6,7,8,9,10",
                               "1,2,3,4,5,6,7,",
                               "1,2,3,4,5,6,,8",
                               "1,2,3,4,5,6,100.0001,0",
                               "1,2,3,4,5,6,0,-1e3",
                               "1,2,3,4,5,6,nan,0",
                               "1,2,3,4,5,6,0,0x1",
                               "1,2,3,4,5,6,0,0,-0.001",
                               "1,2,3,4,5,6,,,1e4",
                               "1,2,3,4,5,6,,,10000.0001",
                               "1,2,3,4,5,6,,,inf",
                               "1,2,3,4,5,6,,,",
                               "1,2,3,4,5,6,-100,100,0",
                               "1,,,4,5,6,1,2"};
  for (const char* line : lines) {
    const mdptrack::guide::ParseResult host = mdptrack::guide::ParseGuideLine(line);
    const std::string text = line;
    const fw::ParsedLine p = Parse(text);
    const std::string host_reason = host.line ? "" : host.reason;
    STRCMP_EQUAL(host_reason.c_str(), Reason(p).c_str());
    STRCMP_EQUAL(host.t_echo.c_str(), p.t_valid ? std::string(p.t_text, p.t_length).c_str() : "-1");
  }
}

TEST(GuideFwProtocol, WindAndSigmaInIntegerUnits) {
  const fw::ParsedLine p = Parse("3,1,2,1,2,0,-6.5,0.0005,2.25");
  CHECK(p.error == fw::LineError::kNone);
  CHECK(p.has_wind);
  LONGS_EQUAL(-6500, p.wind_x_mm_s);
  LONGS_EQUAL(1, p.wind_y_mm_s);  // 0.5 mm/s: ties away from zero
  LONGS_EQUAL(2250, p.obs_sigma_mm);
  const fw::ParsedLine still = Parse("3,1,2,1,2,0, , ,");
  CHECK(still.error == fw::LineError::kNone);
  CHECK_FALSE(still.has_wind);
  LONGS_EQUAL(0, still.obs_sigma_mm);
}

TEST(GuideFwProtocol, DropoutAndOverlongLines) {
  const fw::ParsedLine p = Parse("3,,,1,2,0");
  CHECK(p.error == fw::LineError::kNone);
  CHECK_FALSE(p.has_obs);
  const std::string too_long(fw::kMaxLineBytes + 1, '1');
  CHECK(Parse(too_long).error == fw::LineError::kLineTooLong);
  CHECK(fw::ParseLine(nullptr, 0).error == fw::LineError::kEmptyLine);
}

TEST(GuideFwProtocol, Q16IsWrittenAsAnExactDecimal) {
  STRCMP_EQUAL("0.0", Q16Text(0).c_str());
  STRCMP_EQUAL("1.0", Q16Text(65536).c_str());
  STRCMP_EQUAL("-0.0000152587890625", Q16Text(-1).c_str());
  STRCMP_EQUAL("-32768.0", Q16Text(INT32_MIN).c_str());
  STRCMP_EQUAL("32767.9999847412109375", Q16Text(INT32_MAX).c_str());
  // Every action of Table I (and a sweep) round-trips exactly through the decimal text,
  // both by the firmware's parser and as a host double.
  for (int32_t v = -300000; v <= 300000; v += 997) {
    const std::string s = Q16Text(v);
    int64_t back = 0;
    CHECK(fw::ParseScaled(s.data(), s.size(), 65536, 1ULL << 40, &back) == fw::NumberStatus::kOk);
    LONGS_EQUAL(v, back);
    DOUBLES_EQUAL(v / 65536.0, std::stod(s), 0.0);  // Exact: v / 2^16 is a double.
  }
  char small[8];
  LONGS_EQUAL(0, mdptrack::fixed::FormatQ16Decimal(1, small, sizeof(small)));
}
