#include "app/store_output.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "app/scene_file.h"
#include "app/scene_keys.h"
#include "app/store/analysis_bridge.h"
#include "app/version.h"

namespace silo::app {

std::vector<store::Attribute> scene_attributes(const Scene& s) {
  std::vector<store::Attribute> a;
  for (const auto& k : scene_keys()) {
    if (k.type == KeyType::Real) a.push_back({k.name, k.number(s)});
    else if (k.type == KeyType::Integer || k.type == KeyType::Boolean)
      a.push_back({k.name, static_cast<std::int64_t>(k.number(s))});
    else if (k.type == KeyType::RealList) a.push_back({k.name, nlohmann::json::parse(k.get(s)).get<std::vector<double>>()});
    else a.push_back({k.name, unquote_text(k.get(s))});  // get() gives TOML text ("\"default\""): store the text itself
  }
  return a;
}

Scene scene_from_attributes(const std::vector<store::Attribute>& attributes, const std::string& source, SceneText mode) {
  Scene s = load_scene("");
  auto number_text = [](double d) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", d);
    return std::string(b);
  };
  for (const auto& a : attributes) {
    const SceneKey* k = find_key(a.key);
    if (!k) continue;  // a key of another version: ignored
    std::string text;
    if (auto d = std::get_if<double>(&a.value)) {
      text = number_text(*d);
    } else if (auto i = std::get_if<std::int64_t>(&a.value)) {
      text = k->type == KeyType::Boolean ? (*i ? "true" : "false") : std::to_string(*i);
    } else if (auto list = std::get_if<std::vector<double>>(&a.value)) {
      if (k->type != KeyType::RealList && list->size() == 1) {
        text = number_text((*list)[0]);  // a foreign file's one-element array for a number
      } else {
        for (double v : *list) text += (text.empty() ? "" : ", ") + number_text(v);
        text = "[" + text + "]";
      }
    } else {
      text = std::get<std::string>(a.value);
      // Old files store text and choices as quoted TOML strings (quote_text): decode them. Either way the
      // setter strips one pair of outer quotes (for --set values), so hand it the text in a pair of its own.
      if (k->type == KeyType::Text || k->type == KeyType::Choice)
        text = "'" + (mode == SceneText::QuotedToml ? unquote_text(text) : text) + "'";
    }
    k->set(s, text);
    s.origin[k->name] = source;  // a key an older file lacks keeps "built-in default"
  }
  s.source = source;
  return s;
}

Scene scene_from_store(const store::StoreReader& reader, const std::string& source) {
  return scene_from_attributes(reader.read_scene_attributes(), source,
                               reader.scene_text_is_quoted() ? SceneText::QuotedToml : SceneText::Plain);
}

StoreOutput::StoreOutput(const Scene& scene, OutputDir& out, std::vector<double> heights_m)
    : scene_(scene), heights_(std::move(heights_m)), last_flush_(std::chrono::steady_clock::now()) {
  store::StoreOptions options;
  options.writer = silo_version_line();
  writer_ = std::make_unique<store::StoreWriter>(out.temp_path("run.h5"), scene_attributes(scene), options);
}

StoreOutput::StoreOutput(const Scene& scene, const std::string& path, std::vector<double> heights_m)
    : scene_(scene), heights_(std::move(heights_m)), last_flush_(std::chrono::steady_clock::now()) {
  resume_path_ = path;
}

store::StoreWriter& StoreOutput::writer() {
  if (!writer_) writer_ = std::make_unique<store::StoreWriter>(store::StoreWriter::reopen(resume_path_));
  return *writer_;
}

void StoreOutput::consume(const Frame& f, const WaveTrackers& trackers) {
  store::append_columns(writer(), heights_, f.columns);
  if (!f.exits.empty()) store::append_exit_records(writer(), f.exits);
  if (f.draw && f.snapshot && scene_.output.store_frames)
    writer().write_frame(*f.snapshot, store::live_front_records(trackers.flow.live_fronts(), trackers.static_front.live_fronts()));
  const auto now = std::chrono::steady_clock::now();
  if (f.checkpoint) writer().write_checkpoint(*f.checkpoint);
  if (f.checkpoint || std::chrono::duration<double>(now - last_flush_).count() > scene_.output.flush_interval_s) {
    writer().flush();
    last_flush_ = now;
  }
}

void StoreOutput::finish(const analysis::RunWaves& report) {
  const auto [fronts, summary] = store::wave_records(report.flow);
  writer().write_waves(fronts, summary, store::layout::kWaves);
  const auto [static_fronts, static_summary] = store::wave_records(report.static_front);
  writer().write_waves(static_fronts, static_summary, store::layout::kWavesStatic);
  writer().close();
}

}  // namespace silo::app
