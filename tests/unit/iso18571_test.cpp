// ISO/TS 18571 rating (src/occusim/compare/): each sub-score against a case whose value follows by
// hand from the standard's definitions, and the published example.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <numbers>
#include <stdexcept>

#include "occusim/compare/curve.hpp"
#include "occusim/compare/iso18571.hpp"

namespace occusim::compare {
namespace {

constexpr double kDt = 1e-4;  // 10 kHz, the standard's sampling rate

template <class F>
std::vector<double> sample(F f, int n, double shift = 0.0) {
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i) y[i] = f(i * kDt - shift);
  return y;
}

double bump(double t) {  // a smooth pulse of 40 ms centred at 60 ms, zero outside
  const double s = (t - 0.06) / 0.02;
  return std::abs(s) < 1.0 ? std::pow(std::cos(0.5 * std::numbers::pi * s), 2) : 0.0;
}

TEST(Iso18571, IdenticalCurvesRateOne) {
  const auto y = sample([](double t) { return std::sin(20 * t) + 0.3 * std::sin(90 * t); }, 1500);
  const Iso18571Rating r = iso18571(y, y, kDt);
  EXPECT_DOUBLE_EQ(r.corridor, 1.0);
  EXPECT_DOUBLE_EQ(r.phase, 1.0);
  EXPECT_DOUBLE_EQ(r.magnitude, 1.0);
  EXPECT_DOUBLE_EQ(r.slope, 1.0);
  EXPECT_DOUBLE_EQ(r.overall, 1.0);
  EXPECT_EQ(r.grade, "excellent");
}

// Issue 8: reference sin(20 t), comparison 1.3 sin(20 t), t in [0, 0.15) s at 1e-4 s: about 0.713.
// Phase: a scaled copy correlates perfectly at zero shift (1). Slope: derivatives differ by exactly
// 0.3 of the reference's, so E_S = (2 - 0.3) / 2 = 0.85.
TEST(Iso18571, ScaledSineRatesAsPublished) {
  const auto ref = sample([](double t) { return std::sin(20 * t); }, 1500);
  const auto cmp = sample([](double t) { return 1.3 * std::sin(20 * t); }, 1500);
  const Iso18571Rating r = iso18571(ref, cmp, kDt);
  EXPECT_EQ(r.shift, 0);
  EXPECT_DOUBLE_EQ(r.phase, 1.0);
  EXPECT_NEAR(r.slope_error, 0.3, 1e-12);
  EXPECT_NEAR(r.slope, 0.85, 1e-12);
  EXPECT_NEAR(r.overall, 0.713, 0.0005);
  EXPECT_EQ(r.grade, "fair");
}

// Corridor: |C - T| constant. Inside the inner corridor (0.05 max|T|) scores 1, beyond the outer
// (0.5 max|T|) 0, and half-way between ((0.5 - 0.275) / 0.45)^2 = 0.25.
TEST(Iso18571, CorridorScoreOfConstantOffsets) {
  const auto t = sample([](double x) { return 2.0 * std::cos(20 * x); }, 1000);  // max|T| = 2 at t = 0
  auto offset = [&](double d) {
    std::vector<double> c = t;
    for (double& v : c) v += d;
    return corridor_score(t, c, {});
  };
  EXPECT_DOUBLE_EQ(offset(0.09), 1.0);
  EXPECT_DOUBLE_EQ(offset(-1.01), 0.0);
  EXPECT_NEAR(offset(0.55), 0.25, 1e-12);
}

// A constant 1.2 times a constant reference: no warping can reduce the 0.2 difference, so
// eps_mag = 0.2 and E_M = (0.5 - 0.2) / 0.5 = 0.6; corridor ((0.5 - 0.2) / 0.45)^2 = 4/9; slopes both 0.
TEST(Iso18571, MagnitudeOfAScaledConstantIsHandDerivable) {
  const std::vector<double> ref(500, 3.0), cmp(500, 3.6);
  const Iso18571Rating r = iso18571(ref, cmp, kDt);
  EXPECT_NEAR(r.magnitude_error, 0.2, 1e-12);
  EXPECT_NEAR(r.magnitude, 0.6, 1e-12);
  EXPECT_NEAR(r.corridor, 4.0 / 9.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.slope, 1.0);
  EXPECT_NEAR(r.overall, 0.4 * 4.0 / 9.0 + 0.2 + 0.2 * 0.6 + 0.2, 1e-12);
}

// Slope: ramps of slope 1 and 1.5 differ by half the reference's derivative: E_S = (2 - 0.5) / 2.
TEST(Iso18571, SlopeOfTwoRamps) {
  const auto ref = sample([](double t) { return t; }, 800);
  const auto cmp = sample([](double t) { return 1.5 * t; }, 800);
  EXPECT_NEAR(slope_error(ref, cmp, kDt, 9), 0.5, 1e-9);
  EXPECT_NEAR(iso18571(ref, cmp, kDt).slope, 0.75, 1e-9);
}

// A copy delayed by k samples loses phase score k / (0.2 N) and keeps full magnitude and slope
// scores on the aligned overlap.
TEST(Iso18571, ShiftedCurveLosesPhaseScoreByTheShift) {
  const int n = 1500;
  for (int k : {50, 120, -80}) {
    const auto ref = sample(bump, n);
    const auto cmp = sample(bump, n, k * kDt);
    const Iso18571Rating r = iso18571(ref, cmp, kDt);
    EXPECT_EQ(r.shift, k);
    EXPECT_NEAR(r.phase, 1.0 - std::abs(k) / (0.2 * n), 1e-12) << k;
    EXPECT_NEAR(r.magnitude, 1.0, 1e-12) << k;
    EXPECT_NEAR(r.slope, 1.0, 1e-9) << k;
  }
  // Beyond 20 % of the interval the phase scores zero.
  const Iso18571Rating far = iso18571(sample(bump, 500), sample(bump, 500, 0.035), kDt);
  EXPECT_DOUBLE_EQ(far.phase, 0.0);
}

// Dynamic time warping absorbs a local stretch in time: a bump of the same height but 10 % wider
// has a plain L1 difference of several per cent, but almost none after warping.
TEST(Iso18571, TimeWarpingAbsorbsALocalStretch) {
  const int n = 1200;
  const auto ref = sample(bump, n);
  const auto cmp = sample([](double t) { return bump(0.06 + (t - 0.06) / 1.1); }, n);
  double plain = 0.0, norm = 0.0;
  for (int i = 0; i < n; ++i) plain += std::abs(cmp[i] - ref[i]), norm += std::abs(ref[i]);
  EXPECT_GT(plain / norm, 0.05);
  EXPECT_LT(magnitude_error(ref, cmp, 0.1), 0.01);
}

// The magnitude error of the banded warping (O(n * band) memory) against a brute-force DTW over the
// full n x n matrix, with the band and the tie rule of magnitude_dtw.cpp: identical on random
// curves, including integer-valued ones where ties between paths are frequent.
double full_matrix_magnitude_error(const std::vector<double>& t, const std::vector<double>& c, double band) {
  const std::size_t n = t.size();
  const auto w = std::max<std::size_t>(static_cast<std::size_t>(std::ceil(band * static_cast<double>(n))), 1);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  const auto at = [&](std::size_t i, std::size_t j) { return (i > j ? i - j : j - i) <= w ? d[i][j] : inf; };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if ((i > j ? i - j : j - i) > w) continue;
      const double cost = (c[j] - t[i]) * (c[j] - t[i]);
      const double diag = i > 0 && j > 0 ? at(i - 1, j - 1) : inf, up = i > 0 ? at(i - 1, j) : inf,
                   left = j > 0 ? at(i, j - 1) : inf;
      d[i][j] = i == 0 && j == 0 ? cost : cost + std::min({diag, up, left});
    }
  double diff = 0.0, norm = 0.0;
  for (std::size_t i = n - 1, j = n - 1;;) {
    diff += std::abs(c[j] - t[i]), norm += std::abs(t[i]);
    if (i == 0 && j == 0) break;
    const double diag = i > 0 && j > 0 ? at(i - 1, j - 1) : inf, up = i > 0 ? at(i - 1, j) : inf,
                 left = j > 0 ? at(i, j - 1) : inf;
    if (diag <= up && diag <= left) --i, --j;
    else if (up <= left) --i;
    else --j;
  }
  if (norm == 0.0) return diff == 0.0 ? 0.0 : inf;
  return diff / norm;
}

