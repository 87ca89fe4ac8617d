// Compile-time checks of the fixed-point vocabulary; every header is compiled here once with
// the library's flags, so a broken static_assert breaks the build of lib/.
#include "mdptrack/fixed/angle.hpp"
#include "mdptrack/fixed/q.hpp"
#include "mdptrack/fixed/rounding.hpp"
#include "mdptrack/fixed/sqrt.hpp"
#include "mdptrack/fixed/trig.hpp"

namespace mdptrack::fixed {

static_assert(Atan2(0, 0) == Angle());
static_assert(Atan2(0, 1) == Angle());
static_assert(Atan2(1, 0) == Angle::QuarterTurn());
static_assert(Atan2(0, -5) == Angle::HalfTurn());
static_assert(Atan2(-7, 0) == -Angle::QuarterTurn());
static_assert(HeadingSinCosQ16(16, 64).sin == Q16::FromInt(1));
static_assert(HeadingSinCosQ16(32, 64).cos == Q16::FromInt(-1));
static_assert(SinCosQ30(Angle::QuarterTurn()).sin == Q30::FromRaw(1 << 30));

}  // namespace mdptrack::fixed
