// Host-only tests of lib/frame: the target-frame transform and grid quantisation against a
// double (Eigen) reference on random samples. Portable tests: frame_test.cpp.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>

#include "mdptrack/fixed/trig.hpp"
#include "mdptrack/frame/target_frame.hpp"
#include "mdptrack/model/model_params.hpp"

// Last: CppUTest's leak-detection macros redefine new, which breaks Eigen and <functional>.
#include <CppUTest/TestHarness.h>

namespace {

namespace fixed = mdptrack::fixed;
namespace frame = mdptrack::frame;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kBamToRad = kTwoPi / 4294967296.0;
// Documented sin/cos error: kSinCosQ30MaxErrorLsb LSB of Q30.
const double kTrigError = fixed::kSinCosQ30MaxErrorLsb / 1073741824.0;

// The double reference of the transform: (x, y) = R(-c) (p_u - p_t) in mm.
Eigen::Vector2d RefTargetFrameMm(const frame::UavPose& u, const frame::TargetMotion& t) {
  const Eigen::Vector2d d(static_cast<double>(u.x_mm) - t.x_mm,
                          static_cast<double>(u.y_mm) - t.y_mm);
  const Eigen::Rotation2Dd rot(-t.course.raw_bam32() * kBamToRad);
  return rot * d;
}

int32_t RandomIn(std::mt19937_64& rng, int32_t lo, int32_t hi) {
  return std::uniform_int_distribution<int32_t>(lo, hi)(rng);
}

double Extent(const frame::UavPose& u, const frame::TargetMotion& t) {
  return std::fabs(static_cast<double>(u.x_mm) - t.x_mm) +
         std::fabs(static_cast<double>(u.y_mm) - t.y_mm);
}

// Distance of v from the nearest rounding boundary (k + 1/2), in the units of v.
double DistanceToHalf(double v) { return std::fabs(v - std::floor(v) - 0.5); }

}  // namespace

TEST_GROUP(TargetFrameHost){};

TEST(TargetFrameHost, MatchesDoubleReferenceOnRandomSamples) {
  std::mt19937_64 rng(21);
  double max_ratio_mm = 0.0;
  double max_ratio_q16 = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const int32_t tx = RandomIn(rng, -1000000000, 1000000000);
    const int32_t ty = RandomIn(rng, -1000000000, 1000000000);
    // Boxes of 1 km and 20 km: |x|, |y| <= 28.3 km stay inside the Q16 range (32.7 km).
    const int32_t range = (i % 2 == 0) ? 1000000 : 20000000;
    const frame::UavPose uav{tx + RandomIn(rng, -range, range), ty + RandomIn(rng, -range, range),
                             fixed::Angle::FromBam32(static_cast<int32_t>(rng()))};
    const frame::TargetMotion target{tx, ty, fixed::Angle::FromBam32(static_cast<int32_t>(rng())),
                                     fixed::Q16::FromRaw(RandomIn(rng, 0, 20 << 16))};
    const frame::TargetFrameState s = frame::ToTargetFrame(uav, target);
    const Eigen::Vector2d ref = RefTargetFrameMm(uav, target);
    // Documented bound: 0.5 (rounding) + sin/cos error * (|dx| + |dy|); 1e-6 mm covers the
    // double reference (53-bit rotation of values below 3e7 mm).
    const double trig_mm = kTrigError * Extent(uav, target) + 1e-6;
    const double bound_mm = 0.5 + trig_mm;
    const double ex = std::fabs(s.x_mm - ref.x());
    const double ey = std::fabs(s.y_mm - ref.y());
    CHECK(ex <= bound_mm && ey <= bound_mm);
    max_ratio_mm = std::max(max_ratio_mm, std::max(ex, ey) / bound_mm);
    // Q16 metres: 0.5 LSB rounding + the same trig error expressed in LSB (65.536 LSB/mm).
    const double bound_lsb = 0.5 + trig_mm * 65.536;
    const double qx = std::fabs(s.x_m.raw() - ref.x() * 65.536);
    const double qy = std::fabs(s.y_m.raw() - ref.y() * 65.536);
    CHECK(qx <= bound_lsb && qy <= bound_lsb);
    max_ratio_q16 = std::max(max_ratio_q16, std::max(qx, qy) / bound_lsb);
    CHECK_FALSE(s.q16_saturated);
    // theta is the exact wrapped difference.
    LONGS_EQUAL(static_cast<int32_t>(static_cast<uint32_t>(uav.heading.raw_bam32()) -
                                     static_cast<uint32_t>(target.course.raw_bam32())),
                s.theta.raw_bam32());
    CHECK(s.speed_m_s == target.speed_m_s);
  }
  std::printf("\nframe_error_over_bound_max: mm %.4f, q16 %.4f\n", max_ratio_mm, max_ratio_q16);
}

