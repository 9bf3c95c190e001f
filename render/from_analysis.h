// Adapters from analysis/ results to render's input structs (header-only: uses plain fields only,
// so including it needs no link to silo_analysis).
#pragma once
#include <string>
#include <vector>

#include "analysis/spacetime.h"
#include "analysis/wave_report.h"
#include "render/frame_input.h"

namespace silo::render {

// A confirmed front (finished or live) as drawn: live fronts are marked at their fitted height now.
inline FrontMark to_front_mark(const analysis::Front& f, const std::string& tag_prefix = "") {
  FrontMark m;
  m.id = f.id;
  m.tag_prefix = tag_prefix;
  m.polarity = f.polarity;
  m.birth_time_s = f.birth_time_s;
  m.birth_height_m = f.birth_height_m;
  m.speed_m_per_s = f.speed_m_per_s;
  m.speed_err_m_per_s = f.speed_err_m_per_s;
  m.last_time_s = f.death_time_s;
  m.live = f.live;
  m.current_height_m = f.live ? f.height_at(f.death_time_s) : kNaN;
  return m;
}

// A live front from the tracker's live list.
inline FrontMark to_front_mark(const analysis::LiveFront& f, const std::string& tag_prefix = "") {
  FrontMark m;
  m.id = f.id;
  m.tag_prefix = tag_prefix;
  m.polarity = f.polarity;
  m.birth_time_s = f.birth_time_s;
  m.birth_height_m = f.birth_height_m;
  m.speed_m_per_s = f.speed_m_per_s;
  m.speed_err_m_per_s = f.speed_err_m_per_s;
  m.last_time_s = f.last_time_s;
  m.current_height_m = f.current_height_m;
  m.live = true;
  return m;
}

// Every front of a report.
inline std::vector<FrontMark> to_front_marks(const analysis::WaveReport& r, const std::string& tag_prefix = "") {
  std::vector<FrontMark> out;
  out.reserve(r.fronts.size());
  for (const analysis::Front& f : r.fronts) out.push_back(to_front_mark(f, tag_prefix));
  return out;
}

// Wave speed and frequency (value ± error; NaN stays "unresolved") from a report into the labels.
inline void set_wave_labels(const analysis::WaveReport& r, FrameLabels* l) {
  l->speed_m_per_s = r.speed_m_per_s.resolved ? r.speed_m_per_s.value : kNaN;
  l->speed_err_m_per_s = r.speed_m_per_s.resolved ? r.speed_m_per_s.error : kNaN;
  l->frequency_hz = r.frequency_hz.resolved ? r.frequency_hz.value : kNaN;
  l->frequency_err_hz = r.frequency_hz.resolved ? r.frequency_hz.error : kNaN;
}

// The flow waves into the speed and frequency labels, the opening front's (first arrivals) into its own.
inline void set_wave_labels(const analysis::RunWaves& w, FrameLabels* l) {
  set_wave_labels(w.flow, l);
  const analysis::Measured& s = w.static_front.first_arrival_speed_m_per_s;
  l->static_speed_m_per_s = s.resolved ? s.value : kNaN;
  l->static_speed_err_m_per_s = s.resolved ? s.error : kNaN;
}

}  // namespace silo::render
