#include "app/scene_file.h"

#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/scene_keys.h"
#include "sim/time_step.h"
#include "sim/validate.h"

namespace silo::app {
namespace {

#include "default_scene.inc"  // kDefaultSceneToml: assets/scenes/default.toml at build time

std::string node_text(const toml::node& n) {
  if (auto s = n.as_string()) return "\"" + s->get() + "\"";
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto f = n.as_floating_point()) {
    std::ostringstream o;
    o.precision(17);
    o << f->get();
    return o.str();
  }
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    std::string out = "[";
    for (const auto& e : *a) out += (out.size() > 1 ? "," : "") + node_text(e);
    return out + "]";
  }
  return "<unsupported value>";
}

void flatten(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (auto sub = v.as_table())
      flatten(*sub, key, out);
    else
      out.emplace_back(key, node_text(v));
  }
}

std::string unknown_key_message(const std::string& key) {
  std::string m = "unknown key '" + key + "'";
  const std::string guess = closest_key(key);
  if (!guess.empty()) m += " (did you mean '" + guess + "'?)";
  return m + "; `silo run --list-keys` lists every key";
}

// A value as a message shows it: long ones cut to their first 60 characters and their length.
std::string shown(const std::string& value) {
  if (value.size() <= 80) return value;
  return value.substr(0, 60) + "... (" + std::to_string(value.size()) + " characters)";
}

// At most this many problems are listed (each unknown key costs a nearest-key search; 10^6 of them took
// 33 s and printed 10^6 lines); the rest are counted.
constexpr std::size_t kMaxListedErrors = 20;
constexpr std::size_t kMaxNameChars = 200, kMaxDescriptionChars = 4000;

void set_key(Scene& s, const std::string& key, const std::string& value, const std::string& where,
             std::vector<std::string>& errors) {
  const SceneKey* k = find_key(key);
  if (!k) {
    errors.push_back(errors.size() < kMaxListedErrors ? where + ": " + unknown_key_message(key) : std::string());
    return;
  }
  try {
    k->set(s, value);
  } catch (const std::invalid_argument& e) {
    errors.push_back(where + ": " + k->name + " = " + shown(value) + ": " + e.what());
  }
}

void throw_errors(const std::vector<std::string>& errors) {
  if (errors.empty()) return;
  std::string all;
  for (std::size_t i = 0; i < errors.size() && i < kMaxListedErrors; ++i) all += (all.empty() ? "" : "\n") + errors[i];
  if (errors.size() > kMaxListedErrors)
    all += "\n... and " + std::to_string(errors.size() - kMaxListedErrors) + " more problems (" +
           std::to_string(errors.size()) + " in all)";
  throw SceneError(all);
}

}  // namespace

const char* builtin_default_scene_toml() { return kDefaultSceneToml; }

Scene parse_scene_text(const std::string& text, const std::string& source) {
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": malformed TOML: " << e.description();
    throw SceneError(m.str());
  }
  Scene s;
  s.source = source;
  std::vector<std::pair<std::string, std::string>> entries;
  flatten(table, "", entries);
  std::vector<std::string> errors;
  for (const auto& [k, v] : entries) set_key(s, k, v, source, errors);
  throw_errors(errors);
  return s;
}

void apply_override(Scene& s, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set " + assignment + ": expected key=value, e.g. --set particles.youngs_modulus_pa=1e6 or --set E=1e6");
  std::vector<std::string> errors;
  set_key(s, assignment.substr(0, eq), assignment.substr(eq + 1), "--set", errors);
  throw_errors(errors);
}

