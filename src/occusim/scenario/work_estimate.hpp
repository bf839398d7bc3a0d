// How much work and output a scenario asks for, estimated before anything runs (issue 18, item 9):
// `occusim check` prints the estimate, and `occusim check` and `occusim run` refuse (exit 2, the key
// at fault in the loader's Diagnostic format) a scenario beyond these limits unless given --force.
//
// Limits, and why:
//   kMaxSteps          1e9 integration steps (the run's and the settling's): about 5 h of CPU
//                      for the 12-segment occupant at ~20 us a step; `integrator.max_step: 1e-11`
//                      asked for 2e10 and spun for hours.
//   kMaxOutputValues   1e8 output values (rows x columns): about 2 GB of channels.csv (~20 bytes a
//                      value); `duration: 1e9` or `output.rate: 1e9` filled the disk at 150 MB/s.
//   kMaxDenseBytes     2 GB of dense matrices: Kane's formulation keeps a_pq and its factor,
//                      2 nv^2 doubles (10,000 segments: 13 GB); the articulated-body path
//                      (the default) keeps none (model/data.hpp).
//   model::kMaxResampledPoints 1e6 points per resampled pulse channel (`resample:`), 16 MB:
//                      checked while loading, before the grid is made (load_pulse.cpp; `resample:
//                      1e-12` made 2e11 and took all memory); each point is also a breakpoint.
// The step count is exact for RK4 (duration / step plus the pulse breakpoints) and a lower bound
// for Dopri5 (at max_step; its steps are often smaller).
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "occusim/scenario/scenario.hpp"

namespace occusim::scenario {

constexpr double kMaxSteps = 1e9;
constexpr double kMaxOutputValues = 1e8;
constexpr double kMaxDenseBytes = 2e9;
constexpr double kCsvBytesPerValue = 20.0;  // shortest round-trip doubles and a comma, on average

// Counts are doubles: a mistaken scenario's counts overflow any integer (1e9 s at 1e9 Hz).
struct WorkEstimate {
  double steps = 0.0;         // integration steps of the run (Dopri5: at least)
  double settle_steps = 0.0;  // of the settling phases (settle.duration, one or two phases)
  double rows = 0.0;          // output samples: floor(duration * output.rate) + 1
  double columns = 0.0;       // output channels
  double values = 0.0;        // rows x columns
  double output_bytes = 0.0;  // channels.csv, about values x kCsvBytesPerValue
  double dense_bytes = 0.0;   // dense nv x nv matrices (Kane only)
  double pulse_points = 0.0;  // points of the pulse tables (breakpoints), after resampling
};

// The estimate for a loaded scenario with `columns` output channels (sim::channel_list).
WorkEstimate estimate_work(const Scenario& sc, std::size_t columns);

// One diagnostic per limit exceeded, at the key most out of the ordinary (the message names the
// others), at the line and column the loader recorded (Scenario::key_sites; 0 when the key is
// absent and its default applies).
std::vector<Diagnostic> work_limit_errors(const Scenario& sc, const WorkEstimate& w);

}  // namespace occusim::scenario
