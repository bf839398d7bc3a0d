// ISO/TS 18571, 6.1: the overall rating R from the four sub-scores, and its grade (Table 2).
#include "occusim/compare/iso18571.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace occusim::compare {

double error_score(double e, double eps, double k) {
  if (e <= 0.0) return 1.0;
  if (!(e < eps)) return 0.0;
  return std::pow((eps - e) / eps, k);
}

std::string iso18571_grade(double overall) {
  if (overall > 0.94) return "excellent";
  if (overall > 0.8) return "good";
  if (overall > 0.58) return "fair";
  return "poor";
}

Iso18571Rating iso18571(std::span<const double> reference, std::span<const double> comparison, double dt,
                        const Iso18571Params& p) {
  if (reference.size() != comparison.size())
    throw std::invalid_argument("ISO/TS 18571: the two signals have different lengths (" +
                                std::to_string(reference.size()) + " and " +
                                std::to_string(comparison.size()) + "); resample them onto one grid");
  if (reference.size() < 3) throw std::invalid_argument("ISO/TS 18571: fewer than 3 samples");
  if (reference.size() > kMaxRatingSamples)
    throw std::invalid_argument("ISO/TS 18571: " + std::to_string(reference.size()) + " samples, more than the " +
                                std::to_string(kMaxRatingSamples) + " a rating takes");
  if (!(dt > 0.0)) throw std::invalid_argument("ISO/TS 18571: the sampling interval must be positive");
  Iso18571Rating r;
  r.corridor = corridor_score(reference, comparison, p);
  const PhaseAlignment a = phase_align(reference, comparison, p.eps_p);
  r.shift = a.shift;
  r.correlation = a.correlation;
  r.phase = phase_score(a.shift, reference.size(), p);
  r.magnitude_error = magnitude_error(a.reference, a.comparison, p.dtw_band);
  r.magnitude = error_score(r.magnitude_error, p.eps_m, p.k_m);
  r.slope_error = slope_error(a.reference, a.comparison, dt, p.slope_points);
  r.slope = error_score(r.slope_error, p.eps_s, p.k_s);
  r.overall = p.w_z * r.corridor + p.w_p * r.phase + p.w_m * r.magnitude + p.w_s * r.slope;
  r.grade = iso18571_grade(r.overall);
  return r;
}

}  // namespace occusim::compare
