// `vehicle.pulse:` -> model::VehiclePulse (docs/architecture.md decision 4): up to six channels (x, y, z, rx,
// ry, rz), each a piecewise-linear table given inline (`points`) or as two columns of a CSV file.
// The channel's unit says what it is: an acceleration (used as given), a velocity or a
// displacement / angle (turned into an acceleration table and a consistent initial velocity by
// model/motion_history.hpp; docs/prescribed-motion.md).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <numbers>
#include <span>

#include "occusim/io/files.hpp"
#include "occusim/model/motion_history.hpp"
#include "occusim/scenario/load_parts.hpp"
#include "occusim/math/units.hpp"

namespace occusim::scenario::detail {

namespace {
using units::kRadPerDeg;
using units::kStandardGravity;  // the `g` unit
constexpr double kMaxLinear = 1000.0 * kStandardGravity;  // beyond any crash pulse: almost surely a unit mistake
// A vehicle's angular acceleration in a crash is of the order of 10^2 to 10^3 rad/s^2 (a rollover,
// a yawing barrier impact); 10^5 is a unit mistake (deg for rad) with room to spare.
constexpr double kMaxAngular = 1e5;  // [rad/s^2]

struct Channel {
  const char* key;
  bool linear;  // x, y, z (m/s^2) or rx, ry, rz (rad/s^2)
  int index;
};
const Channel kChannels[] = {{"x", true, 0},   {"y", true, 1},   {"z", true, 2},
                             {"rx", false, 0}, {"ry", false, 1}, {"rz", false, 2}};

// "" if t may follow prev in a strictly increasing sequence, else why not.
std::string time_order_error(double prev, double t) {
  if (t > prev) return "";
  return "time " + fmt(t) + " is not after the previous time " + fmt(prev) +
         "; times must be strictly increasing";
}

// Reports a mistake and returns false.
bool fail(Reader& r, const Field& at, std::string message) {
  r.error(at, std::move(message));
  return false;
}

// ---- inline points -----------------------------------------------------------------------------

bool read_points(Reader& r, const Field& f, model::Table& out) {
  if (!r.expect_list(f, 1)) return false;
  bool ok = true;
  for (const Field& item : r.items(f)) {
    const auto p = r.numbers(item, 2);
    if (!p) {
      ok = false;
      continue;
    }
    if (!out.x.empty()) {
      const std::string why = time_order_error(out.x.back(), (*p)[0]);
      if (!why.empty()) ok = fail(r, item, why);
    }
    out.x.push_back((*p)[0]);
    out.y.push_back((*p)[1]);
  }
  return ok;
}

// ---- CSV ---------------------------------------------------------------------------------------

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\"") - b + 1);
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    out.push_back(trim(line.substr(start, comma - start)));
  out.push_back(trim(line.substr(start)));
  return out;
}

std::optional<double> parse_number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

