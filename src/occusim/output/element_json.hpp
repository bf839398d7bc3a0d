// Each force-element type's part of model.json (output/model_json.hpp): describe_<name> adds its
// keys to the "geometry" object, in output/<element>_json.cpp (model/element_types.hpp). And the
// small writers they share.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "occusim/model/model.hpp"

namespace occusim::output {

#define OCCUSIM_DECLARE_DESCRIBE(name, Storage, section, second, hint) \
  void describe_##name(const model::Model& m, nlohmann::json& geometry);
OCCUSIM_FORCE_ELEMENTS(OCCUSIM_DECLARE_DESCRIBE)
#undef OCCUSIM_DECLARE_DESCRIBE

nlohmann::json vec_json(const Vec3& v);               // [x, y, z]
nlohmann::json table_json(const model::Table& t);     // [[x, y], ...]
// A plane fixed in the vehicle, optionally bounded to a rectangle (seat surface or contact plane).
nlohmann::json panel_json(const std::string& name, const Vec3& point, const Vec3& normal, bool bounded,
                          const Vec3& centre, const Vec3& u, const Vec3& v, double half_u, double half_v);

}  // namespace occusim::output
