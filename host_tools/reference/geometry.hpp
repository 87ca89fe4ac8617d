#pragma once
/// The double-precision vocabulary of the references and the simulator: 2-D vectors and
/// angle wrapping.
///
/// World frame: x east, y north, metres; angles counter-clockwise from +x, radians.

#include <cmath>
#include <numbers>

namespace mdptrack::reference {

/// A 2-D vector in metres (or m/s, by context).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

[[nodiscard]] inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
[[nodiscard]] inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
[[nodiscard]] inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
[[nodiscard]] inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
[[nodiscard]] inline double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
[[nodiscard]] inline double Norm(Vec2 a) { return std::hypot(a.x, a.y); }
[[nodiscard]] inline Vec2 UnitFromAngle(double angle_rad) {
  return {std::cos(angle_rad), std::sin(angle_rad)};
}

/// Wraps an angle to [-pi, pi).
[[nodiscard]] inline double WrapPi(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

}  // namespace mdptrack::reference