int column_index(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

struct CsvFile {
  std::string label;  // `CSV file "pulse.csv"`, for messages
  std::istringstream in;  // the whole file, read by io::read_regular_file
  int line_no = 0;    // 1-based number of the last line read
};

// Cells of the next line that is neither blank nor a `#` comment; false at the end of the file.
bool next_row(CsvFile& f, std::vector<std::string>& cells, std::string& text) {
  while (std::getline(f.in, text)) {
    ++f.line_no;
    text = trim(text);
    if (text.empty() || text[0] == '#') continue;
    cells = split_csv_line(text);
    return true;
  }
  return false;
}

// Data rows: columns ti (time) and vi (value), times strictly increasing.
bool read_csv_rows(Reader& r, const Field& csv, CsvFile& f, std::pair<int, int> cols, model::Table& out) {
  std::vector<std::string> cells;
  std::string text;
  const auto [ti, vi] = cols;
  while (next_row(f, cells, text)) {
    const std::string at = f.label + " line " + std::to_string(f.line_no) + ": ";
    const bool wide = std::max(ti, vi) < static_cast<int>(cells.size());
    const auto t = wide ? parse_number(cells[ti]) : std::nullopt;
    const auto v = wide ? parse_number(cells[vi]) : std::nullopt;
    if (!t || !v)
      return fail(r, csv, at + "expected finite numbers in columns " + std::to_string(ti + 1) + " and " +
                              std::to_string(vi + 1) + " (time and value)");  // the file's text is never quoted
    const std::string why = out.x.empty() ? "" : time_order_error(out.x.back(), *t);
    if (!why.empty()) return fail(r, csv, at + why);
    out.x.push_back(*t);
    out.y.push_back(*v);
  }
  if (out.x.empty()) return fail(r, csv, f.label + " has a header but no data rows");
  return true;
}

// The CSV file named by `csv` (relative to base_dir), columns `time_column` (default: the first)
// (or the pulse's `time_column`) and `column`. Problems with the file are reported at the `csv` key, naming the file and line.
bool read_csv(Reader& r, const Field& ch, const Field& csv, const Field& pulse, const std::string& base_dir,
              model::Table& out) {
  const auto name = r.string(csv);
  std::string value_name;
  const auto col = r.required(ch, "column");
  if (!name || !col || !r.get(ch, "column", value_name)) return false;
  const std::filesystem::path path = std::filesystem::path(base_dir) / *name;  // an absolute *name wins
  // A directory, FIFO or device (/dev/zero would be read forever) is no CSV file: io::read_regular_file
  // refuses it, checked on the opened file.
  CsvFile f{"CSV file \"" + *name + "\"", {}};
  try {
    f.in.str(io::read_regular_file(path.string(), io::kMaxDataBytes));
  } catch (const io::FileError& e) {
    return fail(r, csv, "cannot read " + f.label + " (looked for " + path.string() + "): " + e.reason);
  }
  std::vector<std::string> header;
  std::string text;
  if (!next_row(f, header, text))
    return fail(r, csv, f.label + " is empty; expected a header row of column names");
  std::string time_name = header[0];
  r.get(pulse, "time_column", time_name);  // the pulse's default, then the channel's own
  r.get(ch, "time_column", time_name);
  const int ti = column_index(header, time_name), vi = column_index(header, value_name);
  for (const auto& [idx, n] : {std::pair{ti, time_name}, std::pair{vi, value_name}})
    if (idx < 0) {  // the header is not quoted (it may be any file's first line): at most a near name
      const auto near = suggest(n, header);
      r.error(csv, f.label + " has no column \"" + n + "\" in its header row (line " + std::to_string(f.line_no) +
                       ")" + (near ? "; did you mean \"" + *near + "\"? " : "; ") +
                       "expected a header row of column names, then rows of numbers");
    }
  if (ti < 0 || vi < 0) return false;
  return read_csv_rows(r, csv, f, {ti, vi}, out);
}

// ---- channels ----------------------------------------------------------------------------------

// A unit: its factor to SI and the quantity it measures (derivative order: 2 acceleration,
// 1 velocity, 0 displacement or angle).
struct Unit {
  std::string_view name;
  double scale;
  int order;
};
const Unit kLinearUnits[] = {{"g", kStandardGravity, 2},    {"m/s^2", 1.0, 2}, {"m/s", 1.0, 1},
                             {"km/h", 1 / 3.6, 1}, {"m", 1.0, 0},  {"mm", 1e-3, 0}};
const Unit kAngularUnits[] = {{"rad/s^2", 1.0, 2}, {"deg/s^2", kRadPerDeg, 2}, {"rad/s", 1.0, 1},
                              {"deg/s", kRadPerDeg, 1}, {"rad", 1.0, 0},       {"deg", kRadPerDeg, 0}};

std::string unit_list(bool linear) {
  std::vector<std::string> names;
  for (const Unit& u : linear ? std::span<const Unit>(kLinearUnits) : std::span<const Unit>(kAngularUnits))
    names.emplace_back(u.name);
  return join(names);
}

// The channel's `unit` (nullopt after an error: missing or not allowed for this channel).
std::optional<Unit> read_unit(Reader& r, const Field& ch, const Channel& c) {
  const auto f = r.optional(ch, "unit");
  const std::string expected = std::string("expected one of: ") + unit_list(c.linear) +
                               (c.linear ? " (acceleration, velocity, displacement)"
                                         : " (angular acceleration, angular velocity, angle)");
  if (!f) {
    const YAML::Mark& at = ch.key_mark.is_null() ? ch.mark : ch.key_mark;
    r.error(at, child_path(ch.path, "unit"), "missing required key `unit`; " + expected);
    return std::nullopt;
  }
  const auto name = r.string(*f);
  if (!name) return std::nullopt;
  for (const Unit& u : c.linear ? std::span<const Unit>(kLinearUnits) : std::span<const Unit>(kAngularUnits))
    if (u.name == *name) return u;
  r.error(*f, "unknown unit \"" + *name + "\" for channel " + c.key + "; " + expected);
  return std::nullopt;
}

// The first non-finite value of t (in SI units) at its time in seconds; nullopt if all are finite.
std::optional<double> first_non_finite(const model::Table& t) {
  for (std::size_t i = 0; i < t.y.size(); ++i)
    if (!std::isfinite(t.y[i])) return t.x[i];
  return std::nullopt;
}

// Overflow by `scale` or by differentiation (1e308 m, or a displacement over a femtosecond) would
// make a NaN pulse that nothing else reports.
bool check_finite(Reader& r, const Field& ch, const model::Table& t, bool derived) {
  const auto at = first_non_finite(t);
  if (!at) return true;
  r.error(ch, (derived ? "the acceleration derived from this history at t = " + fmt(*at) + " s is not finite"
                       : "value at t = " + fmt(*at) + " s is not finite after the unit and `scale`") +
                  " (overflow): check `scale` and the values");
  return false;
}

void check_peak(Reader& r, const Field& ch, const model::Table& t, bool linear) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < t.y.size(); ++i)
    if (std::abs(t.y[k]) < std::abs(t.y[i])) k = i;
  if (linear && std::abs(t.y[k]) > kMaxLinear)
    r.error(ch, "peak acceleration " + fmt(t.y[k] / kStandardGravity) + " g (at t = " + fmt(t.x[k]) +
                    " s) exceeds 1000 g: check the unit");
  if (!linear && std::abs(t.y[k]) > kMaxAngular)
    r.error(ch, "peak angular acceleration " + fmt(t.y[k]) + " rad/s^2 (at t = " + fmt(t.x[k]) +
                    " s) exceeds 1e5 rad/s^2 (5.7e6 deg/s^2): check the unit");
}

