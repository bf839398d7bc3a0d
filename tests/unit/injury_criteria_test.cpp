// Injury criteria against analytic answers (injury/*.hpp): HIC of a rectangle and of a half-sine
// (closed form maximised here, independently of the search), the cumulative 3 ms clip on
// constructed pulses, Nij's quadrant selection on constructed load pairs, BrIC on given peaks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "occusim/injury/bric.hpp"
#include "occusim/injury/clip3ms.hpp"
#include "occusim/injury/evaluate.hpp"
#include "occusim/injury/hic.hpp"
#include "occusim/injury/nij.hpp"
#include "occusim/math/units.hpp"

namespace occusim::injury {
namespace {

using units::kPi;
constexpr double kDt = 1e-4;  // 10 kHz

std::vector<double> samples(double duration, double (*f)(double, double), double p) {
  std::vector<double> x(static_cast<std::size_t>(std::lround(duration / kDt)) + 1);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = f(static_cast<double>(i) * kDt, p);
  return x;
}

TEST(Hic, RectangleGivesDurationTimesAmplitudeToThe2Point5) {
  // 100 g from 10 to 15 ms: HIC = 0.005 * 100^2.5 = 500.
  const auto a = samples(
      0.05, [](double t, double) { return t >= 0.01 - 1e-9 && t <= 0.015 + 1e-9 ? 100.0 : 0.0; }, 0);
  const HicResult r = hic({a, 0.0, kDt}, 0.015);
  EXPECT_NEAR(r.value, 500.0, 1e-6);
  EXPECT_NEAR(r.t1, 0.010, 1e-9);
  EXPECT_NEAR(r.t2, 0.015, 1e-9);
  // 60 g for 20 ms: the window limit binds. HIC15 = 0.015 * 60^2.5, HIC36 = 0.020 * 60^2.5.
  const auto b = samples(
      0.05, [](double t, double) { return t >= 0.01 - 1e-9 && t <= 0.03 + 1e-9 ? 60.0 : 0.0; }, 0);
  EXPECT_NEAR(hic({b, 0.0, kDt}, 0.015).value, 0.015 * std::pow(60.0, 2.5), 1e-6);
  EXPECT_NEAR(hic({b, 0.0, kDt}, 0.036).value, 0.020 * std::pow(60.0, 2.5), 1e-6);
}

// Issue 18, item 8: a window of 1e300 s (or a tiny dt) was cast from double to size_t, undefined
// behaviour (-fsanitize=float-cast-overflow in the sanitizer build stops on it; fails before issue 18,
// commit 63ae30c, there): a window longer than the record is the whole record; NaN is no window.
TEST(Hic, WindowBeyondTheRecordIsTheWholeRecord) {
  const auto b = samples(
      0.05, [](double t, double) { return t >= 0.01 - 1e-9 && t <= 0.03 + 1e-9 ? 60.0 : 0.0; }, 0);
  EXPECT_NEAR(hic({b, 0.0, kDt}, 1e300).value, 0.020 * std::pow(60.0, 2.5), 1e-6);
  EXPECT_NEAR(hic({b, 0.0, kDt}, 0.05).value, hic({b, 0.0, kDt}, 1e300).value, 1e-12);
  EXPECT_EQ(hic({b, 0.0, kDt}, std::nan("")).value, 0.0);
}

TEST(Hic, HalfSineOptimumIsOnTheAnalyticWindow) {
  // a = A sin(pi t / D): a centred window of width x D has HIC(x) = x^-1.5 (2/pi)^2.5 sin(pi x/2)^2.5 A^2.5 D.
  const auto shape = [](double x) {
    return std::pow(x, -1.5) * std::pow(2.0 / kPi, 2.5) * std::pow(std::sin(kPi * x / 2), 2.5);
  };
  double x_best = 0, k_best = 0;
  for (int i = 1; i <= 200000; ++i) {
    const double x = i * 5e-6;
    if (shape(x) > k_best) k_best = shape(x), x_best = x;
  }
  EXPECT_NEAR(x_best, 0.6702, 1e-4);  // the constants, from the closed form
  EXPECT_NEAR(k_best, 0.41465, 1e-5);
  const double A = 80.0, D = 0.020;
  const double expected = k_best * std::pow(A, 2.5) * D;  // 474.7
  EXPECT_NEAR(expected, 474.7, 0.05);
  const auto a = samples(
      D, [](double t, double d) { return 80.0 * std::sin(kPi * t / d); }, D);
  const HicResult r = hic({a, 0.0, kDt}, 0.015);
  EXPECT_NEAR(r.value, expected, 0.1);
  EXPECT_NEAR(r.t2 - r.t1, x_best * D, 1.01 * kDt);
  EXPECT_NEAR(0.5 * (r.t1 + r.t2), D / 2, 0.51 * kDt);
  // A search over the full pulse only would give (2/pi)^2.5 A^2.5 D = 370: the test above tells them apart.
  EXPECT_GT(std::abs(shape(1.0) * std::pow(A, 2.5) * D - expected), 50.0);
}

double triangle(double t, double t0, double width, double peak) {
  const double u = (t - t0) / width;
  return u <= 0 || u >= 1 ? 0.0 : peak * (1.0 - std::abs(2.0 * u - 1.0));
}

TEST(Clip3ms, CumulativeOverSeparatePulses) {
  // One triangle of 80 g over 20 ms: time above L is 20 ms (1 - L/80) = 3 ms at L = 68 g.
  const auto one = samples(
      0.05, [](double t, double) { return triangle(t, 0.01, 0.02, 80.0); }, 0);
  EXPECT_NEAR(clip_cumulative({one, 0.0, kDt}).value, 68.0, 1e-6);
  // Two triangles of 80 g over 10 ms each: cumulative gives 68 g again; one 3 ms interval would give 56 g.
  const auto two = samples(
      0.06, [](double t, double) { return triangle(t, 0.01, 0.01, 80.0) + triangle(t, 0.04, 0.01, 80.0); }, 0);
  const ClipResult r = clip_cumulative({two, 0.0, kDt});
  EXPECT_NEAR(r.value, 68.0, 1e-6);
  EXPECT_NEAR(r.t_first, 0.0143, 1e-4);  // first sample at or above 68 g: 10 + 0.75 * 5 ms
  EXPECT_NEAR(r.t_last, 0.0457, 1e-4);
  // A 2 ms spike of 70 g on a 40 g plateau is clipped away: 40 g remain.
  const auto spike = samples(
      0.05, [](double t, double) { return t > 0.02 && t < 0.022 ? 70.0 : 40.0; }, 0);
  EXPECT_NEAR(clip_cumulative({spike, 0.0, kDt}).value, 40.0, 1e-6);
}

TEST(Nij, PicksTheQuadrantOfEachLoadPair) {
  const NijIntercepts c;
  EXPECT_EQ(nij_quadrant(3403.0, -67.5), NijQuadrant::TensionExtension);
  EXPECT_NEAR(nij_value(3403.0, -67.5, c), 0.5 + 0.5, 1e-12);  // 3403/6806 + 67.5/135
  EXPECT_EQ(nij_quadrant(1361.2, 93.0), NijQuadrant::TensionFlexion);
  EXPECT_NEAR(nij_value(1361.2, 93.0, c), 0.2 + 0.3, 1e-12);  // /6806, /310
  EXPECT_EQ(nij_quadrant(-3080.0, -27.0), NijQuadrant::CompressionExtension);
  EXPECT_NEAR(nij_value(-3080.0, -27.0, c), 0.5 + 0.2, 1e-12);  // /6160, /135
  EXPECT_EQ(nij_quadrant(-616.0, 155.0), NijQuadrant::CompressionFlexion);
  EXPECT_NEAR(nij_value(-616.0, 155.0, c), 0.1 + 0.5, 1e-12);  // /6160, /310
  // A time history visiting the four quadrants: each quadrant's maximum and when.
  const std::vector<double> fz = {0, 3403.0, 1361.2, -3080.0, -616.0, 0}, my = {0, -67.5, 93.0, -27.0, 155.0, 0},
                            fx(6, 0.0);
  const NijResult r = nij({fx, 0.0, 0.001}, {fz, 0.0, 0.001}, {my, 0.0, 0.001}, c, 0.0);
  EXPECT_NEAR(r.quadrant_max[0], 1.0, 1e-12);
  EXPECT_NEAR(r.quadrant_max[1], 0.5, 1e-12);
  EXPECT_NEAR(r.quadrant_max[2], 0.7, 1e-12);
  EXPECT_NEAR(r.quadrant_max[3], 0.6, 1e-12);
  EXPECT_NEAR(r.quadrant_time[2], 0.003, 1e-12);
  EXPECT_EQ(r.quadrant, NijQuadrant::TensionExtension);
  EXPECT_NEAR(r.max, 1.0, 1e-12);
}

TEST(Nij, OccipitalCondyleCorrectionTurnsShearIntoMoment) {
  // Mocy = My - D Fx: with My = 0, a forward shear of 1000 N gives -17.78 N m (extension).
  const std::vector<double> fx = {1000.0}, fz = {0.0}, my = {0.0};
  const NijResult r = nij({fx, 0, 1}, {fz, 0, 1}, {my, 0, 1}, NijIntercepts{}, 0.01778);
  EXPECT_NEAR(r.quadrant_max[0], 17.78 / 135.0, 1e-12);
  EXPECT_EQ(r.quadrant, NijQuadrant::TensionExtension);
}

TEST(Bric, CombinesTheComponentPeaksAtTheirOwnTimes) {
  const std::vector<double> wx = {0, 33.125, 0, 0}, wy = {0, 0, -56.45, 0}, wz = {0, 0, 0, 0};
  const BricResult r = bric({wx, 0, 0.01}, {wy, 0, 0.01}, {wz, 0, 0.01});
  EXPECT_NEAR(r.value, std::sqrt(0.25 + 1.0), 1e-12);  // (33.125/66.25)^2 + (56.45/56.45)^2
  EXPECT_NEAR(r.peak_time[1], 0.02, 1e-12);
}

TEST(Evaluate, ReportsRateTooLowInsteadOfAValue) {
  TimeHistory h;
  h.dt = 1e-3;  // 1 kHz: too coarse for CFC 1000
  h.names = {"ax", "ay", "az"};
  h.units = {"g", "g", "g"};
  h.columns.assign(3, std::vector<double>(100, 0.0));
  ChannelMap m;
  m.head_acc = {"ax", "ay", "az"};
  m.acc_to_g = 1.0;
  const Evaluation e = evaluate(h, m);
  ASSERT_EQ(e.criteria.size(), 2u);
  EXPECT_TRUE(std::isnan(e.criteria[0].value));
  EXPECT_NE(e.criteria[0].error.find("10000 Hz"), std::string::npos) << e.criteria[0].error;
  EXPECT_FALSE(e.criteria[0].pass.has_value());
}

}  // namespace
}  // namespace occusim::injury
