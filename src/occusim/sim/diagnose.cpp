// Warnings during a run and the message of a failed run (docs/architecture.md decision 8,
// docs/reliability.md "Numerical failure").
#include <cmath>
#include <numbers>
#include <sstream>

#include "occusim/forces/joint_restraint.hpp"
#include "occusim/math/units.hpp"
#include "occusim/sim/system.hpp"

namespace occusim::sim {

namespace {
// Whether a warning starting with `prefix` was given already (each is given once per run).
bool has_warning_on(const Result& r, const std::string& prefix) {
  for (const auto& w : r.warnings)
    if (w.rfind(prefix, 0) == 0) return true;
  return false;
}
}  // namespace

void check_bryant_singularity(const model::Model& m, const model::State& s, Result& r) {
  constexpr double kLimit = (90.0 - 5.0) * std::numbers::pi / 180.0;
  for (const auto& seg : m.segments) {
    if (seg.joint != model::JointType::Bryant) continue;
    const double beta = s.q[seg.q_index + 1];
    if (std::abs(std::remainder(beta, 2.0 * std::numbers::pi)) < kLimit) continue;
    if (has_warning_on(r, "joint \"" + seg.joint_name + "\"")) continue;
    r.warnings.push_back("joint \"" + seg.joint_name + "\" (bryant): beta within 5 deg of +-90 deg at t = " +
                         std::to_string(s.t) + " s; the angles are near their singularity (use a ball joint)");
  }
}

namespace {
std::string swing_prefix(const model::JointRestraint& e) { return "joint restraint \"" + e.name + "\": swing "; }
std::string cardan_prefix(const model::JointRestraint& e) {
  return "joint restraint \"" + e.name + "\": Cardan lateral angle ";
}
}  // namespace

namespace {
// Adds "<prefix><angle> deg at t = <t> s, <what>" once per run (the warnings of a restraint near
// its angles' singularity).
void warn_once(Result& r, const std::string& prefix, double angle, double t, const char* what) {
  if (has_warning_on(r, prefix)) return;
  std::ostringstream w;
  w.precision(4);
  w << prefix << angle * units::kDegPerRad << " deg at t = " << t << " s, " << what;
  r.warnings.push_back(w.str());
}
}  // namespace

void check_swing_singularity(const model::Model& m, const model::Data& d, double t, Result& r) {
  for (const auto& e : m.joint_restraints) {
    const double lateral = forces::restraint_cardan_lateral(m, d, e);
    if (std::abs(lateral) > forces::kCardanGuard)
      warn_once(r, cardan_prefix(e), lateral, t,
                "within 5 deg of the Cardan singularity at +-90 deg, where its flexion and twist are undefined: "
                "its stops did not hold the limb, and its torques from here on are not meaningful (stiffen its "
                "lateral stop, or use swing_twist angles)");
    const double swing = forces::restraint_swing(m, d, e);
    if (swing > forces::kSwingGuard)
      warn_once(r, swing_prefix(e), swing, t,
                "within 5 deg of the swing-twist singularity at 180 deg, where its flexion and lateral angles "
                "flip: its stops did not hold the limb, and its torques from here on are not meaningful "
                "(stiffen stop_stiffness / stop_cubic, or add a contact that stops the limb)");
  }
}

namespace {
// The joint restraint that writes element channel e, or nullptr.
const model::JointRestraint* restraint_of(const model::Model& m, int e) {
  if (e < 0) return nullptr;
  const model::ScalarChannel& c = m.element_channels[static_cast<std::size_t>(e)];
  if (c.kind != model::ElementKind::joint_restraints || c.element < 0) return nullptr;
  return &m.joint_restraints[static_cast<std::size_t>(c.element)];
}

// First segment whose kinematics or loads are not finite, or -1.
int faulty_segment(const model::Model& m, const model::Data& d) {
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const auto& sd = d.seg[k];
    if (!sd.p_IG.allFinite() || !sd.v_IG.allFinite() || !sd.w_IK.allFinite() || !sd.F.allFinite() ||
        !sd.M.allFinite())
      return static_cast<int>(k);
  }
  return -1;
}

// The first element channel that is not finite, or -1.
int non_finite_channel(const model::Model& m, const model::Data& d) {
  for (std::size_t i = 0; i < m.element_channels.size() && static_cast<Eigen::Index>(i) < d.element_out.size(); ++i)
    if (!std::isfinite(d.element_out[static_cast<Eigen::Index>(i)])) return static_cast<int>(i);
  return -1;
}

// What to change, by the type of the element at fault (element channel `channel`, -1 for none:
// its hint in model/element_types.hpp); a joint restraint that swung through its singularity (now,
// or warned of earlier) is named as such.
std::string hint_for(const model::Model& m, const model::Data& d, const Result& r, int channel, Outcome o) {
  if (const model::JointRestraint* e = restraint_of(m, channel)) {
    if (has_warning_on(r, swing_prefix(*e)) || forces::restraint_swing(m, d, *e) > forces::kSwingGuard)
      return "the joint swung to within 5 deg of its swing-twist singularity at 180 deg: its stops did not "
             "hold the limb (stiffen the restraint's stop_stiffness / stop_cubic, or add a contact that "
             "stops the limb)";
    if (has_warning_on(r, cardan_prefix(*e)) ||
        std::abs(forces::restraint_cardan_lateral(m, d, *e)) > forces::kCardanGuard)
      return "the joint's Cardan lateral angle came within 5 deg of its singularity at +-90 deg: its lateral "
             "stop did not hold the limb (stiffen its stop_stiffness / stop_cubic, or use swing_twist angles)";
  }
  if (o == Outcome::SingularMassMatrix)
    return "a segment may have a degenerate inertia or a joint axis may be ill-defined";
  if (o == Outcome::TooManySteps)
    return "the motion needs far more steps than expected (a stiff contact or restraint?)";
  const std::string step = "; or reduce integrator.step (rk4) / integrator.max_step (dopri5)";
  if (channel >= 0)
    return std::string(model::element_type(m.element_channels[static_cast<std::size_t>(channel)].kind).hint) + step;
  return "check stiffnesses and the pulse units" + step;
}
}  // namespace

