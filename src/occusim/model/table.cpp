#include "occusim/model/table.hpp"

#include <algorithm>
#include <cmath>

namespace occusim::model {

namespace {
// Index i of the interval [x[i], x[i+1]) containing `at`, clamped to 0 .. n-2 whatever `at` is: a
// NaN compares false with everything, so upper_bound gives end() and the unclamped index n - 1 read
// x[n] (found under AddressSanitizer). Requires x.size() >= 2.
std::size_t interval(const std::vector<double>& x, double at) {
  const auto above = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  return std::clamp<std::size_t>(above, 1, x.size() - 1) - 1;
}
}  // namespace

// A NaN argument gives NaN (not an end value), so that the run's non-finite check stops there.
double Table::operator()(double at) const {
  if (x.empty()) return 0.0;
  if (std::isnan(at)) return at;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const std::size_t i = interval(x, at);
  const double w = (at - x[i]) / (x[i + 1] - x[i]);
  return y[i] + w * (y[i + 1] - y[i]);
}

double Table::slope(double at) const {
  if (std::isnan(at)) return at;
  if (x.size() < 2 || at < x.front() || at >= x.back()) return 0.0;
  const std::size_t i = interval(x, at);
  return (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
}

double Table::integral(double at) const {
  if (x.empty()) return 0.0;
  if (std::isnan(at)) return at;
  if (at <= x.front()) return (at - x.front()) * y.front();
  double sum = 0.0;  // trapezoids of the whole intervals below `at`, then the part of the last
  std::size_t i = 0;
  for (; i + 1 < x.size() && x[i + 1] <= at; ++i) sum += 0.5 * (y[i] + y[i + 1]) * (x[i + 1] - x[i]);
  if (i + 1 == x.size()) return sum + (at - x.back()) * y.back();
  return sum + 0.5 * (y[i] + (*this)(at)) * (at - x[i]);
}

}  // namespace occusim::model
