#include "occusim/sim/channels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "occusim/dynamics/joint_loads.hpp"
#include "occusim/math/rotations.hpp"
#include "occusim/math/units.hpp"
#include "occusim/sim/run.hpp"

namespace occusim::sim {

using model::Data;
using model::Model;

namespace {

using units::kDegPerRad;
const char* const kAxes[3] = {"x", "y", "z"};
const char* const kAngles[3] = {"alpha", "beta", "gamma"};

void add3(std::vector<Channel>& c, const std::string& prefix, const std::string& unit) {
  for (const char* a : kAxes) c.push_back({prefix + "." + a, unit});
}

// Position, velocity, acceleration of a point, relative to the vehicle and in R.
void add_point(std::vector<Channel>& c, const std::string& point) {
  for (const char* frame : {"veh", "inertial"}) {
    add3(c, point + ".pos." + frame, "m");
    add3(c, point + ".vel." + frame, "m/s");
    add3(c, point + ".acc." + frame, "m/s^2");
  }
}

struct Point {
  Vec3 p, v, a;  // in R
};

// Kinematics of a point relative to the vehicle frame V, in vehicle axes:
// r = p - p_V; v_rel = v - v_V - w x r; a_rel = a - a_V - alpha x r - w x (w x r) - 2 w x v_rel.
void push_point(const model::VehicleData& veh, const Point& pt, std::vector<double>& row, std::size_t& i) {
  const Vec3 r = pt.p - veh.p_IV;
  const Vec3 v_rel = pt.v - veh.v_IV - veh.w_IV.cross(r);
  const Vec3 a_rel = pt.a - veh.a_IV - veh.alpha_IV.cross(r) - veh.w_IV.cross(veh.w_IV.cross(r)) -
                     2.0 * veh.w_IV.cross(v_rel);
  const Mat3 R_VI = veh.R_IV.transpose();
  for (const Vec3& x : {Vec3(R_VI * r), Vec3(R_VI * v_rel), Vec3(R_VI * a_rel), pt.p, pt.v, pt.a})
    for (int k = 0; k < 3; ++k) row[i++] = x[k];
}

void push3(const Vec3& x, std::vector<double>& row, std::size_t& i) {
  for (int k = 0; k < 3; ++k) row[i++] = x[k];
}

// The parent's parent segment, or -1 when the segment or its parent hangs on the vehicle.
int grandparent(const Model& m, const model::Segment& seg) {
  return seg.parent < 0 ? -1 : m.segments[seg.parent].parent;
}

bool is_lab_segment(const ChannelSpec& spec, std::ptrdiff_t k) {
  return std::find(spec.lab_segments.begin(), spec.lab_segments.end(), static_cast<int>(k)) != spec.lab_segments.end();
}

// Laboratory convention of the head-neck sled tests (NBDL, Ewing & Thomas 1972; the data of
// validation/data/nbdl-15g): x forward, z UP, rotation about y positive in flexion, in the
// inertial frame R. From SAE J211 (z down): x_lab = x, z_lab = -z, flexion = -beta for planar
// motion (a rotation +b about y right is -b about y left). Position from R's origin (the vehicle
// origin at t = 0, i.e. T1's start for the NBDL scenario). Accelerations kinematic, like all others.
void add_lab(std::vector<Channel>& c, const std::string& seg) {
  for (const char* q : {"pos", "acc"})
    for (const char* a : {"x", "z"})
      c.push_back({seg + ".cg.lab." + q + "." + a, std::string(q) == "pos" ? "m" : "m/s^2"});
  c.push_back({seg + ".lab.flexion", "deg"});
}

void push_lab(const model::SegmentData& sd, const Vec3& angles_I_deg, std::vector<double>& row, std::size_t& i) {
  row[i++] = sd.p_IG.x();
  row[i++] = -sd.p_IG.z();
  row[i++] = sd.a_IG.x();
  row[i++] = -sd.a_IG.z();
  row[i++] = -angles_I_deg.y();
}

}  // namespace

std::vector<Channel> channel_list(const Model& m, const ChannelSpec& spec) {
  std::vector<Channel> c;
  c.push_back({"time", "s"});
  add3(c, "vehicle.pos.inertial", "m");
  add3(c, "vehicle.vel.inertial", "m/s");
  add3(c, "vehicle.acc.veh", "m/s^2");
  for (const char* a : kAngles) c.push_back({std::string("vehicle.angle.") + a, "deg"});
  add3(c, "vehicle.angvel.veh", "rad/s");
  add3(c, "vehicle.angacc.veh", "rad/s^2");
  for (const auto& seg : m.segments) {
    add_point(c, seg.name + ".cg");
    // Orientation of the segment relative to the vehicle: Bryant angles of R_VK (seed Eqs. 1-4;
    // beta is pitch about y for planar motion). The report and the NBDL comparison read these.
    for (const char* a : kAngles) c.push_back({seg.name + ".angle.veh." + a, "deg"});
    // The same relative to the inertial frame R (the laboratory when the vehicle is a moving base
    // such as NBDL's T1), and, for `output.lab_channels`, the laboratory convention (add_lab).
    for (const char* a : kAngles) c.push_back({seg.name + ".angle.inertial." + a, "deg"});
    if (is_lab_segment(spec, &seg - m.segments.data())) add_lab(c, seg.name);
    add3(c, seg.name + ".angvel.local", "rad/s");
    add3(c, seg.name + ".angacc.local", "rad/s^2");
  }
  for (const auto& seg : m.segments) {
    add_point(c, seg.joint_name);
    for (const char* a : kAngles) c.push_back({seg.joint_name + ".angle." + a, "deg"});
  }
  // A segment relative to the segment two joints up (head relative to the upper torso across the
  // neck: the seed's Fig. 11 "head pitch relative to the chest"): Bryant angles of R_AK.
  for (const auto& seg : m.segments)
    if (const int a = grandparent(m, seg); a >= 0)
      for (const char* x : kAngles) c.push_back({seg.name + ".angle." + m.segments[a].name + "." + x, "deg"});
  // Joint loads (dynamics/joint_loads.hpp): child axes, SAE J211 load-cell polarity, at the joint centre.
  for (const auto& seg : m.segments) {
    if (!dynamics::has_load_cell(seg)) continue;
    add3(c, seg.joint_name + ".load.force", "N");
    add3(c, seg.joint_name + ".load.moment", "N m");
  }
  for (const auto& e : m.element_channels) c.push_back({e.name, e.unit});  // force elements
  return c;
}

void sample(const Model& m, const ChannelSpec& spec, const model::State& s, const Data& d, std::vector<double>& row) {
  const auto& veh = d.vehicle;
  const Mat3 R_VI = veh.R_IV.transpose();
  std::size_t i = 0;
  row[i++] = s.t;
  push3(veh.p_IV, row, i);
  push3(veh.v_IV, row, i);
  push3(R_VI * veh.a_IV, row, i);
  push3(math::bryant_angles(veh.R_IV) * kDegPerRad, row, i);
  push3(R_VI * veh.w_IV, row, i);
  push3(R_VI * veh.alpha_IV, row, i);
  for (const auto& sd : d.seg) {
    push_point(veh, {sd.p_IG, sd.v_IG, sd.a_IG}, row, i);
    push3(math::bryant_angles(R_VI * sd.R_IK) * kDegPerRad, row, i);
    const Vec3 angles_I = math::bryant_angles(sd.R_IK) * kDegPerRad;
    push3(angles_I, row, i);
    if (is_lab_segment(spec, &sd - d.seg.data())) push_lab(sd, angles_I, row, i);
    push3(sd.R_IK.transpose() * sd.w_IK, row, i);
    push3(sd.R_IK.transpose() * sd.alpha_IK, row, i);
  }
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    const auto& sd = d.seg[k];
    const int p = m.segments[k].parent;
    push_point(veh, {sd.p_IO, sd.v_IO, sd.a_IO}, row, i);
    const Mat3& R_IP = p < 0 ? veh.R_IV : d.seg[p].R_IK;
    push3(math::bryant_angles(R_IP.transpose() * sd.R_IK) * kDegPerRad, row, i);  // seed SKL of the joint
  }
  for (std::size_t k = 0; k < m.segments.size(); ++k)
    if (const int a = grandparent(m, m.segments[k]); a >= 0)
      push3(math::bryant_angles(d.seg[a].R_IK.transpose() * d.seg[k].R_IK) * kDegPerRad, row, i);
  for (std::size_t k = 0; k < m.segments.size(); ++k) {
    if (!dynamics::has_load_cell(m.segments[k])) continue;
    const dynamics::LoadCell lc = dynamics::load_cell(m, d, k);
    push3(lc.force, row, i);
    push3(lc.moment, row, i);
  }
  for (int e = 0; e < d.element_out.size(); ++e) row[i++] = d.element_out[e];
}

void sample_finite(const Model& m, const ChannelSpec& spec, const model::State& s, const Data& d,
                   const std::vector<Channel>& channels, std::vector<double>& row) {
  sample(m, spec, s, d, row);
  for (std::size_t i = 0; i < row.size(); ++i)
    if (!std::isfinite(row[i])) throw NonFiniteSample{i < channels.size() ? channels[i].name : "?"};
}

}  // namespace occusim::sim
