// ISO/TS 18571:2014, "Road vehicles -- Objective rating metric for non-ambiguous signals": the
// rating of how well a computed signal (the comparison, e.g. a simulation) matches a measured one
// (the reference, e.g. a test), as four sub-scores in [0, 1] and their weighted sum:
//
//   R = w_Z Z + w_P E_P + w_M E_M + w_S E_S,   w = 0.4, 0.2, 0.2, 0.2          (ISO/TS 18571, 6.1)
//
//   Z    corridor score: inner/outer corridors of half-width a0, b0 times max|reference|    (6.2)
//   E_P  phase score: the time shift that maximizes the cross-correlation, up to eps_P of the
//        interval                                                                         (6.3)
//   E_M  magnitude score: relative L1 difference after the phase shift and dynamic time
//        warping                                                                          (6.3)
//   E_S  slope score: relative L1 difference of the smoothed derivatives after the phase shift (6.3)
//
// Grades: excellent R > 0.94, good R > 0.8, fair R > 0.58, else poor.
// Sources (docs/validation.md, "The rating"): the clause structure from the standard's public
// preview (ISO/TS 18571:2014, contents: 6.1 overall rating, 6.2 corridor score, 6.3 phase,
// magnitude and slope scores); the parameter values (a0, b0, kZ = 2, eps_P = 0.2, kP = kM = kS = 1,
// eps_M = 0.5, eps_S = 2, a 10 % DTW band, a 9-point derivative smoothing, the weights and grades)
// from issue 8 and as documented by the Altair Compose `iso18571` reference and the open
// implementation github.com/yeonsoo-p/ISO18571 (read for the definitions only; no code taken).
// The full standard text was not available, so ties and end effects are our choices, stated per file.
// Both signals must be sampled on the same uniform grid (the standard asks for 10 kHz; see
// resample.hpp). Every function here is pure.
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace occusim::compare {

struct Iso18571Params {
  double a0 = 0.05;     // inner corridor half-width, fraction of max|reference|
  double b0 = 0.5;      // outer corridor half-width, fraction of max|reference|
  double k_z = 2.0;     // corridor exponent
  double eps_p = 0.2;   // largest allowed time shift, fraction of the number of samples
  double k_p = 1.0;     // phase exponent
  double eps_m = 0.5;   // magnitude error that scores zero
  double k_m = 1.0;     // magnitude exponent
  double eps_s = 2.0;   // slope error that scores zero
  double k_s = 1.0;     // slope exponent
  double dtw_band = 0.1;  // Sakoe-Chiba band of the time warping, fraction of the number of samples
  int slope_points = 9;   // centred moving average over this many derivative samples
  double w_z = 0.4, w_p = 0.2, w_m = 0.2, w_s = 0.2;  // weights of the overall rating
};

struct Iso18571Rating {
  double corridor = 0.0;   // Z
  double phase = 0.0;      // E_P
  double magnitude = 0.0;  // E_M
  double slope = 0.0;      // E_S
  double overall = 0.0;    // R
  std::string grade;       // excellent | good | fair | poor
  int shift = 0;           // samples; > 0: the comparison lags the reference
  double correlation = 0.0;      // Pearson correlation at that shift
  double magnitude_error = 0.0;  // eps_mag before scoring
  double slope_error = 0.0;      // eps_slope before scoring
};

// The phase-shifted pair: the overlap of the two signals when the comparison is moved back by
// `shift` samples, so that comparison[i + shift] faces reference[i].
struct PhaseAlignment {
  int shift = 0;
  double correlation = 0.0;
  std::vector<double> reference, comparison;  // equal lengths
};

// ---- one sub-metric per file ------------------------------------------------------------------
// corridor.cpp
double corridor_score(std::span<const double> reference, std::span<const double> comparison,
                      const Iso18571Params& p);
// phase.cpp
PhaseAlignment phase_align(std::span<const double> reference, std::span<const double> comparison,
                           double eps_p);
double phase_score(int shift, std::size_t samples, const Iso18571Params& p);
// magnitude_dtw.cpp: the warping path of two equal-length signals and the magnitude error on it.
double magnitude_error(std::span<const double> reference, std::span<const double> comparison,
                       double band_fraction);
// slope.cpp
std::vector<double> smoothed_derivative(std::span<const double> y, double dt, int points);
double slope_error(std::span<const double> reference, std::span<const double> comparison, double dt,
                   int points);

// The most samples a rating takes (issue 18, item 10): the phase search and the time warping cost
// O(N^2 eps_P) and O(N^2 band) operations and the warping N (2 band N + 1) / 4 bytes, 125 MB here
// (5 s at the standard's 10 kHz). `occusim compare` refuses a longer interval or a higher --rate.
constexpr std::size_t kMaxRatingSamples = 50000;

// ---- the whole rating (iso18571.cpp) ----------------------------------------------------------
// Score of a relative error e against the error eps that scores zero: ((eps - e) / eps)^k, clipped to
// [0, 1] (the standard's form for the phase, magnitude and slope scores).
double error_score(double e, double eps, double k);
std::string iso18571_grade(double overall);
// Throws std::invalid_argument unless both signals have the same length, from 3 to
// kMaxRatingSamples, and dt > 0.
Iso18571Rating iso18571(std::span<const double> reference, std::span<const double> comparison, double dt,
                        const Iso18571Params& p = {});

}  // namespace occusim::compare
