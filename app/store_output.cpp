#include "app/store_output.h"

#include <cmath>

#include "app/scene_file.h"
#include "app/scene_keys.h"
#include "app/store/analysis_bridge.h"
#include "app/version.h"

namespace silo::app {

// Every scene key as a /scene attribute: numbers as float64 or int64, the rest as TOML text.
std::vector<store::Attribute> scene_attributes(const Scene& s) {
  std::vector<store::Attribute> a;
  for (const auto& k : scene_keys()) {
    if (k.type == KeyType::Real) a.push_back({k.name, k.number(s)});
    else if (k.type == KeyType::Integer || k.type == KeyType::Boolean)
      a.push_back({k.name, static_cast<std::int64_t>(k.number(s))});
    else a.push_back({k.name, k.get(s)});
  }
  return a;
}

Scene scene_from_attributes(const std::vector<store::Attribute>& attributes, const std::string& source) {
  Scene s = load_scene("");
  for (const auto& a : attributes) {
    const SceneKey* k = find_key(a.key);
    if (!k) continue;  // a key of another version: ignored
    std::string text;
    if (auto d = std::get_if<double>(&a.value)) {
      char b[64];
      std::snprintf(b, sizeof b, "%.17g", *d);
      text = b;
    } else if (auto i = std::get_if<std::int64_t>(&a.value)) {
      text = k->type == KeyType::Boolean ? (*i ? "true" : "false") : std::to_string(*i);
    } else {
      text = std::get<std::string>(a.value);
      // Text and choices are stored as quoted TOML strings (quote_text); the setter's own unquoting
      // (for --set values, which take no escapes) strips exactly one pair of outer quotes.
      if (k->type == KeyType::Text || k->type == KeyType::Choice) text = "'" + unquote_text(text) + "'";
    }
    k->set(s, text);
    s.origin[k->name] = source;  // a key an older file lacks keeps "built-in default"
  }
  s.source = source;
  return s;
}

StoreOutput::StoreOutput(const Scene& scene, OutputDir& out, std::vector<double> heights_m)
    : scene_(scene), heights_(std::move(heights_m)), last_flush_(std::chrono::steady_clock::now()) {
  store::StoreOptions options;
  options.writer = silo_version_line();
  writer_ = std::make_unique<store::StoreWriter>(out.temp_path("run.h5"), scene_attributes(scene), options);
}

StoreOutput::StoreOutput(const Scene& scene, const std::string& path, std::vector<double> heights_m)
    : scene_(scene), heights_(std::move(heights_m)), last_flush_(std::chrono::steady_clock::now()) {
  writer_ = std::make_unique<store::StoreWriter>(store::StoreWriter::resume(path));
}

void StoreOutput::consume(const Frame& f, const WaveTrackers& trackers) {
  store::append_columns(*writer_, heights_, f.columns);
  if (!f.exits.empty()) store::append_exit_records(*writer_, f.exits);
  if (f.draw && f.snapshot && scene_.output.store_frames)
    writer_->write_frame(*f.snapshot, store::live_front_records(trackers.flow.live_fronts(), trackers.static_front.live_fronts()));
  const auto now = std::chrono::steady_clock::now();
  if (f.checkpoint) writer_->write_checkpoint(*f.checkpoint);
  if (f.checkpoint || std::chrono::duration<double>(now - last_flush_).count() > scene_.output.flush_interval_s) {
    writer_->flush();
    last_flush_ = now;
  }
}

void StoreOutput::finish(const analysis::RunWaves& report) {
  const auto [fronts, summary] = store::wave_records(report.flow);
  writer_->write_waves(fronts, summary, store::layout::kWaves);
  const auto [static_fronts, static_summary] = store::wave_records(report.static_front);
  writer_->write_waves(static_fronts, static_summary, store::layout::kWavesStatic);
  writer_->close();
}

}  // namespace silo::app