// The points of a channel, from `points` or a CSV file (the pulse's `csv`/`time_column` are defaults).
bool read_channel_points(Reader& r, const Field& ch, const Field& pulse, const std::string& base_dir,
                         model::Table& t) {
  const auto points = r.optional(ch, "points");
  const auto csv = r.optional(ch, "csv");
  const auto shared_csv = r.optional(pulse, "csv");
  if (points && csv) {
    r.error(*csv, "give either `points` or `csv`, not both");
  } else if (points) {
    for (const char* key : {"time_column", "column"})
      if (const auto f = r.optional(ch, key)) r.error(*f, std::string("`") + key + "` applies only with `csv`");
    return read_points(r, *points, t);
  } else if (csv || shared_csv) {
    return read_csv(r, ch, csv ? *csv : *shared_csv, pulse, base_dir, t);
  } else {
    r.error(ch, "missing `points` (a list of [t, value]) or `csv` (a file name)");
  }
  return false;
}

// Smoothing and resampling options of a channel, in the pulse's time unit (0 = none).
struct Conditioning {
  double resample = 0.0, smooth = 0.0;
};

// The resampling step must give a sample count that fits (model::kMaxResampledPoints): checked
// here, as a double, so that the error names the key (the model throws only as a last resort).
bool check_sample_count(Reader& r, const Field& ch, const model::Table& t, double step, double time_scale) {
  const double count = model::resample_sample_count(t.x.back() - t.x.front(), step);
  if (count <= model::kMaxResampledPoints) return true;
  const char* unit = time_scale == 1.0 ? " s" : " ms";
  r.error(*r.optional(ch, "resample"), "a step of " + fmt(step / time_scale) + unit + " over " +
                                           fmt((t.x.back() - t.x.front()) / time_scale) + unit + " gives " +
                                           fmt(count) + " samples; at most " + fmt(model::kMaxResampledPoints));
  return false;
}

