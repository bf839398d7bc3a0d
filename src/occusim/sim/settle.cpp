#include "occusim/sim/settle.hpp"

#include <algorithm>

#include "occusim/setup/fit_elements.hpp"

namespace occusim::sim {

namespace {

// m with the vehicle at rest (no pulse, no velocity) and no pretensioner firing; belts fastened
// or not.
model::Model at_rest(const model::Model& m, bool belts_fastened) {
  model::Model still = m;
  still.vehicle = model::VehiclePulse{};
  for (model::Belt& b : still.belts) {
    b.pretensioner = model::Pretensioner{};
    b.fastened = belts_fastened;
  }
  return still;
}

// The root segment's mass centre at the start of the first phase and at the end of the last [m].
struct RootTrack {
  Vec3 first = Vec3::Zero(), last = Vec3::Zero();
};

// One damped settling run of `still` from the coordinates and element states of `from` (with
// still's initial speeds: relative to the vehicle at rest, zero); returns `from` with the final
// coordinates and element states (its speeds unchanged: the scenario's).
model::State settle_phase(const model::Model& still, const model::State& from, const Options& opt,
                          const SettleOptions& so, RootTrack& root, SettleResult& out) {
  Options o = opt;
  o.duration = so.duration;
  o.output_rate = 1.0 / so.duration;  // samples at 0 and at the end only
  o.settle_damping = so.damping;
  model::State start = model::initial_state(still);
  start.q = from.q;
  start.w = from.w;
  model::State last = start;
  const bool first_phase = out.phases == 0;
  out.run = run(still, start, o, [&](const model::State& s, const model::Data& d) {
    last = s;
    if (s.t > 0.0) root.last = d.seg.front().p_IG;
    else if (first_phase) root.first = d.seg.front().p_IG;
  });
  ++out.phases;
  model::State settled = from;
  if (!out.run.completed()) return settled;
  settled.q = last.q;
  settled.w = last.w;
  out.residual_speed = last.u.size() ? last.u.cwiseAbs().maxCoeff() : 0.0;
  out.pelvis_shift = (root.last - root.first).norm();
  return settled;
}

// Fits the belts without pretension again on the posture of s: their slack is measured there.
// Returns what could not be fitted of those belts.
std::vector<forces::FitProblem> refit_slack_belts(model::Model& m, const model::State& s) {
  model::Model refit = m;
  std::vector<forces::FitProblem> problems;
  for (forces::FitProblem& p : setup::fit_elements(refit, s))
    if (p.kind == model::ElementKind::belts && !(m.belts[static_cast<std::size_t>(p.element)].pretension > 0.0))
      problems.push_back(std::move(p));
  for (std::size_t i = 0; i < m.belts.size(); ++i)
    if (!(m.belts[i].pretension > 0.0)) m.belts[i] = refit.belts[i];
  return problems;
}

// The context of a problem found on the settled occupant.
void on_settled_occupant(std::vector<forces::FitProblem>& problems) {
  for (forces::FitProblem& p : problems) {
    p.message += " (fitted on the settled occupant, settle.fit_belts)";
    if (p.key.ends_with(".pretensioner.length"))
      p.message += ": give a shorter length, or settle.fit_belts: false to fit the belt on the initial posture";
  }
}

bool any_pretension(const model::Model& m) {
  return std::any_of(m.belts.begin(), m.belts.end(), [](const model::Belt& b) { return b.pretension > 0.0; });
}

}  // namespace

SettleResult settle(const model::Model& m, const Options& opt, const SettleOptions& so) {
  SettleResult out;
  out.model = m;
  out.state = model::initial_state(m);
  if (!(so.duration > 0.0)) return out;
  const bool fit = so.fit_belts && !m.belts.empty();
  RootTrack root;
  out.state = settle_phase(at_rest(m, !fit), out.state, opt, so, root, out);
  if (!out.run.completed() || !fit) return out;
  out.fit_problems = setup::fit_elements(out.model, out.state);  // buckled and snugged on the settled occupant
  on_settled_occupant(out.fit_problems);
  if (!out.fit_problems.empty() || !any_pretension(out.model)) return out;
  out.state = settle_phase(at_rest(out.model, true), out.state, opt, so, root, out);
  if (out.run.completed()) out.fit_problems = refit_slack_belts(out.model, out.state);  // snug on the final posture
  on_settled_occupant(out.fit_problems);
  return out;
}

}  // namespace occusim::sim
