#include "occusim/compare/curve.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "occusim/output/csv_reader.hpp"

namespace occusim::compare {

namespace {

// A header column by its name, with or without its " [unit]" (occusim's channels.csv style).
int find_column(const output::ChannelTable& t, const std::string& name) {
  for (std::size_t i = 0; i < t.channels.size(); ++i) {
    const auto& c = t.channels[i];
    if (c.name == name || (!c.unit.empty() && c.name + " [" + c.unit + "]" == name)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

Curve read_curve(const std::string& path, const std::string& column, const std::string& time_column) {
  output::ChannelTable table = output::read_channels_csv(path);
  const int ti = time_column.empty() ? 0 : find_column(table, time_column);
  const int vi = find_column(table, column);
  for (const auto& [idx, name] : {std::pair{ti, time_column}, std::pair{vi, column}})
    if (idx < 0)
      throw std::runtime_error(path + ":" + std::to_string(table.header_line) + ": no column \"" + name +
                               "\" in the header");
  Curve c;
  c.time_unit = table.channels[ti].unit;
  c.unit = table.channels[vi].unit;
  c.t = std::move(table.columns[ti]);
  c.y = ti == vi ? c.t : std::move(table.columns[vi]);
  for (std::size_t i = 1; i < c.t.size(); ++i)
    if (!(c.t[i] > c.t[i - 1]))
      throw std::runtime_error(path + ": data row " + std::to_string(i + 1) + ": time " + std::to_string(c.t[i]) +
                               " is not after the previous one; expected a strictly increasing time column");
  if (c.t.size() < 2) throw std::runtime_error(path + ": fewer than two data rows");
  return c;
}

std::optional<SiUnit> si_unit(const std::string& unit) {
  static const std::map<std::string, SiUnit> units = {
      {"", {1.0, "1"}},          {"1", {1.0, "1"}},
      {"s", {1.0, "time"}},      {"ms", {1e-3, "time"}},
      {"m", {1.0, "length"}},    {"cm", {1e-2, "length"}},        {"mm", {1e-3, "length"}},
      {"m/s", {1.0, "velocity"}}, {"km/h", {1 / 3.6, "velocity"}},
      {"m/s^2", {1.0, "acceleration"}}, {"g", {9.80665, "acceleration"}},
      {"rad", {1.0, "angle"}},   {"deg", {std::numbers::pi / 180, "angle"}},
      {"rad/s", {1.0, "angular velocity"}}, {"deg/s", {std::numbers::pi / 180, "angular velocity"}},
      {"rad/s^2", {1.0, "angular acceleration"}}, {"deg/s^2", {std::numbers::pi / 180, "angular acceleration"}},
      {"N", {1.0, "force"}},     {"kN", {1e3, "force"}},
      {"N m", {1.0, "moment"}},  {"Nm", {1.0, "moment"}},
      {"kg", {1.0, "mass"}}};
  const auto it = units.find(unit);
  if (it == units.end()) return std::nullopt;
  return it->second;
}

double uniform_count(double t0, double t1, double dt) { return std::floor((t1 - t0) / dt + 1e-9) + 1.0; }

std::vector<double> resample_uniform(const Curve& c, double t0, double t1, double dt) {
  const double slack = 1e-9 * std::max(1.0, std::abs(t1));
  if (!(dt > 0.0) || t1 <= t0 || t0 < c.t.front() - slack || t1 > c.t.back() + slack)
    throw std::invalid_argument("resample: the interval [" + std::to_string(t0) + ", " + std::to_string(t1) +
                                "] s is not inside the curve's [" + std::to_string(c.t.front()) + ", " +
                                std::to_string(c.t.back()) + "] s");
  const double count = uniform_count(t0, t1, dt);
  if (!(count <= 1e9))  // before the cast (issue 18, item 8); a rating takes far fewer (kMaxRatingSamples)
    throw std::invalid_argument("resample: [" + std::to_string(t0) + ", " + std::to_string(t1) + "] s at " +
                                std::to_string(dt) + " s would be more than 1e9 samples");
  const auto n = static_cast<std::size_t>(count);
  std::vector<double> out(n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = std::clamp(t0 + static_cast<double>(i) * dt, c.t.front(), c.t.back());
    while (k + 2 < c.t.size() && c.t[k + 1] < t) ++k;
    const double w = (t - c.t[k]) / (c.t[k + 1] - c.t[k]);
    out[i] = c.y[k] + std::clamp(w, 0.0, 1.0) * (c.y[k + 1] - c.y[k]);
  }
  return out;
}

}  // namespace occusim::compare
