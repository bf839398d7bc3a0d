#include "occusim/injury/hic.hpp"

#include <cmath>
#include <vector>

#include "occusim/math/counts.hpp"

namespace occusim::injury {

HicResult hic(const Sampled& a, double max_window) {
  HicResult best;
  const std::size_t n = a.x.size();
  if (n < 2 || !(a.dt > 0.0)) return best;
  std::vector<double> P(n, 0.0);  // P[i] = integral of a from t0 to t_i (trapezoidal)
  for (std::size_t i = 1; i < n; ++i) P[i] = P[i - 1] + 0.5 * (a.x[i - 1] + a.x[i]) * a.dt;
  const std::size_t w = math::clamped_count(std::floor(max_window / a.dt + 1e-9), n);  // n: the whole record
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::size_t jmax = std::min(n - 1, i + w);
    for (std::size_t j = i + 1; j <= jmax; ++j) {
      const double T = static_cast<double>(j - i) * a.dt;
      const double mean = (P[j] - P[i]) / T;
      if (!(mean > 0.0)) continue;
      const double h = T * std::pow(mean, 2.5);
      if (h > best.value) best = {h, a.time(i), a.time(j)};
    }
  }
  return best;
}

}  // namespace occusim::injury
