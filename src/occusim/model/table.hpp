// Piecewise-linear table y(x): the seed's straight-line approximation of a pulse.
#pragma once
#include <vector>

namespace occusim::model {

struct Table {
  std::vector<double> x;  // strictly increasing abscissae
  std::vector<double> y;  // ordinates, same length as x

  bool empty() const { return x.empty(); }
  // Linear interpolation; outside [x.front(), x.back()] the end value is held.
  // An empty table is zero everywhere; otherwise a NaN argument gives NaN (here and below).
  double operator()(double at) const;
  // Slope dy/dx at `at` (right-sided at breakpoints; zero outside the table).
  double slope(double at) const;
  // Integral of y from x.front() to `at` (the end values held outside; negative below x.front()).
  double integral(double at) const;
};

}  // namespace occusim::model
