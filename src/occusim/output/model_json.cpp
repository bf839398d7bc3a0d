#include "occusim/output/model_json.hpp"

#include "occusim/output/element_json.hpp"

namespace occusim::output {

using nlohmann::json;

json vec_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json table_json(const model::Table& t) {
  json pts = json::array();
  for (std::size_t i = 0; i < t.x.size(); ++i) pts.push_back({t.x[i], t.y[i]});
  return pts;
}

json panel_json(const std::string& name, const Vec3& point, const Vec3& normal, bool bounded, const Vec3& centre,
                const Vec3& u, const Vec3& v, double half_u, double half_v) {
  json j = {{"name", name}, {"point_V", vec_json(point)}, {"normal_V", vec_json(normal)}, {"bounded", bounded}};
  if (bounded)
    j.update({{"centre_V", vec_json(centre)}, {"axis_u_V", vec_json(u)}, {"axis_v_V", vec_json(v)}, {"half_u", half_u},
              {"half_v", half_v}});
  return j;
}

namespace {

// The shape in segment axes, centred at the mass centre (model::Shape; seed Fig. 2).
json shape_json(const model::Shape& s) {
  using K = model::Shape::Kind;
  switch (s.kind) {
    case K::Ellipsoid:
      return {{"type", "ellipsoid"}, {"semi_axes", vec_json(s.semi_axes)}, {"centre_K", vec_json(Vec3::Zero())}};
    case K::EllipticCylinder:
    case K::EllipticFrustum:
      return {{"type", s.kind == K::EllipticCylinder ? "elliptic_cylinder" : "elliptic_frustum"},
              {"length", s.length},
              {"top", {s.ax_top, s.ay_top}},
              {"bottom", {s.ax_bottom, s.ay_bottom}},
              {"top_z_K", -0.5 * s.length},     // the proximal ellipse (z runs head to toe)
              {"bottom_z_K", 0.5 * s.length},
              {"centre_K", vec_json(Vec3::Zero())}};
    case K::None:
      break;
  }
  return {{"type", "none"}};
}

json segments_json(const model::Model& m) {
  json out = json::array();
  for (const auto& seg : m.segments) {
    out.push_back({{"name", seg.name},
                   {"parent", seg.parent < 0 ? "vehicle" : m.segments[seg.parent].name},
                   {"joint", seg.joint_name},
                   {"joint_from_cg_K", vec_json(-seg.r)},  // O_k from G_k, segment axes
                   {"mass", seg.mass},
                   {"shape", shape_json(seg.shape)}});
  }
  return out;
}

}  // namespace

json geometry_json(const model::Model& m) {
  json g = {{"frame", {{"name", "vehicle"},
                       {"axes", "SAE J211: x forward, y right, z down"},
                       {"length_unit", "m"},
                       {"pose_channels", "SEGMENT.cg.pos.veh.{x,y,z} [m], SEGMENT.angle.veh.{alpha,beta,gamma} [deg]"},
                       {"rotation", "R_VK = Rx(alpha) Ry(beta) Rz(gamma), p_V = p_G + R_VK p_K"}}},
            {"segments", segments_json(m)}};
#define OCCUSIM_DESCRIBE(name, Storage, section, second, hint) describe_##name(m, g);
  OCCUSIM_FORCE_ELEMENTS(OCCUSIM_DESCRIBE)
#undef OCCUSIM_DESCRIBE
  return g;
}

json parameters_json(const scenario::Scenario& sc) {
  const model::Model& m = sc.model;
  const char* const axes[3] = {"x", "y", "z"};
  json pulse = json::object();
  for (int k = 0; k < 3; ++k) {
    if (!m.vehicle.linear[k].empty()) pulse[std::string("a") + axes[k] + " [m/s^2]"] = table_json(m.vehicle.linear[k]);
    if (!m.vehicle.angular[k].empty()) pulse[std::string("r") + axes[k] + " [rad/s^2]"] = table_json(m.vehicle.angular[k]);
  }
  const bool rk4 = sc.run.method == sim::Options::Method::Rk4;
  return {{"title", m.title},
          {"scenario_file", sc.file},
          {"duration_s", sc.run.duration},
          {"output_rate_hz", sc.run.output_rate},
          {"integrator", rk4 ? "rk4" : "dopri5"},
          {"formulation",
           sc.run.formulation == dynamics::Formulation::Kane ? "kane" : "aba"},
          {"step_s", rk4 ? sc.run.rk4_step : sc.run.max_step},
          {"settle_s", sc.settle.duration},
          {"gravity_m_s2", vec_json(m.gravity_I)},
          {"initial_velocity_m_s", vec_json(m.vehicle.v0)},
          {"pulse", pulse},
          {"segments", m.segments.size()},
          {"total_mass_kg", m.total_mass()},
          {"belts", m.belts.size()},
          {"seat_surfaces", m.seat.surfaces.size()},
          {"seat_springs", m.seat.springs.size()},
          {"planes", m.contacts.planes.size()},
          {"contact_pairs", m.contacts.pairs.size()}};
}

json model_json(const scenario::Scenario& sc) {
  return {{"format", "occusim-model"}, {"version", 1}, {"geometry", geometry_json(sc.model)},
          {"parameters", parameters_json(sc)}};
}

}  // namespace occusim::output
