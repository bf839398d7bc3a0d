// Time histories to be compared: reading one column of a CSV file against its time column, and
// resampling onto the uniform grid that ISO/TS 18571 needs (both signals on one grid).
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace occusim::compare {

struct Curve {
  std::vector<double> t;  // strictly increasing, in time_unit
  std::vector<double> y;  // in unit
  std::string time_unit, unit;  // from the header's " [unit]" suffixes; "" when absent
};

// Column `column` of CSV file `path` against column `time_column` ("" = the first column).
// Read by output::read_channels_csv (the same format and checks as every time-history CSV); header
// cells match with or without a trailing " [unit]". Throws std::runtime_error naming the file, line
// and what was expected.
Curve read_curve(const std::string& path, const std::string& column, const std::string& time_column = "");

// A unit's factor to SI and its dimension ("length", "acceleration", ...), for the units occusim's
// channels and crash-test data use: s ms, m cm mm, m/s km/h, m/s^2 g, rad deg, rad/s deg/s,
// rad/s^2 deg/s^2, N kN, N m (Nm), kg, "" and "1" (dimensionless). Unknown: nullopt.
struct SiUnit {
  double factor;
  std::string dimension;
};
std::optional<SiUnit> si_unit(const std::string& unit);

// The number of grid points t0 + i * dt in [t0, t1] (resample_uniform's), as a double so that a
// huge count does not overflow: floor((t1 - t0) / dt + 1e-9) + 1.
double uniform_count(double t0, double t1, double dt);

// y at t0 + i * dt, i = 0 .. floor((t1 - t0) / dt + 1e-9), by linear interpolation; the grid must
// lie inside [c.t.front(), c.t.back()] (throws std::invalid_argument otherwise).
std::vector<double> resample_uniform(const Curve& c, double t0, double t1, double dt);

}  // namespace occusim::compare
