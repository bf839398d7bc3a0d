#include "occusim/model/motion_history.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace occusim::model {

double resample_sample_count(double span, double step) { return std::floor(span / step + 1e-9) + 1.0; }

Table resample_uniform(const Table& t, double step) {
  const double t0 = t.x.front(), t1 = t.x.back();
  if (step <= 0.0) step = (t1 - t0) / static_cast<double>(t.x.size() - 1);
  // Range-checked before it becomes an integer: a step of 1e-300 s gave 8e301 samples, whose cast
  // to size_t is undefined (in practice 0: the pulse silently became zero).
  const double count = resample_sample_count(t1 - t0, step);
  if (!(count <= kMaxResampledPoints))
    throw std::invalid_argument("resampling with step " + std::to_string(step) + " gives " +
                                std::to_string(count) + " samples; at most " + std::to_string(kMaxResampledPoints));
  const auto n = static_cast<std::size_t>(count) - 1;
  Table out;
  for (std::size_t i = 0; i <= n; ++i) out.x.push_back(t0 + static_cast<double>(i) * step);
  if (t1 - out.x.back() > 1e-9 * step) out.x.push_back(t1);  // keep the end
  else out.x.back() = t1;
  for (double x : out.x) out.y.push_back(t(x));
  return out;
}

namespace {
// One centred moving average of half-width h samples, h shrinking to the distance from the ends.
// O(n) whatever h: as i advances, the window [i - k, i + k] (k = min(h, i, n-1-i)) only grows or
// slides forward, so a running sum adds and drops samples at its ends instead of summing 2k + 1
// samples anew (a long window over a long history was O(n h)). Summed in long double so that
// the rounding of the additions and subtractions stays far below the data's.
std::vector<double> moving_average(const std::vector<double>& y, std::size_t h) {
  const std::size_t n = y.size();
  std::vector<double> out(n);
  std::size_t lo = 0, hi = 0;  // the running sum is over y[lo, hi)
  long double sum = 0.0L;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = std::min({h, i, n - 1 - i});
    for (; hi < i + k + 1; ++hi) sum += y[hi];
    for (; lo < i - k; ++lo) sum -= y[lo];
    out[i] = static_cast<double>(sum / static_cast<long double>(2 * k + 1));
  }
  return out;
}
}  // namespace

Table smooth_moving_average(const Table& t, double window) {
  if (window <= 0.0 || t.x.size() < 3) return t;
  const double dx = (t.x.back() - t.x.front()) / static_cast<double>(t.x.size() - 1);
  // Half-width in samples, clamped before the conversion (lround of 1e300 is undefined); a half-width
  // of n samples already averages everything (the window shrinks at the ends).
  const double half = 0.5 * window / dx;
  const std::size_t n = t.x.size();
  const auto h = half < static_cast<double>(n) ? static_cast<std::size_t>(std::lround(half)) : n;
  Table out = t;
  out.y = moving_average(moving_average(t.y, h), h);
  return out;
}

// Cubic spline moments M_i = s''(t_i) on a uniform grid of step h:
//   M_{i-1} + 4 M_i + M_{i+1} = 6 (y_{i+1} - 2 y_i + y_{i-1}) / h^2,  i = 1..n-2,
// with parabolic run-out ends M_0 = M_1, M_{n-1} = M_{n-2} (exact for constant acceleration; a
// history that starts at rest starts with M_0 = M_1 ~ 0). Tridiagonal, solved by the Thomas algorithm.
namespace {
std::vector<double> spline_moments(const std::vector<double>& y, double h) {
  const std::size_t n = y.size();
  std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double rhs = 6.0 * (y[i + 1] - 2.0 * y[i] + y[i - 1]) / (h * h);
    const double diag = 4.0 + (i == 1 ? 1.0 : 0.0) + (i + 2 == n ? 1.0 : 0.0);
    const double denom = diag - (i > 1 ? c[i - 1] : 0.0);
    c[i] = 1.0 / denom;
    d[i] = (rhs - (i > 1 ? d[i - 1] : 0.0)) / denom;
  }
  for (std::size_t i = n - 2; i >= 1; --i) m[i] = d[i] - (i + 2 < n ? c[i] * m[i + 1] : 0.0);
  m[0] = m[1];
  m[n - 1] = m[n - 2];
  return m;
}
}  // namespace

DerivedMotion acceleration_from_displacement(const Table& displacement, double step, double window) {
  if (displacement.x.size() < 3) throw std::invalid_argument("a displacement history needs at least 3 points");
  Table s = smooth_moving_average(resample_uniform(displacement, step), window);
  // The grid is uniform except possibly a shorter last interval: drop that last point if so.
  const double h = s.x[1] - s.x[0];
  if (s.x.size() > 3 && std::abs((s.x.back() - s.x[s.x.size() - 2]) - h) > 1e-9 * h) {
    s.x.pop_back();
    s.y.pop_back();
  }
  DerivedMotion out;
  out.acceleration.x = s.x;
  out.acceleration.y = spline_moments(s.y, h);
  const auto& m = out.acceleration.y;
  out.initial_value = s.y[0];
  out.initial_rate = (s.y[1] - s.y[0]) / h - h * (2.0 * m[0] + m[1]) / 6.0;  // s'(t0) of the cubic
  return out;
}

Table displacement_from_velocity(const Table& velocity) {
  Table out;
  out.x = velocity.x;
  out.y.assign(velocity.x.size(), 0.0);
  for (std::size_t i = 1; i < velocity.x.size(); ++i)
    out.y[i] = out.y[i - 1] + 0.5 * (velocity.y[i] + velocity.y[i - 1]) * (velocity.x[i] - velocity.x[i - 1]);
  return out;
}

}  // namespace occusim::model