TEST_GROUP(GridStateHost){};

TEST(GridStateHost, MatchesDoubleQuantisationOnRandomSamples) {
  const mdptrack::model::ModelParams p = mdptrack::model::Table1Params();
  std::mt19937_64 rng(22);
  const double half_x = (p.grid_vertices_x - 1) / 2.0;
  const double half_y = (p.grid_vertices_y - 1) / 2.0;
  int boundary_cases = 0;
  for (int i = 0; i < 200000; ++i) {
    const int32_t reach = static_cast<int32_t>(1.3 * half_x * p.cell_mm);  // 30% beyond edges
    const frame::UavPose uav{RandomIn(rng, -reach, reach), RandomIn(rng, -reach, reach),
                             fixed::Angle::FromBam32(static_cast<int32_t>(rng()))};
    const frame::TargetMotion target{0, 0, fixed::Angle::FromBam32(static_cast<int32_t>(rng())),
                                     fixed::Q16::FromRaw(RandomIn(rng, 0, 15 << 16))};
    const frame::GridState g = frame::ToGridState(frame::ToTargetFrame(uav, target), p);
    const Eigen::Vector2d ref = RefTargetFrameMm(uav, target);
    // The fixed pipeline's position error (0.5 mm + trig) in cells; a double value closer than
    // that to a rounding boundary may legitimately round the other way.
    const double eps_cells = (0.5 + kTrigError * Extent(uav, target) + 1e-6) / p.cell_mm;
    const double cx = ref.x() / p.cell_mm + half_x;
    const double cy = ref.y() / p.cell_mm + half_y;
    if (DistanceToHalf(cx) < eps_cells || DistanceToHalf(cy) < eps_cells) {
      ++boundary_cases;
      continue;
    }
    const long ix = std::lround(cx);
    const long iy = std::lround(cy);
    const bool inside = ix >= 0 && ix < p.grid_vertices_x && iy >= 0 && iy < p.grid_vertices_y;
    CHECK_EQUAL(inside, g.in_grid);
    if (inside) {
      LONGS_EQUAL(ix, g.ix);
      LONGS_EQUAL(iy, g.iy);
    } else {
      LONGS_EQUAL(std::clamp<long>(ix, 0, p.grid_vertices_x - 1), g.ix);
      LONGS_EQUAL(std::clamp<long>(iy, 0, p.grid_vertices_y - 1), g.iy);
    }
    // Heading: theta is exact, so compare with the double index except at exact ties
    // (1e-9 headings covers the double division).
    const uint32_t rel = static_cast<uint32_t>(uav.heading.raw_bam32()) -
                         static_cast<uint32_t>(target.course.raw_bam32());
    const double th = static_cast<double>(rel) / 4294967296.0 * p.heading_count;
    if (DistanceToHalf(th) > 1e-9) {
      LONGS_EQUAL(std::lround(th) % p.heading_count, g.heading);
    }
  }
  std::printf("\ngrid_boundary_cases_skipped: %d of 200000\n", boundary_cases);
  CHECK(boundary_cases < 200);  // eps ~1e-4 cells: about 2 * 2e-4 * 200000 = 80 expected
}
