#include "app/store/dataset_notes.h"

#include <string>

#include "app/store/h5_util.h"

namespace silo::store {

namespace {

struct Entry {
  DatasetTable table;
  std::string_view name;
  DatasetNote note;
};

// clang-format off
constexpr Entry kNotes[] = {
  {DatasetTable::Spacetime, "vy", {"m/s", "mean vertical particle velocity per height bin and sample time [time x height]"}},
  {DatasetTable::Spacetime, "phi", {"1", "volume fraction per height bin and sample time [time x height]"}},
  {DatasetTable::Spacetime, "time", {"s", "simulated time of each spacetime sample (dimension scale of vy and phi)"}},
  {DatasetTable::Spacetime, "height", {"m", "height y of each bin centre (dimension scale of vy and phi)"}},

  {DatasetTable::Discharge, "time", {"s", "simulated time at which each particle left through the outlet"}},
  {DatasetTable::Discharge, "count", {"1", "running number of exits N(t): count[k] = k + 1"}},
  {DatasetTable::Discharge, "tag", {"", "tag of the particle that left"}},

  {DatasetTable::Frame, "tag", {"", "particle tag (identity), ascending; dimension scale of the other fields"}},
  {DatasetTable::Frame, "x", {"m", "particle centre, x (horizontal)"}},
  {DatasetTable::Frame, "y", {"m", "particle centre, y (height)"}},
  {DatasetTable::Frame, "z", {"m", "particle centre, z (depth)"}},
  {DatasetTable::Frame, "vx", {"m/s", "particle velocity, x"}},
  {DatasetTable::Frame, "vy", {"m/s", "particle velocity, y (upward positive)"}},
  {DatasetTable::Frame, "vz", {"m/s", "particle velocity, z"}},
  {DatasetTable::Frame, "radius", {"m", "particle radius"}},

  // /waves/fronts and /waves_static/fronts: the fronts of the final wave report (names as in summary.json).
  {DatasetTable::Fronts, "id", {"", "front id (dimension scale of the other columns)"}},
  {DatasetTable::Fronts, "birth_time_s", {"s", "time of the front's first detection"}},
  {DatasetTable::Fronts, "birth_height_m", {"m", "height of the front's first detection"}},
  {DatasetTable::Fronts, "speed_m_per_s", {"m/s", "fitted upward speed of the front"}},
  {DatasetTable::Fronts, "speed_err_m_per_s", {"m/s", "standard error of speed_m_per_s"}},
  {DatasetTable::Fronts, "death_time_s", {"s", "time of the front's last detection"}},
  {DatasetTable::Fronts, "death_height_m", {"m", "height of the front's last detection"}},
  {DatasetTable::Fronts, "amplitude_m_per_s", {"m/s", "largest |vy anomaly| along the front"}},
  {DatasetTable::Fronts, "polarity", {"1", "+1: anomaly above the running mean, -1: below"}},
  {DatasetTable::Fronts, "n_points", {"1", "detections on the front's track"}},
  {DatasetTable::Fronts, "kind", {"", "0: a flow-wave front (/waves), 1: a static front (/waves_static)"}},

  // /frames/N/live_fronts: the fronts the trackers followed at that frame (what the frame drew).
  {DatasetTable::LiveFronts, "id", {"", "front id (dimension scale of the other columns)"}},
  {DatasetTable::LiveFronts, "birth_time_s", {"s", "time of the front's first detection"}},
  {DatasetTable::LiveFronts, "birth_height_m", {"m", "height of the front's first detection"}},
  {DatasetTable::LiveFronts, "speed_m_per_s", {"m/s", "fitted upward speed so far"}},
  {DatasetTable::LiveFronts, "speed_err_m_per_s", {"m/s", "standard error of speed_m_per_s"}},
  {DatasetTable::LiveFronts, "end_time_s", {"s", "time of the front's latest detection"}},
  {DatasetTable::LiveFronts, "end_height_m", {"m", "the front's fitted height at this frame"}},
  {DatasetTable::LiveFronts, "amplitude_m_per_s", {"m/s", "not tracked for live fronts (0)"}},
  {DatasetTable::LiveFronts, "polarity", {"1", "+1: anomaly above the running mean, -1: below"}},
  {DatasetTable::LiveFronts, "n_points", {"1", "not tracked for live fronts (0)"}},
  {DatasetTable::LiveFronts, "kind", {"", "0: a flow-wave front, 1: a static front"}},

  {DatasetTable::Checkpoint, "tag", {"", "particle tag, ascending (engine state to resume from)"}},
  {DatasetTable::Checkpoint, "radius", {"m", "particle radius"}},
  {DatasetTable::Checkpoint, "x", {"m", "particle centre, x"}},
  {DatasetTable::Checkpoint, "y", {"m", "particle centre, y"}},
  {DatasetTable::Checkpoint, "z", {"m", "particle centre, z"}},
  {DatasetTable::Checkpoint, "vx", {"m/s", "particle velocity, x"}},
  {DatasetTable::Checkpoint, "vy", {"m/s", "particle velocity, y"}},
  {DatasetTable::Checkpoint, "vz", {"m/s", "particle velocity, z"}},
  {DatasetTable::Checkpoint, "wx", {"rad/s", "angular velocity, x"}},
  {DatasetTable::Checkpoint, "wy", {"rad/s", "angular velocity, y"}},
  {DatasetTable::Checkpoint, "wz", {"rad/s", "angular velocity, z"}},
  {DatasetTable::Checkpoint, "fx", {"N", "force of the last step, x"}},
  {DatasetTable::Checkpoint, "fy", {"N", "force of the last step, y"}},
  {DatasetTable::Checkpoint, "fz", {"N", "force of the last step, z"}},
  {DatasetTable::Checkpoint, "tx", {"N m", "torque of the last step, x"}},
  {DatasetTable::Checkpoint, "ty", {"N m", "torque of the last step, y"}},
  {DatasetTable::Checkpoint, "tz", {"N m", "torque of the last step, z"}},
  {DatasetTable::Checkpoint, "wall_history", {"m", "tangential spring of each wall contact slot [particle][slot][xyz]; the slots are the walls named by the group attribute wall_ids (absent: left, right, front, back, floor)"}},
  {DatasetTable::Checkpoint, "pair_tag_a", {"", "lower tag of each touching pair"}},
  {DatasetTable::Checkpoint, "pair_tag_b", {"", "higher tag of each touching pair"}},
  {DatasetTable::Checkpoint, "pair_history", {"m", "tangential spring of each pair, from a's side [pair][xyz]"}},
  {DatasetTable::Checkpoint, "exit_tag", {"", "tag of each particle that left"}},
  {DatasetTable::Checkpoint, "exit_time_s", {"s", "exit time of each particle that left"}},
};
// clang-format on

}  // namespace

const DatasetNote& dataset_note(DatasetTable table, std::string_view name) {
  for (const Entry& e : kNotes)
    if (e.table == table && e.name == name) return e.note;
  throw StoreError("no units/description for dataset '" + std::string(name) +
                   "' (add it to app/store/dataset_notes.cpp)");
}

void describe_dataset(hid_t dataset, DatasetTable table, std::string_view name) {
  const DatasetNote& note = dataset_note(table, name);
  h5::write_fixed_string_attribute(dataset, "units", note.units);
  h5::write_fixed_string_attribute(dataset, "description", note.description);
}

}  // namespace silo::store
