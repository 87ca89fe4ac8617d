#pragma once
/// Target observations: integer millimetres in the world frame, and the checked conversion
/// from float/double metres at the boundary. The conversion decodes the IEEE-754 bits with
/// integer arithmetic only (std::bit_cast), so it needs no FPU and no float helper routines.

#include <cstdint>

namespace mdptrack::estimate {

/// Largest accepted |coordinate| of an observation: 1e9 mm = 1000 km. Keeps every difference
/// and re-centred offset inside int32 with margin.
inline constexpr int32_t kMaxObservationMm = 1000000000;

/// One position fix of the target, world frame.
struct Observation {
  int32_t x_mm;  ///< World x, millimetres, |x| <= kMaxObservationMm.
  int32_t y_mm;  ///< World y, millimetres, |y| <= kMaxObservationMm.
  /// The fix's 1-sigma error per axis, millimetres; 0 = unknown (the estimator uses its
  /// configured EstimatorConfig::obs_sigma_mm). Carried with the fix; the estimators do not
  /// read it yet.
  int32_t sigma_mm = 0;
};

/// Result of checking or converting an observation.
enum class ObservationStatus : uint8_t {
  kOk = 0,
  kNotFinite,   ///< NaN or +-inf.
  kOutOfRange,  ///< |value| > kMaxObservationMm after conversion to mm.
};

/// A converted coordinate: mm is valid only when status == kOk (it is 0 otherwise).
struct MmResult {
  ObservationStatus status;
  int32_t mm;
};

/// value_m * 1000 rounded to nearest (ties away from zero), from the float's bits; subnormals
/// and +-0 give 0. NaN/inf -> kNotFinite, |result| > kMaxObservationMm -> kOutOfRange.
[[nodiscard]] MmResult MmFromMetres(float value_m);
/// The same for a double.
[[nodiscard]] MmResult MmFromMetres(double value_m);

/// Checks an integer observation against kMaxObservationMm.
[[nodiscard]] ObservationStatus Check(const Observation& obs);

/// A converted observation: obs is valid only when status == kOk.
struct ObservationResult {
  ObservationStatus status;
  Observation obs;
};
/// Both coordinates through MmFromMetres; the first failing status wins (x before y).
[[nodiscard]] ObservationResult ObservationFromMetres(float x_m, float y_m);
[[nodiscard]] ObservationResult ObservationFromMetres(double x_m, double y_m);

}  // namespace mdptrack::estimate
