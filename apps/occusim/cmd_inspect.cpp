// `occusim check SCENARIO` and `occusim channels SCENARIO`: validate a scenario, list its columns.
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "occusim/sim/channels.hpp"

namespace occusim::cli {

std::optional<scenario::Scenario> load_or_report(const std::string& file) {
  try {
    return scenario::load_file(file);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
  }
  return std::nullopt;
}

bool work_within_limits(const scenario::Scenario& sc, const scenario::WorkEstimate& w, bool force) {
  const auto errors = scenario::work_limit_errors(sc, w);
  for (const auto& d : errors) std::cerr << (force ? "warning: " : "") << d.str() << "\n";
  if (!errors.empty() && force) std::cerr << "warning: --force: going ahead beyond the limits\n";
  return errors.empty() || force;
}

namespace {

// "work: 20000 steps (rk4 at step 1e-05 s) + 0 settling steps; output 201 rows x 62 columns ..." (issue 18, item 9).
std::string estimate_text(const scenario::Scenario& sc, const scenario::WorkEstimate& w) {
  const bool rk4 = sc.run.method == sim::Options::Method::Rk4;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "work: %s%.6g steps (%s %g s) + %.6g settling steps; output %.6g rows x %.6g columns = %.4g "
                "values, about %.3g MB of CSV; memory for dense matrices %.3g MB (%s); pulse %.6g points",
                rk4 ? "" : "at least ", w.steps, rk4 ? "rk4 at step" : "dopri5 at max_step",
                rk4 ? sc.run.rk4_step : sc.run.max_step, w.settle_steps, w.rows, w.columns, w.values,
                w.output_bytes / 1e6, w.dense_bytes / 1e6,
                sc.run.formulation == dynamics::Formulation::Kane ? "kane" : "aba",
                w.pulse_points);
  return buf;
}

int check(const std::string& file, bool force) {
  const auto sc = load_or_report(file);
  if (!sc) return kExitScenario;
  const auto work = scenario::estimate_work(*sc, sim::channel_list(sc->model, sc->channels).size());
  if (!work_within_limits(*sc, work, force)) return kExitScenario;
  std::cout << file << ": ok: " << sc->model.segments.size() << " segments, " << sc->model.nv
            << " generalized speeds, " << sc->model.total_mass() << " kg, " << sc->run.duration << " s\n"
            << estimate_text(*sc, work) << "\n";
  return kExitOk;
}

int channels(const std::string& file) {
  const auto sc = load_or_report(file);
  if (!sc) return kExitScenario;
  for (const auto& c : sim::channel_list(sc->model, sc->channels)) std::cout << c.header() << "\n";
  return kExitOk;
}

}  // namespace

void add_check(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("check", "Validate a scenario file without running it");
  auto file = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  cmd->add_option("scenario", *file, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--force", *force, "Accept a scenario beyond the work and output limits (warn only)");
  cmd->callback([file, force, &exit_code] { exit_code = check(*file, *force); });
}

void add_channels(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("channels", "List the output channels (CSV columns) of a scenario");
  auto file = std::make_shared<std::string>();
  cmd->add_option("scenario", *file, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->callback([file, &exit_code] { exit_code = channels(*file); });
}

}  // namespace occusim::cli
