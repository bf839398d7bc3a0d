#include "occusim/scenario/work_estimate.hpp"

#include "occusim/sim/run.hpp"

#include <cmath>
#include <cstdio>

namespace occusim::scenario {

namespace {

// The typical value of each key the work scales with: the key whose value is furthest beyond its
// typical one (by ratio) is the one named at fault.
constexpr double kTypicalDuration = 0.2, kTypicalSettle = 1.0, kTypicalRate = 1e4;
constexpr double kTypicalRk4Step = 1e-5, kTypicalMaxStep = 1e-3;

bool is_rk4(const Scenario& sc) { return sc.run.method == sim::Options::Method::Rk4; }
double step_of(const Scenario& sc) { return is_rk4(sc) ? sc.run.rk4_step : sc.run.max_step; }

double breakpoints_inside(const Scenario& sc) {
  double n = 0.0;
  for (double b : sc.model.breakpoints) n += b > 0.0 && b < sc.run.duration ? 1.0 : 0.0;
  return n;
}

double settle_phases(const Scenario& sc) {
  if (!(sc.settle.duration > 0.0)) return 0.0;
  for (const auto& b : sc.model.belts)
    if (sc.settle.fit_belts && b.pretension > 0.0) return 2.0;
  return 1.0;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

struct Factor {
  std::string path;
  double ratio;  // value against its typical one, > 1 when larger work follows
};

const Factor& at_fault(const std::vector<Factor>& fs) {
  const Factor* worst = &fs.front();
  for (const Factor& f : fs)
    if (f.ratio > worst->ratio) worst = &f;
  return *worst;
}

Diagnostic steps_error(const Scenario& sc, const WorkEstimate& w) {
  const std::string step_key = is_rk4(sc) ? "integrator.step" : "integrator.max_step";
  const double typical = is_rk4(sc) ? kTypicalRk4Step : kTypicalMaxStep;
  std::vector<Factor> fs = {{"duration", sc.run.duration / kTypicalDuration}, {step_key, typical / step_of(sc)}};
  if (w.settle_steps > 0.0) fs.push_back({"settle.duration", sc.settle.duration / kTypicalSettle});
  Diagnostic d = site(sc, at_fault(fs).path);
  d.message = num(sc.run.duration) + " s of simulation and " + num(sc.settle.duration) + " s of settling at " +
              step_key + " " + num(step_of(sc)) + " s are " + (is_rk4(sc) ? "" : "at least ") +
              num(w.steps + w.settle_steps) + " integration steps, more than the limit of " + num(kMaxSteps) +
              ": shorten the duration or enlarge the step (or run with --force)";
  return d;
}

Diagnostic output_error(const Scenario& sc, const WorkEstimate& w) {
  Diagnostic d = site(sc, at_fault({{"duration", sc.run.duration / kTypicalDuration},
                                    {"output.rate", sc.run.output_rate / kTypicalRate}}).path);
  d.message = num(sc.run.duration) + " s at output.rate " + num(sc.run.output_rate) + " Hz give " + num(w.rows) +
              " rows x " + num(w.columns) + " columns = " + num(w.values) + " output values (about " +
              num(w.output_bytes / 1e9) + " GB of CSV), more than the limit of " + num(kMaxOutputValues) +
              ": shorten the duration or lower output.rate (or run with --force)";
  return d;
}

Diagnostic dense_error(const Scenario& sc, const WorkEstimate& w) {
  Diagnostic d = site(sc, "integrator.formulation");
  d.message = "kane with " + std::to_string(sc.model.nv) + " generalized speeds keeps " +
              num(w.dense_bytes / 1e9) + " GB of dense nv x nv matrices, more than the limit of " +
              num(kMaxDenseBytes / 1e9) + " GB: use formulation aba, the default, which keeps none "
              "(or run with --force)";
  return d;
}

}  // namespace

WorkEstimate estimate_work(const Scenario& sc, std::size_t columns) {
  WorkEstimate w;
  const double h = step_of(sc);
  w.steps = std::ceil(sc.run.duration / h - 1e-9) + breakpoints_inside(sc);
  w.settle_steps = settle_phases(sc) * std::ceil(sc.settle.duration / h - 1e-9);
  w.rows = sim::output_sample_count(sc.run.duration, sc.run.output_rate);
  w.columns = static_cast<double>(columns);
  w.values = w.rows * w.columns;
  w.output_bytes = w.values * kCsvBytesPerValue;
  const double nv = sc.model.nv;
  if (sc.run.formulation == dynamics::Formulation::Kane) w.dense_bytes = 2.0 * nv * nv * 8.0;  // a_pq and its factor
  for (const auto* tables : {&sc.model.vehicle.linear, &sc.model.vehicle.angular})
    for (const auto& t : *tables) w.pulse_points += static_cast<double>(t.x.size());
  return w;
}

std::vector<Diagnostic> work_limit_errors(const Scenario& sc, const WorkEstimate& w) {
  std::vector<Diagnostic> out;
  if (!(w.steps + w.settle_steps <= kMaxSteps)) out.push_back(steps_error(sc, w));
  if (!(w.values <= kMaxOutputValues)) out.push_back(output_error(sc, w));
  if (!(w.dense_bytes <= kMaxDenseBytes)) out.push_back(dense_error(sc, w));
  return out;
}

}  // namespace occusim::scenario
