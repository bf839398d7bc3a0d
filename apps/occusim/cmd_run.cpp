// `occusim run SCENARIO -o OUTDIR`: settle, simulate, write OUTDIR/channels.csv, summary.json and
// plots.json (the figures the scenario asks for; `occusim plot OUTDIR` draws them).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "cli.hpp"
#include "stop_signal.hpp"
#include "occusim/io/files.hpp"
#include "occusim/io/text.hpp"
#include "occusim/sim/channels.hpp"
#include "occusim/output/csv_writer.hpp"
#include "occusim/output/plots_json.hpp"
#include "occusim/output/injury_channels.hpp"
#include "occusim/output/model_json.hpp"
#include "occusim/output/report.hpp"
#include "occusim/output/summary.hpp"
#include "occusim/sim/run.hpp"
#include "occusim/sim/settle.hpp"

namespace fs = std::filesystem;

namespace occusim::cli {

namespace {

// A one-line progress bar on stderr, only when stderr is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(double duration, bool enabled) : duration_(duration), enabled_(enabled && isatty(2)) {}
  void operator()(double t) {
    if (!enabled_) return;
    const int pct = static_cast<int>(100.0 * t / duration_);
    if (pct == last_) return;
    last_ = pct;
    const int filled = pct / 4;
    std::fprintf(stderr, "\r[%-25.*s] %3d%%  t = %.4f s", filled, "#########################", pct, t);
    std::fflush(stderr);
  }
  void done() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  double duration_;
  bool enabled_;
  int last_ = -1;
};

struct RunArgs {
  std::string file;
  std::string outdir = "results";
  bool quiet = false;
  bool force = false;  // run beyond the work and output limits (issue 18, item 9)
};

// Exit code of a run that did not complete: 128 + N for signal N (docs/reliability.md), else 3.
int incomplete_exit_code(const sim::Result& r) {
  return r.outcome == sim::Outcome::Interrupted ? exit_code_for_signal(r.stop_value) : kExitNumerical;
}

// Everything a finished (or stopped) run leaves in OUTDIR, each file written then renamed into place;
// the report last, since it reads the others (docs/report.md). A run that failed while settling
// writes them all too (no criteria), so that no file of an earlier run is left beside its output.
void write_outputs(const RunArgs& a, const scenario::Scenario& sc, const sim::Result& r,
                   const output::RunInfo& info, const injury::Evaluation* criteria) {
  const fs::path dir(a.outdir);
  nlohmann::json summary = output::summary_json(sc.model, r, info);
  if (criteria) output::add_injury(summary, *criteria);
  output::write_json_file((dir / "summary.json").string(), summary);
  output::write_json_file((dir / "plots.json").string(), output::plots_json(sc.plots));
  output::write_json_file((dir / "model.json").string(), output::model_json(sc));
  output::write_report(a.outdir);
}

// settle's failure (or an interrupt while settling): marked, empty output and the exit code.
int report_settle_failure(const RunArgs& a, const scenario::Scenario& sc, sim::Result& fail,
                          output::CsvWriter& csv, long columns) {
  fail.message = fail.outcome == sim::Outcome::Interrupted
                     ? "interrupted by " + signal_name(fail.stop_value) + " while settling"
                     : "settling failed: " + fail.message;
  fail.t_end = 0.0;
  csv.finish(fail.message);
  const output::RunInfo info{a.file, "channels.csv", 0, columns, sc.run.output_rate, sc.run.duration, 0.0};
  write_outputs(a, sc, fail, info, nullptr);
  std::cerr << a.file << ": " << fail.message << "\n";
  return incomplete_exit_code(fail);
}

// Settles the occupant; what cannot be fitted on the settled occupant (a belt its pretensioner
// would retract completely) is an error of the scenario (exit 2), reported at its key.
std::optional<sim::SettleResult> settle_or_report(const scenario::Scenario& sc, const sim::Options& opt) {
  sim::SettleResult settled = sim::settle(sc.model, opt, sc.settle);
  if (settled.fit_problems.empty()) return settled;
  for (const forces::FitProblem& p : settled.fit_problems) {
    scenario::Diagnostic d = scenario::site(sc, p.key);
    d.message = p.message;
    std::cerr << d.str() << "\n";
  }
  return std::nullopt;
}

int run(const RunArgs& a) {
  const auto loaded = load_or_report(a.file);
  if (!loaded) return kExitScenario;
  const scenario::Scenario& sc = *loaded;
  const model::Model& m = sc.model;
  const auto channels = sim::channel_list(m, sc.channels);
  if (!work_within_limits(sc, scenario::estimate_work(sc, channels.size()), a.force))
    return kExitScenario;  // before anything is written
  const bool created_outdir = fs::create_directories(a.outdir);
  std::optional<io::DirectoryLock> lock;  // one run at a time in OUTDIR (io/files.hpp)
  try {
    lock.emplace(a.outdir);
  } catch (const std::runtime_error& e) {
    std::cerr << "occusim run: " << e.what() << "\n";
    return kExitUsage;
  }
  const StopOnSignal stop;  // SIGINT/SIGTERM stop the run at its next step; partial output is marked
  const std::string csv_path = (fs::path(a.outdir) / "channels.csv").string();
  output::CsvWriter csv(csv_path, channels);
  std::vector<double> row(channels.size());
  output::InjuryRecorder injury_rec(channels, output::injury_channel_map(m, sc.injury));
  const auto t0 = std::chrono::steady_clock::now();
  sim::Options opt = sc.run;
  opt.stop = stop.flag();
  std::optional<sim::SettleResult> fit = settle_or_report(sc, opt);
  if (!fit) {
    csv.discard();  // a scenario error writes nothing
    if (created_outdir) {  // nor leaves the directory it made: the lock file goes while still held
      lock->remove_and_release();
      std::error_code ec;
      fs::remove(a.outdir, ec);
    }
    return kExitScenario;
  }
  sim::SettleResult& settled = *fit;
  if (!settled.run.completed())
    return report_settle_failure(a, sc, settled.run, csv, static_cast<long>(channels.size()));
  if (sc.settle.duration > 0.0 && !a.quiet)
    std::cout << "occusim: settled for " << sc.settle.duration << " s: pelvis moved " << settled.pelvis_shift
              << " m, largest remaining speed " << settled.residual_speed << "\n";
  ProgressBar bar(sc.run.duration, !a.quiet);
  const model::Model& fitted = settled.model;  // the belts fitted to the settled occupant
  sim::Result r = sim::run(
      fitted, settled.state, opt,
      [&](const model::State& s, const model::Data& d) {
        sim::sample_finite(fitted, sc.channels, s, d, channels, row);  // throws before a non-finite row is written
        csv.write_row(row);
        injury_rec.record(row);
      },
      [&](double t) { bar(t); });
  bar.done();
  if (r.outcome == sim::Outcome::Interrupted)
    r.message = "interrupted by " + signal_name(r.stop_value) + " at t = " + std::to_string(r.t_end) + " s";
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  csv.finish(r.completed() ? "" : r.message);
  const output::RunInfo info{a.file, "channels.csv", csv.rows(), static_cast<long>(channels.size()),
                             sc.run.output_rate, sc.run.duration, wall};
  const injury::Evaluation criteria = injury_rec.evaluate(sc.run.output_rate);
  write_outputs(a, sc, r, info, &criteria);
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (!r.completed()) {
    std::cerr << a.file << ": " << r.message << "\nwrote the " << csv.rows()
              << " output rows computed before the stop to " << csv_path << " (marked INCOMPLETE)\n";
    return incomplete_exit_code(r);
  }
  if (!a.quiet)
    std::cout << "occusim: " << io::printable(m.title.empty() ? a.file : m.title) << ": " << csv.rows() << " rows x "
              << channels.size() << " channels, " << r.steps << " steps in " << wall << " s\n"
              << output::injury_table(criteria)  // injury criteria (docs/injury.md)
              << "results in " << a.outdir << "/: channels.csv, summary.json, plots.json, model.json, report.html\n";
  return kExitOk;
}

}  // namespace

void add_run(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run", "Simulate a scenario; writes OUTDIR/channels.csv, summary.json, plots.json, model.json, report.html");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("scenario", a->file, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", a->outdir, "Output directory (created if missing)")->capture_default_str();
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar, no summary line");
  cmd->add_flag("--force", a->force, "Run a scenario beyond the work and output limits (`occusim check`)");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace occusim::cli