int largest_force_channel(const model::Model& m, const model::Data& d) {
  int largest = -1;
  double v_max = 0.0;
  for (std::size_t i = 0; i < m.element_channels.size() && static_cast<Eigen::Index>(i) < d.element_out.size(); ++i) {
    const std::string& unit = m.element_channels[i].unit;
    const double v = std::abs(d.element_out[static_cast<Eigen::Index>(i)]);
    if ((unit == "N" || unit == "N m") && v > v_max) v_max = v, largest = static_cast<int>(i);
  }
  return largest;
}

std::string diagnose_failure(const model::Model& m, const model::Data& d, const EnergyGuard& guard, const Result& r) {
  std::ostringstream msg;
  if (!r.message.empty())
    msg << r.message;
  else
    msg << "numerical failure at t = " << r.t_end << " s: " << to_string(r.outcome);
  if (r.outcome == Outcome::Interrupted) return msg.str();
  const int k = faulty_segment(m, d);
  if (k >= 0) msg << " in segment \"" << m.segments[k].name << "\"";
  // The element at fault: one that is not finite now; else, after a runaway (when the culprit may
  // be unloaded already), the largest force of the run so far; else the largest force now.
  int e = non_finite_channel(m, d);
  double value = e >= 0 ? d.element_out[e] : 0.0, at = r.t_end;
  if (e < 0 && r.outcome == Outcome::RunawayEnergy && guard.peak_channel >= 0)
    e = guard.peak_channel, value = guard.peak_value, at = guard.peak_time;
  else if (e < 0 && (e = largest_force_channel(m, d)) >= 0)
    value = d.element_out[e];
  const std::string channel = e >= 0 ? m.element_channels[e].name : "";
  if (e >= 0)
    msg << "; force element at fault: " << channel << " (" << value << " " << m.element_channels[e].unit
        << " at t = " << at << " s)";
  if (e >= 0 && !std::isfinite(value) && r.t_end == 0.0)  // broken from the start: not a matter of steps
    msg << "; hint: the element's value is not finite at the start of the run: check its points and "
           "parameters for absurd values (units?)";
  else
    msg << "; hint: " << hint_for(m, d, r, e, r.outcome);
  return msg.str();
}

}  // namespace occusim::sim
