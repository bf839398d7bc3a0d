// ISO/TS 18571, 6.3 (magnitude): after the phase shift, the two signals are aligned by dynamic time
// warping (Sakoe & Chiba 1978) so that a remaining local time difference does not count as a
// magnitude difference. Local cost (C_j - T_i)^2; steps (i-1, j), (i, j-1), (i-1, j-1), each of
// weight 1; path from (0, 0) to (N-1, N-1) inside the band |i - j| <= ceil(band * N). On the
// warped pair (T_w, C_w), of the path's length,
//   eps_mag = sum |C_w - T_w| / sum |T_w|,   E_M = ((eps_M - eps_mag) / eps_M)^kM, eps_M = 0.5.
// Ties in the backtracking go to the diagonal step first, then (i-1, j), then (i, j-1).
//
// Memory (issue 18, item 10): the cumulative cost D(i, j) is kept for two rows of the band only;
// what the backtracking needs of it is which step led into each cell, decided when the cell is
// filled from the same three values the backtracking would compare, so the path is the one a full
// matrix gives (tests/unit/iso18571_test.cpp checks it against one). That is 2 bits per band cell:
// N (2w + 1) / 4 bytes, 125 MB for the 50,000 samples of compare::kMaxRatingSamples and a 10 %
// band (the doubles of the whole band were 32 times that, 4 GB).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "occusim/compare/iso18571.hpp"

namespace occusim::compare {

namespace {

constexpr double kDtwInf = std::numeric_limits<double>::infinity();

enum Step : std::uint8_t { kDiagonal = 0, kFromAbove = 1, kFromLeft = 2 };

// The step into each band cell (i, j), |i - j| <= w, 2 bits each, row-wise by (i, j - i + w).
class BandSteps {
 public:
  BandSteps(std::size_t n, std::size_t w) : width_(2 * w + 1), w_(w), bits_((n * width_ + 3) / 4, 0) {}
  void set(std::size_t i, std::size_t j, Step s) {
    const std::size_t k = index(i, j);
    bits_[k / 4] = static_cast<std::uint8_t>(bits_[k / 4] | (s << (2 * (k % 4))));
  }
  Step get(std::size_t i, std::size_t j) const {
    const std::size_t k = index(i, j);
    return static_cast<Step>((bits_[k / 4] >> (2 * (k % 4))) & 3u);
  }

 private:
  std::size_t index(std::size_t i, std::size_t j) const { return i * width_ + j + w_ - i; }
  std::size_t width_, w_;
  std::vector<std::uint8_t> bits_;
};

// The backtracking's choice among the three predecessors' costs (ties: diagonal, above, left).
Step best_step(double diag, double up, double left) {
  if (diag <= up && diag <= left) return kDiagonal;
  return up <= left ? kFromAbove : kFromLeft;
}

// Fills the steps of the band row by row; D(i, j) of rows i - 1 and i, indexed by j - i + w.
BandSteps accumulate(std::span<const double> t, std::span<const double> c, std::size_t w) {
  const std::size_t n = t.size(), width = 2 * w + 1;
  BandSteps steps(n, w);
  std::vector<double> prev(width, kDtwInf), cur(width, kDtwInf);
  for (std::size_t i = 0; i < n; ++i) {
    std::fill(cur.begin(), cur.end(), kDtwInf);
    const std::size_t j0 = i > w ? i - w : 0, j1 = std::min(n - 1, i + w);
    for (std::size_t j = j0; j <= j1; ++j) {
      const std::size_t k = j + w - i;
      const double cost = (c[j] - t[i]) * (c[j] - t[i]);
      if (i == 0 && j == 0) {
        cur[k] = cost;
        continue;
      }
      const double diag = i > 0 && j > 0 ? prev[k] : kDtwInf;            // D(i-1, j-1)
      const double up = i > 0 && k + 1 < width ? prev[k + 1] : kDtwInf;  // D(i-1, j)
      const double left = j > 0 && k > 0 ? cur[k - 1] : kDtwInf;          // D(i, j-1)
      cur[k] = cost + std::min({diag, up, left});
      steps.set(i, j, best_step(diag, up, left));
    }
    std::swap(prev, cur);
  }
  return steps;
}

}  // namespace

double magnitude_error(std::span<const double> reference, std::span<const double> comparison,
                       double band_fraction) {
  const std::size_t n = reference.size();
  const auto w = static_cast<std::size_t>(std::ceil(band_fraction * static_cast<double>(n)));
  // A band wider than the matrix holds every cell already: n - 1 gives the same path.
  const BandSteps steps = accumulate(reference, comparison, std::max<std::size_t>(std::min(w, n - 1), 1));
  double diff = 0.0, norm = 0.0;
  std::size_t i = n - 1, j = n - 1;
  while (true) {
    diff += std::abs(comparison[j] - reference[i]);
    norm += std::abs(reference[i]);
    if (i == 0 && j == 0) break;
    switch (steps.get(i, j)) {
      case kDiagonal: --i, --j; break;
      case kFromAbove: --i; break;
      case kFromLeft: --j; break;
    }
  }
  if (norm == 0.0) return diff == 0.0 ? 0.0 : kDtwInf;
  return diff / norm;
}

}  // namespace occusim::compare
