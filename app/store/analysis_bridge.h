// Glue between analysis/ results and the store's own records, header-only (plain struct copies, so
// silo_store needs no link to silo_analysis). The store itself stays independent of analysis/, so that
// `silo analyze` can read files written by anyone; these helpers only save the app some loops.
#pragma once
#include <span>
#include <utility>
#include <vector>

#include "analysis/spacetime.h"
#include "analysis/wave_report.h"
#include "app/store/records.h"
#include "app/store/store_writer.h"

namespace silo::store {

/// Append analysis columns (oldest first; each with n_heights vy values, phi empty or n_heights values).
/// Heights are passed on every call (the writer checks they stay the same). Columns with phi are
/// written with phi only if every column of the batch has it.
inline void append_columns(StoreWriter& writer, std::span<const double> height_m,
                           const std::vector<analysis::Column>& columns) {
  if (columns.empty()) return;
  const std::size_t h = height_m.size();
  bool with_phi = true;
  for (const analysis::Column& c : columns) with_phi = with_phi && c.phi.size() == h;
  std::vector<double> time_s, vy, phi;
  time_s.reserve(columns.size());
  vy.reserve(columns.size() * h);
  if (with_phi) phi.reserve(columns.size() * h);
  for (const analysis::Column& c : columns) {
    time_s.push_back(c.time_s);
    vy.insert(vy.end(), c.vy_m_per_s.begin(), c.vy_m_per_s.end());
    if (with_phi) phi.insert(phi.end(), c.phi.begin(), c.phi.end());
  }
  writer.append_spacetime_columns(time_s, height_m, vy, phi);
}

/// Append exit records: anything with .tag and .time_s (e.g. sim::ExitRecord).
template <class Records>
void append_exit_records(StoreWriter& writer, const Records& records) {
  std::vector<std::int32_t> tag;
  std::vector<double> time_s;
  for (const auto& r : records) {
    tag.push_back(r.tag);
    time_s.push_back(r.time_s);
  }
  writer.append_exits(tag, time_s);
}

/// The stored spacetime as the analysis field type (moves the vectors).
inline analysis::SpacetimeField to_field(SpacetimeData&& data) {
  analysis::SpacetimeField f;
  f.time_s = std::move(data.time_s);
  f.height_m = std::move(data.height_m);
  f.vy_m_per_s = std::move(data.vy_m_per_s);
  f.phi = std::move(data.phi);
  return f;
}

/// The fronts live now (both trackers) as store records, for a frame's live_fronts table (kind 0: flow,
/// 1: static; end_time_s = the last detection, end_height_m = the fitted height now).
inline std::vector<WaveFrontRecord> live_front_records(const std::vector<analysis::LiveFront>& flow,
                                                       const std::vector<analysis::LiveFront>& static_front) {
  std::vector<WaveFrontRecord> out;
  for (int kind = 0; kind < 2; ++kind)
    for (const analysis::LiveFront& f : kind == 0 ? flow : static_front)
      out.push_back({f.id, f.birth_time_s, f.birth_height_m, f.speed_m_per_s, f.speed_err_m_per_s, f.last_time_s,
                     f.current_height_m, 0.0, f.polarity, 0, kind});
  return out;
}

/// The wave report as store records: every front, the run's speed, frequency and wavelength with
/// errors (NaN if unresolved), and the other estimators and counts as extra /waves attributes.
inline std::pair<std::vector<WaveFrontRecord>, WaveSummaryRecord> wave_records(const analysis::WaveReport& report) {
  std::vector<WaveFrontRecord> fronts;
  fronts.reserve(report.fronts.size());
  for (const analysis::Front& f : report.fronts)
    fronts.push_back({f.id, f.birth_time_s, f.birth_height_m, f.speed_m_per_s, f.speed_err_m_per_s, f.death_time_s,
                      f.death_height_m, f.amplitude_m_per_s, f.polarity, f.n_points, report.kind == "flow" ? 0 : 1});
  WaveSummaryRecord s;
  s.speed_m_per_s = report.speed_m_per_s.value;
  s.speed_err_m_per_s = report.speed_m_per_s.error;
  s.frequency_hz = report.frequency_hz.value;
  s.frequency_err_hz = report.frequency_hz.error;
  s.wavelength_m = report.wavelength_m.value;
  s.wavelength_err_m = report.wavelength_m.error;
  // Named as in summary.json (analysis::put_measured): <name>_<unit> and <name>_err_<unit>.
  auto measured = [&s](const std::string& name, const std::string& unit, const analysis::Measured& m) {
    s.extra.push_back({name + "_" + unit, m.value});
    s.extra.push_back({name + "_err_" + unit, m.error});
  };
  measured("front_speed", "m_per_s", report.front_speed_m_per_s);
  measured("slant_stack_speed", "m_per_s", report.slant_stack_speed_m_per_s);
  measured("lag_speed", "m_per_s", report.lag_speed_m_per_s);
  if (report.kind == "static_front") measured("first_arrival_speed", "m_per_s", report.first_arrival_speed_m_per_s);
  measured("passage_frequency", "hz", report.passage_frequency_hz);
  measured("spectral_frequency", "hz", report.spectral_frequency_hz);
  measured("spacing_wavelength", "m", report.spacing_wavelength_m);
  s.extra.push_back({"estimators_agree", std::int64_t{report.estimators_agree ? 1 : 0}});
  s.extra.push_back({"kind", report.kind});
  s.extra.push_back({"n_fronts", std::int64_t{report.n_fronts}});
  s.extra.push_back({"dominant_polarity", std::int64_t{report.dominant_polarity}});
  s.extra.push_back({"n_columns", report.n_columns});
  s.extra.push_back({"sample_interval_s", report.sample_interval_s});
  s.extra.push_back({"bin_height_m", report.bin_height_m});
  // The rest of summary.json's scalar numbers, under the same names.
  s.extra.push_back({"max_trackable_speed_m_per_s", report.max_trackable_speed_m_per_s});
  s.extra.push_back({"n_fronts_positive", std::int64_t{report.n_fronts_positive}});
  s.extra.push_back({"n_fronts_negative", std::int64_t{report.n_fronts_negative}});
  s.extra.push_back({"speed_over_c0", report.speed_over_c0});
  s.extra.push_back({"reference_height_m", report.reference_height_m});
  s.extra.push_back({"n_detections", report.n_detections});
  s.extra.push_back({"n_orphan_strong_detections", report.n_orphan_strong_detections});
  if (report.kind == "static_front") s.extra.push_back({"first_arrival_heights", report.first_arrival_heights});
  if (report.kind == "flow") s.extra.push_back({"beam_reference_heights", std::int64_t{report.beam_reference_heights}});
  return {std::move(fronts), std::move(s)};
}

}  // namespace silo::store
