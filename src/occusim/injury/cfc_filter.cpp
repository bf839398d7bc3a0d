#include "occusim/injury/cfc_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "occusim/math/counts.hpp"

namespace occusim::injury {

namespace {

// One 2-pole pass over y in place, forward (step +1) or backward (step -1), started from the
// steady state of its first sample (X = Y = x0 for all earlier samples; the DC gain is 1).
void pass(std::vector<double>& y, const CfcCoefficients& c, bool forward) {
  const std::size_t n = y.size();
  if (n == 0) return;
  const auto at = [&](std::size_t i) -> double& { return forward ? y[i] : y[n - 1 - i]; };
  double x1 = at(0), x2 = at(0), y1 = at(0), y2 = at(0);
  for (std::size_t i = 0; i < n; ++i) {
    const double x0 = at(i);
    const double out = c.a0 * x0 + c.a1 * x1 + c.a2 * x2 + c.b1 * y1 + c.b2 * y2;
    x2 = x1;
    x1 = x0;
    y2 = y1;
    y1 = out;
    at(i) = out;
  }
}

}  // namespace

double min_sample_rate(double cfc) { return 10.0 * cfc; }

CfcCoefficients cfc_coefficients(double cfc, double sample_rate) {
  if (!(cfc > 0.0) || !(sample_rate >= min_sample_rate(cfc) * (1.0 - 1e-12)))
    throw std::invalid_argument("CFC " + std::to_string(static_cast<int>(cfc)) + " needs a sample rate of at least " +
                                std::to_string(static_cast<int>(min_sample_rate(cfc))) + " Hz; the data have " +
                                std::to_string(sample_rate) + " Hz");
  const double T = 1.0 / sample_rate;
  const double wd = 2.0 * std::numbers::pi * cfc * 2.0775;
  const double wa = std::sin(wd * T / 2.0) / std::cos(wd * T / 2.0);
  const double s2 = std::numbers::sqrt2;
  const double den = 1.0 + s2 * wa + wa * wa;
  CfcCoefficients c;
  c.a0 = wa * wa / den;
  c.a1 = 2.0 * c.a0;
  c.a2 = c.a0;
  c.b1 = -2.0 * (wa * wa - 1.0) / den;
  c.b2 = (-1.0 + s2 * wa - wa * wa) / den;
  return c;
}

std::vector<double> cfc_filter(std::span<const double> x, double cfc, double sample_rate) {
  const CfcCoefficients c = cfc_coefficients(cfc, sample_rate);
  const std::size_t n = x.size();
  if (n < 2) return {x.begin(), x.end()};
  const std::size_t want = math::clamped_count(std::ceil(10.0 * sample_rate / (2.0775 * cfc)), n);
  const std::size_t pad = std::min(n - 1, want);
  std::vector<double> y(n + 2 * pad);
  for (std::size_t i = 0; i < pad; ++i) {
    y[pad - 1 - i] = 2.0 * x[0] - x[i + 1];          // odd reflection before the start
    y[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];  // and after the end
  }
  std::copy(x.begin(), x.end(), y.begin() + static_cast<std::ptrdiff_t>(pad));
  pass(y, c, true);
  pass(y, c, false);
  return {y.begin() + static_cast<std::ptrdiff_t>(pad), y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

}  // namespace occusim::injury