TEST(Iso18571, BandedWarpingEqualsTheFullMatrix) {
  std::mt19937 rng(1818);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> small(-2, 2), length(3, 160);
  for (int trial = 0; trial < 120; ++trial) {
    const int n = length(rng);
    std::vector<double> t(n), c(n);
    for (int i = 0; i < n; ++i) {
      t[i] = trial % 2 ? u(rng) : small(rng);
      c[i] = trial % 2 ? u(rng) : small(rng);
    }
    for (double band : {0.0, 0.03, 0.1, 0.35, 1.0})
      EXPECT_EQ(magnitude_error(t, c, band), full_matrix_magnitude_error(t, c, band))
          << "trial " << trial << " n " << n << " band " << band;
  }
}

TEST(Iso18571, GradesAndScoreShape) {
  EXPECT_EQ(iso18571_grade(0.95), "excellent");
  EXPECT_EQ(iso18571_grade(0.94), "good");
  EXPECT_EQ(iso18571_grade(0.81), "good");
  EXPECT_EQ(iso18571_grade(0.8), "fair");
  EXPECT_EQ(iso18571_grade(0.59), "fair");
  EXPECT_EQ(iso18571_grade(0.58), "poor");
  EXPECT_DOUBLE_EQ(error_score(0.25, 0.5, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(error_score(0.6, 0.5, 1.0), 0.0);
  EXPECT_THROW(iso18571(std::vector<double>(10, 1.0), std::vector<double>(11, 1.0), kDt), std::invalid_argument);
}

TEST(Iso18571, ResampleUniformInterpolatesLinearly) {
  const Curve c{{0.0, 0.5e-3, 1.0e-3}, {0.0, 1.0, 3.0}, "s", ""};
  const auto y = resample_uniform(c, 0.0, 1.0e-3, 1e-4);
  ASSERT_EQ(y.size(), 11u);
  EXPECT_NEAR(y[2], 0.4, 1e-12);
  EXPECT_NEAR(y[5], 1.0, 1e-12);
  EXPECT_NEAR(y[8], 2.2, 1e-12);
  EXPECT_NEAR(y[10], 3.0, 1e-12);
  EXPECT_THROW(resample_uniform(c, 0.0, 2e-3, 1e-4), std::invalid_argument);
}

}  // namespace
}  // namespace occusim::compare
