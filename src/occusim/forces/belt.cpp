// Belt loads: one continuous tension-only webbing with frictionless slip through its points
// (model/belt.hpp, docs/belts.md). Every loop walks the points in order, so nothing is stored.
#include "occusim/forces/belt.hpp"
#include "occusim/forces/elements.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace occusim::forces {

namespace {

// Below this a straight stretch has no defined direction and carries no force [m].
constexpr double kMinStretch = 1e-12;

Vec3 unit_or_zero(const Vec3& v) {
  const double n = v.norm();
  return n > kMinStretch ? Vec3(v / n) : Vec3::Zero();
}

Vec3 point_position(const model::BeltPoint& pt, const model::Data& d) { return attachment_position(pt.segment, pt.p, d); }

// Last slope of a table (the extension beyond its last point).
double last_slope(const model::Table& t) {
  const std::size_t n = t.x.size();
  return n < 2 ? 0.0 : (t.y[n - 1] - t.y[n - 2]) / (t.x[n - 1] - t.x[n - 2]);
}

// Length L and its rate dL/dt = sum of u_i . (v_{i+1} - v_i), u_i the unit vector of stretch i.
void length_and_rate(const model::Belt& b, const model::Data& d, double& L, double& L_dot) {
  L = L_dot = 0.0;
  BeltPointMotion a = belt_point_motion(b.points[0], d);
  for (std::size_t i = 1; i < b.points.size(); ++i) {
    const BeltPointMotion c = belt_point_motion(b.points[i], d);
    const Vec3 r = c.p - a.p;
    L += r.norm();
    L_dot += unit_or_zero(r).dot(c.v - a.v);
    a = c;
  }
}

// Force T (u_prev + u_next) on every body point (T u along its one stretch at an end), added to its
// segment as a force through G and the couple (p - p_IG) x f; the force in vehicle axes to channels.
void apply_point_forces(const model::Belt& b, double T, model::Data& d) {
  const int n = static_cast<int>(b.points.size());
  const Mat3 R_VI = d.vehicle.R_IV.transpose();
  int channel = b.channels.points;
  Vec3 p_prev = Vec3::Zero(), p = point_position(b.points[0], d), p_next = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    if (i + 1 < n) p_next = point_position(b.points[i + 1], d);
    const model::BeltPoint& pt = b.points[i];
    if (pt.on_body()) {
      Vec3 f = Vec3::Zero();
      if (i > 0) f += unit_or_zero(p_prev - p);
      if (i + 1 < n) f += unit_or_zero(p_next - p);
      f *= T;
      auto& sd = d.seg[pt.segment];
      sd.F += f;
      sd.M += (p - sd.p_IG).cross(f);
      d.element_out.segment<3>(channel) = R_VI * f;
      channel += 3;
    }
    p_prev = p;
    p = p_next;
  }
}

void write_parts(const model::Belt& b, double T, model::Data& d) {
  int channel = b.channels.parts;
  for (const model::BeltPart& part : b.parts) {
    double length = 0.0;
    for (int i = part.from; i < part.to; ++i) length += belt_segment_length(b, d, i);
    d.element_out[channel++] = T;  // frictionless slip: one tension along the whole webbing
    d.element_out[channel++] = length;
  }
}

void apply_belt(const model::Belt& b, const model::State& s, model::Data& d) {
  double L = 0.0, L_dot = 0.0;
  length_and_rate(b, d, L, L_dot);
  const double payout = b.limiter.active() ? s.w[b.state_offset] : 0.0;
  const BeltTension bt = b.fastened ? belt_tension(b, L, L_dot, s.t, payout) : BeltTension{};
  if (b.limiter.active()) d.wdot[b.state_offset] = bt.payout_rate;
  const model::BeltChannels& c = b.channels;
  d.element_out[c.tension] = bt.tension;
  d.element_out[c.length] = L;
  d.element_out[c.strain] = bt.strain;
  if (c.payout >= 0) d.element_out[c.payout] = payout;
  if (c.retraction >= 0) d.element_out[c.retraction] = b.pretensioner.retraction(s.t);
  write_parts(b, bt.tension, d);
  apply_point_forces(b, bt.tension, d);
}

}  // namespace

BeltPointMotion belt_point_motion(const model::BeltPoint& pt, const model::Data& d) {
  return attachment_motion(pt.segment, pt.p, d);
}

double belt_segment_length(const model::Belt& b, const model::Data& d, int i) {
  return (point_position(b.points[i + 1], d) - point_position(b.points[i], d)).norm();
}

double belt_length(const model::Belt& b, const model::Data& d) {
  double L = 0.0;
  for (int i = 0; i + 1 < static_cast<int>(b.points.size()); ++i) L += belt_segment_length(b, d, i);
  return L;
}

