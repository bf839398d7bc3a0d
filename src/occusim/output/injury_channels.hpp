// Which output channels of a run feed the injury criteria (injury/evaluate.hpp), and a recorder
// that keeps just those columns of the rows a run writes.
#pragma once
#include <vector>

#include "occusim/injury/evaluate.hpp"
#include "occusim/model/model.hpp"
#include "occusim/sim/channels.hpp"
#include "occusim/scenario/scenario.hpp"

namespace occusim::output {

// Channel names by the scenario's `injury:` section, else by the built-in occupant's names (head,
// upper_torso, head_neck, hip_left, hip_right); a criterion whose segment or joint the model lacks
// is left out. Peaks: every force-element channel in N or N m (belts CFC 60, others CFC 600).
injury::ChannelMap injury_channel_map(const model::Model& m, const scenario::InjurySpec& spec);

// The filter class of a restraint-force channel's peak (belt.* CFC 60, other force elements 600),
// or 0 if the channel is not a force-element force or torque (by its name prefix and unit).
double restraint_peak_cfc(const std::string& name, const std::string& unit);

class InjuryRecorder {
 public:
  // `channels`: the run's channel list (channel_list(m)); `map`: the columns to keep.
  InjuryRecorder(const std::vector<sim::Channel>& channels, const injury::ChannelMap& map);
  void record(const std::vector<double>& row);  // one output row (sample())
  // The kept columns, sampled at 1/rate from the first row's time.
  injury::TimeHistory history(double rate) const;
  // injury::evaluate on history(rate), filtered; no criteria from fewer than two rows.
  injury::Evaluation evaluate(double rate) const;

 private:
  injury::ChannelMap map_;
  std::vector<std::size_t> index_;  // kept columns in the row
  injury::TimeHistory h_;
  bool first_ = true;
};

}  // namespace occusim::output
