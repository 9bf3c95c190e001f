#include "app/scene_file.h"

#include <cstdio>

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

#include "builtin_scenes.inc"  // kDefaultSceneToml, kPaperSceneToml: assets/scenes/{default,paper}.toml at build time

// The origins of values that no file or --set gave.
const char* const kOriginDefault = "built-in default";
const char* const kOriginPaper = "base paper";
// Bases naming bases: deeper than this is a mistake (a cycle is caught before, by path).
constexpr int kMaxBaseDepth = 8;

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

// An origin at the head of an error line: a file or a --set as it is, a built-in one in parentheses.
std::string error_prefix(const std::string& origin) {
  if (origin == kOriginDefault || origin.rfind("base ", 0) == 0) return "(" + origin + ")";
  return origin;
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
constexpr std::uintmax_t kMaxSceneFileBytes = 16u << 20;

void set_key(Scene& s, const std::string& key, const std::string& value, const std::string& where,
             std::vector<std::string>& errors) {
  const SceneKey* k = find_key(key);
  if (!k) {
    errors.push_back(errors.size() < kMaxListedErrors
                         ? error_prefix(where) + ": " + unknown_key_message(key) +
                               (key == "base" ? " (base is a scene file's own key: write base = \"paper\" in the file)" : "")
                         : std::string());
    return;
  }
  try {
    k->set(s, value);
    s.origin[k->name] = where;
  } catch (const std::invalid_argument& e) {
    errors.push_back(error_prefix(where) + ": " + k->name + " = " + shown(value) + ": " + e.what());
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

void set_every_origin(Scene& s, const std::string& origin) {
  for (const auto& k : scene_keys()) s.origin[k.name] = origin;
}

toml::table parse_table(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": malformed TOML: " << e.description();
    throw SceneError(m.str());
  }
}

// Every key of the table set on s, each with this origin.
void apply_table(Scene& s, const toml::table& table, const std::string& origin) {
  std::vector<std::pair<std::string, std::string>> entries;
  flatten(table, "", entries);
  std::vector<std::string> errors;
  for (const auto& [k, v] : entries) set_key(s, k, v, origin, errors);
  throw_errors(errors);
}

std::string read_file_text(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw SceneError(path + ": is a folder, not a scene file (give a .toml file, e.g. assets/scenes/paper.toml, or none for the built-in default)");
  // A device or a pipe would be read for ever (`silo run /dev/zero` grew without bound), and a scene is
  // a few kB: anything but a regular file, or one over kMaxSceneFileBytes, is refused unread.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw SceneError(path + ": not a regular file (a device, a pipe or a socket); give a .toml scene file");
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxSceneFileBytes)
    throw SceneError(path + ": " + std::to_string(size) + " bytes; a scene file is a few kB (at most " +
                     std::to_string(kMaxSceneFileBytes) + " bytes are read)");
  std::ifstream f(path);
  if (!f) throw SceneError(path + ": cannot open the scene file (no such file, or not readable)");
  std::stringstream buf;
  buf << f.rdbuf();
  return buf.str();
}

// The built-in default scene: the engine's defaults under assets/scenes/default.toml.
Scene builtin_default() {
  Scene s;
  set_every_origin(s, kOriginDefault);
  apply_table(s, parse_table(kDefaultSceneToml, "(built-in default)"), kOriginDefault);
  s.source = "(built-in default)";
  return s;
}

Scene scene_from_text(const std::string& text, const std::string& source, std::vector<std::string>& chain);

// The scene named by `base = "..."` in the file `source`.
Scene base_scene(const std::string& name, const std::string& source, std::vector<std::string>& chain) {
  if (name == "default") return builtin_default();
  if (name == "paper") {
    Scene s = scene_from_text(kPaperSceneToml, "(base paper)", chain);
    set_every_origin(s, kOriginPaper);  // one name for all of it: assets/scenes/paper.toml over the default
    return s;
  }
  if (name.size() < 5 || name.compare(name.size() - 5, 5, ".toml") != 0)
    throw SceneError(error_prefix(source) + ": base = \"" + name +
                     "\": expected \"default\" (the built-in default scene), \"paper\" (assets/scenes/paper.toml) "
                     "or the path of a scene file ending in .toml, relative to this file");
  std::filesystem::path p(name);
  if (p.is_relative() && !source.empty() && source.front() != '(') p = std::filesystem::path(source).parent_path() / p;
  const std::string path = p.lexically_normal().string();
  std::error_code ec;
  for (const std::string& open : chain)
    if (std::filesystem::equivalent(open, path, ec))
      throw SceneError(error_prefix(source) + ": base = \"" + name + "\": " + path + " is already being read (a cycle of bases)");
  if (chain.size() >= kMaxBaseDepth) throw SceneError(error_prefix(source) + ": base = \"" + name + "\": more than 8 bases deep");
  chain.push_back(path);
  Scene s = scene_from_text(read_file_text(path), path, chain);
  chain.pop_back();
  return s;
}

// A scene file's text over its base (the built-in default unless the file names one).
Scene scene_from_text(const std::string& text, const std::string& source, std::vector<std::string>& chain) {
  toml::table table = parse_table(text, source);
  std::string base = "default";
  bool named = false;
  if (const toml::node* b = table.get("base")) {
    const auto* str = b->as_string();
    if (!str)
      throw SceneError(error_prefix(source) + ": base = " + node_text(*b) +
                       ": expected a string, \"default\", \"paper\" or the path of a scene file");
    base = str->get();
    named = true;
    table.erase("base");
  }
  Scene s = base_scene(base, source, chain);
  s.base = base;
  s.base_named = named;
  s.source = source;
  apply_table(s, table, source);
  return s;
}

}  // namespace

