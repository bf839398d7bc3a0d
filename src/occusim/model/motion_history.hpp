// Prescribed motion from measured histories (docs/prescribed-motion.md): a displacement (or angle)
// or velocity history turned into the piecewise-linear acceleration table the vehicle pulse
// integrates, plus the consistent initial rate. Pure functions.
//
// Method: resample onto a uniform grid (linear interpolation), optionally smooth (a centred moving
// average over `window`, applied twice = triangular weights over 2 windows; the window shrinks
// symmetrically at the ends so the end samples stay as measured), then the interpolating cubic
// spline s(t) through the samples, with parabolic run-out ends (s'' constant over the first and
// last intervals). Its second derivative is exactly piecewise linear between
// the samples, i.e. exactly a `Table`, so a base that integrates that acceleration from
// s(t0) = x0, s'(t0) = v0 follows s(t), which passes through every (smoothed) sample: the base
// reproduces the history at the samples to the integrator's tolerance (de Boor 1978, A Practical
// Guide to Splines, Ch. IV: the cubic spline's moment equations).
#pragma once
#include "occusim/model/table.hpp"

namespace occusim::model {

struct DerivedMotion {
  Table acceleration;        // d2s/dt2 at the grid times (piecewise linear in between)
  double initial_rate = 0;   // ds/dt at the first time
  double initial_value = 0;  // s at the first time (the smoothed first sample)
};

// `step` > 0: the uniform grid (0 = the history's mean spacing); `window` >= 0: smoothing window
// (0 = none). Both in the history's time unit. Requires at least 3 points, x strictly increasing.
DerivedMotion acceleration_from_displacement(const Table& displacement, double step, double window);

// The cumulative trapezoidal integral of a velocity history, from 0 at its first time.
Table displacement_from_velocity(const Table& velocity);

// More samples than this are a mistake (a step in the wrong unit), not a pulse: the tables and the
// integrator's breakpoints would not fit in memory.
inline constexpr double kMaxResampledPoints = 1e6;

// The number of samples of resample_uniform over `span` with `step` (> 0), as a double: compare it
// with kMaxResampledPoints before it becomes an integer.
double resample_sample_count(double span, double step);

// y resampled onto t0 + i * step up to the last time (which is always included), linear interpolation.
// Throws std::invalid_argument for more than kMaxResampledPoints samples.
Table resample_uniform(const Table& t, double step);

// Centred moving average over `window` (in x units), applied twice, shrinking at the ends.
Table smooth_moving_average(const Table& t, double window);

}  // namespace occusim::model
