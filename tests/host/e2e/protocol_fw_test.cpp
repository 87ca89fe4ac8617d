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
  CHECK(Reason(Parse("0,,,2147483.647,0,0")) == "");
  STRCMP_EQUAL("out_of_range:uav_x", Reason(Parse("0,,,2147483.648,0,0")).c_str());
  STRCMP_EQUAL("out_of_range:uav_heading", Reason(Parse("0,,,0,0,10000.00001")).c_str());
  STRCMP_EQUAL("out_of_range:t", Reason(Parse("-1e-30,,,0,0,0")).c_str());
  CHECK(Parse("-0,,,0,0,0").error == fw::LineError::kNone);
  STRCMP_EQUAL("out_of_range:t", Reason(Parse("1000000000.000001,,,0,0,0")).c_str());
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