// A velocity or displacement history, in SI units, -> the acceleration table; sets the initial rate.
model::Table derive_acceleration(const model::Table& t, int order, const Conditioning& k, double& rate0) {
  const model::Table x = order == 1 ? model::displacement_from_velocity(t) : t;
  const model::DerivedMotion dm = model::acceleration_from_displacement(x, k.resample, k.smooth);
  rate0 = dm.initial_rate;
  return dm.acceleration;
}

// The vehicle's initial velocity component of a channel given as a displacement or velocity comes
// from the history; a nonzero value in `vehicle.initial_*velocity` would contradict it.
void set_initial_rate(Reader& r, const Field& ch, const Channel& c, double rate0, model::VehiclePulse& v) {
  double& slot = c.linear ? v.v0[c.index] : v.w0[c.index];
  if (slot != 0.0)
    r.error(ch, std::string("the initial ") + (c.linear ? "velocity" : "angular velocity") + " of channel " +
                    c.key + " follows from its history (" + fmt(rate0) +
                    "); remove the nonzero vehicle.initial_" + (c.linear ? "" : "angular_") + "velocity component");
  slot = rate0;
}

void read_channel(Reader& r, const Field& ch, const Field& pulse, const Channel& c, double time_scale,
                  const std::string& base_dir, model::VehiclePulse& v) {
  if (!r.expect_map(ch)) return;
  r.check_keys(ch, {"unit", "scale", "points", "csv", "time_column", "column", "resample", "smooth"});
  const auto unit = read_unit(r, ch, c);
  double scale = 1.0;  // e.g. -1: a z-up laboratory axis into SAE J211's z down
  r.get(ch, "scale", scale);
  Conditioning k;
  r.get(ch, "resample", k.resample, Limit::Positive);
  r.get(ch, "smooth", k.smooth, Limit::Positive);
  model::Table t;
  const bool ok = read_channel_points(r, ch, pulse, base_dir, t);
  if (!ok || !unit) return;
  for (double& x : t.x) x *= time_scale;
  for (double& y : t.y) y *= unit->scale * scale;
  if (!check_finite(r, ch, t, false)) return;
  k.resample *= time_scale;
  k.smooth *= time_scale;
  if (k.resample > 0.0 && !check_sample_count(r, ch, t, k.resample, time_scale)) return;
  if (unit->order < 2 && t.x.size() < 3)
    return r.error(ch, "a velocity or displacement history needs at least 3 points");
  if (unit->order == 2 && t.x.size() >= 2 && (k.resample > 0.0 || k.smooth > 0.0))
    t = model::smooth_moving_average(model::resample_uniform(t, k.resample), k.smooth);
  if (unit->order < 2) {
    double rate0 = 0.0;
    t = derive_acceleration(t, unit->order, k, rate0);
    set_initial_rate(r, ch, c, rate0, v);
    if (!check_finite(r, ch, t, true)) return;
  }
  check_peak(r, ch, t, c.linear);
  (c.linear ? v.linear : v.angular)[c.index] = std::move(t);
}
}  // namespace

void read_pulse(Reader& r, const Field& pulse, const std::string& base_dir, model::VehiclePulse& out) {
  if (!r.expect_map(pulse)) return;
  r.check_keys(pulse, {"time_unit", "axes", "csv", "time_column", "x", "y", "z", "rx", "ry", "rz"});
  double time_scale = 1.0;
  if (const auto f = r.optional(pulse, "time_unit"))
    if (const auto u = r.choice(*f, {"s", "ms"}, "time unit")) time_scale = *u == "ms" ? 1e-3 : 1.0;
  if (const auto f = r.optional(pulse, "axes"))
    if (const auto a = r.choice(*f, {"vehicle", "inertial"}, "axes")) out.linear_inertial = *a == "inertial";
  for (const Channel& c : kChannels)
    if (const auto ch = r.optional(pulse, c.key)) read_channel(r, *ch, pulse, c, time_scale, base_dir, out);
}

}  // namespace occusim::scenario::detail
