// Piecewise-linear tables (model/table.hpp) and the measured-motion conditioning that builds them
// (model/motion_history.hpp): lookups safe for NaN and out-of-range arguments, sample counts
// range-checked before they become integers, the running-sum moving average (issue 18).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "occusim/model/motion_history.hpp"
#include "occusim/model/table.hpp"

namespace occusim::model {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A table whose vectors hold one more element past their end (capacity > size): a lookup that
// reads one past the end sees the sentinel instead of failing silently.
Table with_sentinel_past_the_end() {
  Table t;
  t.x = {0.0, 1.0, 2.0, 1e6};
  t.y = {0.0, 10.0, 30.0, 1e9};
  t.x.pop_back();
  t.y.pop_back();
  return t;
}

// Item 8 of issue 18: a NaN argument made operator() and slope() read x[n], y[n] (found under
// AddressSanitizer); slope returned a number made of the sentinels. Fails before issue 18
// (commit 63ae30c): slope(NaN) was finite; under AddressSanitizer both lookups abort.
TEST(Table, NaNArgumentGivesNaNWithoutReadingPastTheEnd) {
  const Table t = with_sentinel_past_the_end();
  EXPECT_TRUE(std::isnan(t(kNaN)));
  EXPECT_TRUE(std::isnan(t.slope(kNaN)));
  EXPECT_TRUE(std::isnan(t.integral(kNaN)));
  const Table one{{0.5}, {3.0}};
  EXPECT_TRUE(std::isnan(one(kNaN)));
  EXPECT_EQ(Table{}(kNaN), 0.0);  // an empty table is zero everywhere
}

TEST(Table, OutOfRangeArgumentsHoldTheEndValues) {
  const Table t = with_sentinel_past_the_end();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(t(-inf), 0.0);
  EXPECT_EQ(t(inf), 30.0);
  EXPECT_EQ(t(1e308), 30.0);
  EXPECT_EQ(t(1.5), 20.0);
  EXPECT_EQ(t.slope(inf), 0.0);
  EXPECT_EQ(t.slope(-inf), 0.0);
  EXPECT_EQ(t.slope(1.5), 20.0);
  EXPECT_EQ(t.slope(std::nextafter(2.0, 0.0)), 20.0);  // the last interval, not one past it
}

// Item 8 of issue 18: (t1 - t0) / step = 8e301 was cast to size_t (undefined behaviour; the pulse
// silently became zero). Fails before issue 18 (commit 63ae30c): no exception.
TEST(MotionHistory, ResampleRangeChecksTheSampleCount) {
  const Table t{{0.0, 0.04, 0.08}, {0.0, -200.0, 0.0}};
  EXPECT_THROW(resample_uniform(t, 1e-300), std::invalid_argument);
  EXPECT_THROW(resample_uniform(t, 0.08 / (kMaxResampledPoints + 10.0)), std::invalid_argument);
  EXPECT_EQ(resample_uniform(t, 0.01).x.size(), 9u);
  EXPECT_EQ(resample_sample_count(0.08, 0.01), 9.0);
}

// The direct centred moving average, shrinking at the ends (the definition smooth_moving_average
// computes by a running sum).
std::vector<double> direct_average(const std::vector<double>& y, std::size_t h) {
  const std::size_t n = y.size();
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = std::min({h, i, n - 1 - i});
    double sum = 0.0;
    for (std::size_t j = i - k; j <= i + k; ++j) sum += y[j];
    out[i] = sum / static_cast<double>(2 * k + 1);
  }
  return out;
}

// Item 10 of issue 18: smooth is O(n) (a running sum) and equals the direct average.
TEST(MotionHistory, SmoothRunningSumEqualsTheDirectAverage) {
  Table t;
  for (int i = 0; i <= 200; ++i) {
    t.x.push_back(0.001 * i);
    t.y.push_back(std::sin(0.1 * i) + 0.01 * ((i * 7919) % 13) + 1e3 * (i == 100));
  }
  for (double window : {0.001, 0.004, 0.0101, 0.05, 0.2, 10.0, 1e300}) {
    SCOPED_TRACE(window);
    const double half = 0.5 * window / 0.001;
    const auto h = half > 1e6 ? std::size_t{1000} : static_cast<std::size_t>(std::lround(half));
    const std::vector<double> expected = direct_average(direct_average(t.y, h), h);
    const Table s = smooth_moving_average(t, window);
    ASSERT_EQ(s.y.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(s.y[i], expected[i], 1e-12) << i;
  }
}

}  // namespace
}  // namespace occusim::model
