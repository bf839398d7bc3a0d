// Output channels: the time histories a run produces (seed: "position, velocity, and acceleration
// profiles of the mass centers and joints relative to both the vehicle frame and inertia space").
// Axes and signs per SAE J211 / docs/architecture.md decision 5: x forward, y right, z down; every channel
// names its frame ("veh": relative to the vehicle, vehicle axes; "inertial": in R) and its unit.
#pragma once
#include <string>
#include <vector>

#include "occusim/model/data.hpp"
#include "occusim/model/model.hpp"
#include "occusim/model/state.hpp"

namespace occusim::sim {

struct Channel {
  std::string name;  // e.g. "head.cg.acc.veh.x"
  std::string unit;  // e.g. "m/s^2"
  std::string header() const { return name + " [" + unit + "]"; }
};

// What a run's channels include beyond those of every model: output configuration, built from the
// scenario (scenario `output:`), not part of the Model.
struct ChannelSpec {
  // Segments that also get channels in the laboratory convention of head-neck sled tests (NBDL:
  // x forward, z up, rotation about y positive in flexion); scenario `output.lab_channels`.
  std::vector<int> lab_segments;
};

// The channel list of a model with spec, in column order.
std::vector<Channel> channel_list(const model::Model& m, const ChannelSpec& spec);

// One row of channel values for a state whose forward dynamics and accelerations are in d
// (dynamics::forward_dynamics then dynamics::joint_loads, as sim::run's observer gets it), with
// the same spec as the list: row.size() == channel_list(m, spec).size().
void sample(const model::Model& m, const ChannelSpec& spec, const model::State& s, const model::Data& d,
            std::vector<double>& row);
// sample(), then throws NonFiniteSample naming the first channel of the row that is not finite
// (issue 18, item 5): what `occusim run` writes is always finite.
void sample_finite(const model::Model& m, const ChannelSpec& spec, const model::State& s, const model::Data& d,
                   const std::vector<Channel>& channels, std::vector<double>& row);

}  // namespace occusim::sim
