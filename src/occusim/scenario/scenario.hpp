// Scenario: a YAML file -> an immutable model::Model plus run options (docs/architecture.md "What flows").
//
// Parsing happens only here. Every mistake found in a file is reported, not just the first, as a
// Diagnostic naming the file, the line and column, and the YAML key path (docs/architecture.md decision 8):
//   scenario.yaml:42:5: segments[3].parent: unknown segment "torso2"; expected "vehicle" or one of: ...
// The schema is documented in docs and in tests/data/scenarios/*.yaml; units are SI throughout.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <map>
#include <string>
#include <vector>

#include "occusim/model/model.hpp"
#include "occusim/sim/channels.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/sim/settle.hpp"

namespace occusim::scenario {

// `injury:` -- which segments and joints the injury criteria read (docs/injury.md). An empty name
// means the default: the built-in occupant's name if the model has it, else that criterion is left out.
struct InjurySpec {
  std::string head;         // segment: HIC15, HIC36 (acceleration of its mass centre), BrIC (angular velocity)
  std::string chest;        // segment: 3 ms clip (default "upper_torso")
  std::string upper_neck;   // joint: Nij, neck tension and compression (default "head_neck")
  std::string femur_left;   // joint: femur axial force (default "hip_left")
  std::string femur_right;  // joint (default "hip_right")
  double neck_moment_offset = 0.0;  // D [m] in Mocy = My - D Fx (0: the joint is the occipital condyle)
};

// `plots:` -- which channels a run's figures show (docs/examples.md "plots: format"). Written to
// OUTDIR/plots.json by `occusim run`, drawn by `occusim plot` and by the HTML report, so the
// figures of a scenario are defined once, in its file. Plotted value = channel value * scale,
// shown in `unit`.
struct PlotAxis {
  std::string channel;  // CSV channel name without the " [unit]" suffix, e.g. "head.cg.pos.veh.x"
  std::string label;    // legend / axis text
  std::string unit;     // unit of value * scale, e.g. "ms"
  double scale = 1.0;
};

struct PlotSpec {
  std::string name;   // file-name safe: letters, digits, '_', '-'
  std::string title;
  PlotAxis x;         // default: time in ms
  std::vector<PlotAxis> y;  // one or more series
};

// One error in a scenario file. line and column are 1-based; 0 when unknown (e.g. unreadable file).
struct Diagnostic {
  std::string file;
  int line = 0, column = 0;
  std::string path;     // YAML key path, e.g. "segments[3].joint.type"; empty for the whole file
  std::string message;  // what was found and what was expected
  // "FILE:LINE:COL: path: message" (the location and path parts are left out when unknown).
  std::string str() const;
};

inline sim::Options scenario_run_defaults() {
  sim::Options o;
  o.duration = 0.0;
  o.output_rate = 10000.0;
  return o;
}

struct Scenario {
  std::string file;  // the scenario file name, as given (for messages and reports)
  model::Model model;  // built: model::build() has run and succeeded
  // The run (`duration`, `integrator:`, `output.rate`): sim::Options's defaults but for the output
  // rate, 10 kHz, enough for CFC 1000 (injury/cfc_filter.hpp); `duration` is required.
  sim::Options run = scenario_run_defaults();
  sim::ChannelSpec channels;  // what the run's channels include beyond every model's (`output.lab_channels`)
  sim::SettleOptions settle;  // `settle:` -- a damped settling run before the pulse (sim/settle.hpp)
  InjurySpec injury;
  std::vector<PlotSpec> plots;  // the file's `plots:`, else default_plots(model, channels) (load_plots.cpp)
  // Where every key and list item of the file is, by YAML key path ("belts[0].pretensioner.length"),
  // for the checks made after loading: the work estimate (work_estimate.hpp) and the belts fitted
  // on the settled occupant (setup/fit_elements.hpp); a key left at its default is absent.
  std::map<std::string, Diagnostic> key_sites;
};

// Where `path` is in sc's file (Scenario::key_sites), message empty; line 0 when it is not there.
Diagnostic site(const Scenario& sc, const std::string& path);

// At most this many diagnostics are kept (the first in file order), then one "and N more errors":
// a broken generated file can have an error per line, and nobody reads past the first screens.
inline constexpr std::size_t kMaxDiagnostics = 50;

// Thrown by load_file / load_string with every diagnostic found; what() joins them with newlines.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<Diagnostic> diagnostics);
  std::vector<Diagnostic> diagnostics;
};

// Reads, validates and builds a scenario. CSV pulse files are resolved against the file's directory.
// Throws ScenarioError (also for an unreadable file or a YAML syntax error).
Scenario load_file(const std::string& path);

// Same, from text in memory; `file_name_for_messages` labels the diagnostics and CSV paths are
// resolved against `base_dir_for_csv`.
// The figures of a scenario without `plots:`: vehicle pulse, head and chest acceleration, belt
// forces, seat-pan force, head pitch and excursion relative to the vehicle (those whose channels
// the model has).
std::vector<PlotSpec> default_plots(const model::Model& m, const sim::ChannelSpec& spec);

Scenario load_string(const std::string& yaml_text, const std::string& file_name_for_messages,
                     const std::string& base_dir_for_csv = ".");

}  // namespace occusim::scenario