const char* builtin_default_scene_toml() { return kDefaultSceneToml; }
const char* builtin_paper_scene_toml() { return kPaperSceneToml; }

Scene parse_scene_text(const std::string& text, const std::string& source) {
  std::vector<std::string> chain;
  if (!source.empty() && source.front() != '(') chain.push_back(source);
  return scene_from_text(text, source, chain);
}

void apply_override(Scene& s, const std::string& assignment, const std::string& origin) {
  const std::string where = origin.empty() ? "--set " + shown(assignment) : origin;
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(where + ": expected key=value, e.g. --set particles.youngs_modulus_pa=1e6 or --set E=1e6");
  std::vector<std::string> errors;
  set_key(s, assignment.substr(0, eq), assignment.substr(eq + 1), where, errors);
  throw_errors(errors);
}

void validate_scene(const Scene& s) {
  std::vector<std::string> errors;
  // Each problem is put at the door of the key's own origin (a --set, a file, a base).
  auto where = [&](const std::string& key) {
    auto it = s.origin.find(key);
    return error_prefix(it == s.origin.end() ? s.source : it->second);
  };
  for (const auto& issue : sim::validate(s.sim))
    errors.push_back(where(issue.key) + ": " + issue.key + " = " + issue.value + ": " + issue.message);
  auto bad = [&](const std::string& key, const std::string& what) {
    errors.push_back(where(key) + ": " + key + " = " + shown(find_key(key)->get(s)) + ": " + what);
  };
  // Text is drawn in every frame's header and written into every output: a 10 MB name rendered for
  // 120 s at 8.7 GB before this limit.
  if (s.name.size() > kMaxNameChars) bad("name", "at most " + std::to_string(kMaxNameChars) + " characters");
  if (s.description.size() > kMaxDescriptionChars)
    bad("description", "at most " + std::to_string(kMaxDescriptionChars) + " characters");
  const auto& o = s.output;
  char eighth[32];
  std::snprintf(eighth, sizeof eighth, "%g", s.sim.height_m / 8);
  // The wave trackers need at least 8 height bins (they refused fewer only after the settle).
  if (!(o.bin_height_m > 0) || o.bin_height_m > s.sim.height_m / 8)
    bad("output.bin_height_m", std::string("must be > 0 m and leave at least 8 height bins in the silo (at most silo.height_m / 8 = ") +
                                   eighth + " m)");
  if (!(o.sample_interval_s >= 0)) bad("output.sample_interval_s", "must be >= 0 s (0 = chosen from c0)");
  if (o.sample_interval_s > 0 && o.sample_interval_s < s.sim.dt_s) bad("output.sample_interval_s", "must be at least one time step (time.dt_s)");
  if (!(o.frame_interval_s >= 0)) bad("output.frame_interval_s", "must be >= 0 s (0 = no periodic frames)");
  if (o.frame_width_px < 64 || o.frame_width_px > 8192 || o.frame_width_px % 2) bad("output.frame_width_px", "must be an even number from 64 to 8192");
  if (o.frame_height_px < 64 || o.frame_height_px > 8192 || o.frame_height_px % 2) bad("output.frame_height_px", "must be an even number from 64 to 8192");
  if (o.movie_fps < 1 || o.movie_fps > 240) bad("output.movie_fps", "must be from 1 to 240");
  if (o.movie_crf < 0 || o.movie_crf > 51) bad("output.movie_crf", "must be from 0 (lossless) to 51 (x264's CRF scale)");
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
  std::vector<SceneOverride> with;
  for (const auto& o : overrides) with.push_back({o, ""});
  return load_scene_with(path, with);
}