void validate_scene(const Scene& s) {
  std::vector<std::string> errors;
  for (const auto& issue : sim::validate(s.sim))
    errors.push_back(s.source + ": " + issue.key + " = " + issue.value + ": " + issue.message);
  auto bad = [&](const std::string& key, const std::string& what) {
    errors.push_back(s.source + ": " + key + " = " + shown(find_key(key)->get(s)) + ": " + what);
  };
  // Text is drawn in every frame's header and written into every output: a 10 MB name rendered for
  // 120 s at 8.7 GB before this limit.
  if (s.name.size() > kMaxNameChars) bad("name", "at most " + std::to_string(kMaxNameChars) + " characters");
  if (s.description.size() > kMaxDescriptionChars)
    bad("description", "at most " + std::to_string(kMaxDescriptionChars) + " characters");
  const auto& o = s.output;
  if (!(o.bin_height_m > 0) || o.bin_height_m > s.sim.height_m) bad("output.bin_height_m", "must be > 0 m and at most the silo height");
  if (!(o.sample_interval_s >= 0)) bad("output.sample_interval_s", "must be >= 0 s (0 = chosen from c0)");
  if (o.sample_interval_s > 0 && o.sample_interval_s < s.sim.dt_s) bad("output.sample_interval_s", "must be at least one time step (time.dt_s)");
  if (!(o.frame_interval_s >= 0)) bad("output.frame_interval_s", "must be >= 0 s (0 = no periodic frames)");
  if (o.frame_width_px < 64 || o.frame_width_px > 8192 || o.frame_width_px % 2) bad("output.frame_width_px", "must be an even number from 64 to 8192");
  if (o.frame_height_px < 64 || o.frame_height_px > 8192 || o.frame_height_px % 2) bad("output.frame_height_px", "must be an even number from 64 to 8192");
  if (o.movie_fps < 1 || o.movie_fps > 240) bad("output.movie_fps", "must be from 1 to 240");
  if (!(o.flush_interval_s > 0)) bad("output.flush_interval_s", "must be > 0 s");
  if (!(o.checkpoint_interval_s > 0)) bad("output.checkpoint_interval_s", "must be > 0 s");
  for (double t : o.frame_times_s)
    if (!(t >= 0)) bad("output.frame_times_s", "times must be >= 0 s");
  if (!(s.render.vy_range_m_per_s >= 0)) bad("render.vy_range_m_per_s", "must be >= 0 m/s (0 = from the scene)");
  const auto& z = s.render.zoom_m;
  if (!z.empty() && (z.size() != 4 || !(z[2] > z[0]) || !(z[3] > z[1])))
    bad("render.zoom_m", "must be [x0, y0, x1, y1] with x1 > x0 and y1 > y0, in m");
  throw_errors(errors);
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  Scene s;
  if (path.empty()) {
    s = parse_scene_text(kDefaultSceneToml, "(built-in default)");
  } else {
    if (std::filesystem::is_directory(path))
      throw SceneError(path + ": is a folder, not a scene file (give a .toml file, e.g. assets/scenes/paper.toml, or none for the built-in default)");
    std::ifstream f(path);
    if (!f) throw SceneError(path + ": cannot open the scene file (no such file, or not readable)");
    std::stringstream buf;
    buf << f.rdbuf();
    s = parse_scene_text(buf.str(), path);
  }
  // A time step given on the command line is the step to use: it switches the scene's rule to
  // "fixed" unless the same command line also names a rule.
  bool sets_dt = false, sets_rule = false;
  for (const auto& o : overrides) {
    apply_override(s, o);
    const std::string key = resolve_alias(o.substr(0, o.find('=')));
    sets_dt = sets_dt || key == "time.dt_s";
    sets_rule = sets_rule || key == "time.dt_rule";
  }
  if (sets_dt && !sets_rule) s.sim.dt_rule = sim::TimeStepRule::Fixed;
  sim::apply_time_step_rule(s.sim);
  validate_scene(s);
  return s;
}

std::string scene_to_toml(const Scene& s) {
  std::ostringstream out;
  std::string section;
  for (const auto& k : scene_keys()) {
    const auto dot = k.name.find('.');
    const std::string sec = dot == std::string::npos ? "" : k.name.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? k.name : k.name.substr(dot + 1);
    if (sec != section) {
      out << "\n[" << sec << "]\n";
      section = sec;
    }
    out << leaf << " = " << k.get(s) << "  # " << k.help << "\n";
  }
  return out.str();
}

}  // namespace silo::app