double belt_elastic_tension(const model::Belt& b, double strain) {
  if (strain <= 0.0) return 0.0;
  if (b.table.empty()) return b.stiffness * strain;
  if (strain >= b.table.x.back()) return b.table.y.back() + last_slope(b.table) * (strain - b.table.x.back());
  return b.table(strain);  // below the first strain: its force, 0 (the loader checks it)
}

double belt_strain_at(const model::Belt& b, double tension) {
  if (b.table.empty()) return tension / b.stiffness;
  const auto& x = b.table.x;
  const auto& y = b.table.y;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    if (y[i + 1] >= tension && y[i + 1] > y[i]) return x[i] + (tension - y[i]) * (x[i + 1] - x[i]) / (y[i + 1] - y[i]);
  return x.back() + (tension - y.back()) / last_slope(b.table);
}

BeltTension belt_tension(const model::Belt& b, double L, double L_dot, double t, double payout) {
  BeltTension out;
  const double L_r = b.reference_length - b.pretensioner.retraction(t) + payout;
  out.unstretched_length = L_r;
  out.strain = (L - L_r) / L_r;
  if (out.strain <= 0.0) return out;  // slack: no tension, no payout
  const double e = out.strain;
  // de/dt = L_dot / L_r - (1 + e) dL_r/dt / L_r, dL_r/dt = -retraction_rate + payout_rate;
  // `rate_fixed` is de/dt without the payout term, `per_payout` the coefficient of the payout rate.
  const double rate_fixed = (L_dot + (1.0 + e) * b.pretensioner.retraction_rate(t)) / L_r;
  const double per_payout = (1.0 + e) / L_r;
  const double trial = std::max(0.0, belt_elastic_tension(b, e) + b.damping * rate_fixed);
  if (b.limiter.active() && trial > b.limiter.force) {
    // T = trial - damping * per_payout * w' = force + payout_damping * w'  (linear in w')
    out.payout_rate = (trial - b.limiter.force) / (b.limiter.payout_damping + b.damping * per_payout);
    out.tension = b.limiter.force + b.limiter.payout_damping * out.payout_rate;
  } else {
    out.tension = trial;
  }
  return out;
}

double belt_reference_length(const model::Belt& b, double initial_length) {
  if (b.pretension > 0.0) return initial_length / (1.0 + belt_strain_at(b, b.pretension));
  return initial_length + b.slack;
}

namespace {
// Below this a stretch is taken as two coincident points, with no direction [m].
constexpr double kCoincident = 1e-6;

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::string belt_key(std::size_t i, const std::string& rest) {
  return std::string(model::element_type(model::ElementKind::belts).section) + "[" + std::to_string(i) + "]." + rest;
}
}  // namespace

void fit_belts(model::Model& m, const model::Data& d, std::vector<FitProblem>& problems) {
  for (std::size_t i = 0; i < m.belts.size(); ++i) {
    model::Belt& b = m.belts[i];
    for (int j = 0; j + 1 < static_cast<int>(b.points.size()); ++j)
      if (belt_segment_length(b, d, j) < kCoincident)
        problems.push_back({model::ElementKind::belts, static_cast<int>(i), belt_key(i, "points[" + std::to_string(j + 1) + "]"),
                            "coincides with points[" + std::to_string(j) +
                                "] on the pose the belt is fitted to (less than 1 micrometre apart); the webbing "
                                "between them has no direction"});
    b.initial_length = belt_length(b, d);
    b.reference_length = belt_reference_length(b, b.initial_length);
    if (b.pretensioner.active() && !(b.reference_length > b.pretensioner.length))
      problems.push_back({model::ElementKind::belts, static_cast<int>(i), belt_key(i, "pretensioner.length"),
                          "retracts " + metres(b.pretensioner.length) + " m of a webbing only " +
                              metres(b.reference_length) + " m long (unstretched) on the pose belt \"" + b.name +
                              "\" is fitted to"});
  }
}

// Allowance for a pretensioner's work: kPretensionerForce [N] along its retraction length [m].
ActiveEnergy active_energy_belts(const model::Model& m, const model::Data&) {
  constexpr double kPretensionerForce = 1e4;  // [N] the largest force assumed of a pretensioner
  ActiveEnergy e;
  for (const model::Belt& b : m.belts) e.energy += kPretensionerForce * b.pretensioner.length;
  return e;
}

void apply_belts(const model::Model& m, const model::State& s, model::Data& d) {
  for (const model::Belt& b : m.belts)
    if (b.points.size() >= 2) apply_belt(b, s, d);
}

}  // namespace occusim::forces