Scene load_scene_with(const std::string& path, const std::vector<SceneOverride>& overrides) {
  Scene s = path.empty() ? builtin_default() : parse_scene_text(read_file_text(path), path);
  // A time step given on the command line is the step to use: it switches the scene's rule to
  // "fixed" unless the same command line also names a rule.
  std::string dt_origin;
  bool sets_rule = false;
  for (const auto& o : overrides) {
    apply_override(s, o.assignment, o.origin);
    const std::string key = resolve_alias(o.assignment.substr(0, o.assignment.find('=')));
    if (key == "time.dt_s") dt_origin = s.origin["time.dt_s"];
    sets_rule = sets_rule || key == "time.dt_rule";
  }
  if (!dt_origin.empty() && !sets_rule) {
    s.sim.dt_rule = sim::TimeStepRule::Fixed;
    s.origin["time.dt_rule"] = dt_origin;
  }
  sim::apply_time_step_rule(s.sim);
  if (s.sim.dt_rule == sim::TimeStepRule::Contact)
    s.origin["time.dt_s"] = "time.dt_rule = \"contact\" (" + s.origin["time.dt_rule"] + ")";
  validate_scene(s);
  return s;
}

namespace {

// Every key in sections, each line ending with the comment comment_of(key) gives.
template <class Comment>
std::string keys_as_toml(const Scene& s, Comment comment_of) {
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
    std::string comment = comment_of(k);
    for (char& c : comment)
      if (c == '\n' || c == '\r') c = ' ';  // a comment ends at the line's end
    out << leaf << " = " << k.get(s) << "  # " << comment << "\n";
  }
  return out.str();
}

}  // namespace

std::string scene_to_toml(const Scene& s) {
  return keys_as_toml(s, [](const SceneKey& k) { return k.help; });
}

std::string scene_to_toml_with_origins(const Scene& s) {
  std::string head;
  // A built-in base is named again so that the text says what it was made from; a file base is not
  // (its path is relative to the first file): every key is written, so the base changes no value.
  if (s.base == "default" || s.base == "paper") head = "base = \"" + s.base + "\"\n";
  else if (!s.base.empty()) head = "# base = " + quote_text(s.base) + " (every key is written out below)\n";
  return head + keys_as_toml(s, [&s](const SceneKey& k) {
           auto it = s.origin.find(k.name);
           return it == s.origin.end() ? s.source : it->second;
         });
}

std::string scene_base_text(const Scene& s) {
  const std::string how = s.base_named ? "" : "; the file names no base";
  if (s.base.empty()) return "";
  if (s.base == "default") return "base default: the built-in default scene (assets/scenes/default.toml" + how + ")";
  if (s.base == "paper") return "base paper: the paper's scene (assets/scenes/paper.toml)";
  return "base " + s.base + ": another scene file";
}

}  // namespace silo::app
