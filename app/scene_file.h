// Reading a scene: the built-in default or a TOML file, then --set key=value overrides, then
// validation. Every problem names where the value came from (the file, the --set, the base), the
// key, the value and what was expected.
//
// Inheritance: a scene file sets only the keys it names; every other key comes from its base. A file
// names its base with a top-level key, `base = "default"` (the built-in default scene,
// assets/scenes/default.toml, compiled in), `base = "paper"` (assets/scenes/paper.toml, compiled in)
// or `base = "other.toml"` (another scene file, relative to this one; it may have a base of its own).
// A file that names none inherits the built-in default scene, the scene `silo run` runs without a file.
// Under the built-in default are the engine's defaults (sim/config.h, app/scene.h).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "app/scene.h"

namespace silo::app {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An override with the words that name it in errors and in `silo scene show` (origin "" = "--set KEY=VALUE").
struct SceneOverride {
  std::string assignment;   // "key=value"
  std::string origin;       // e.g. "sweep.toml [[axis]] G=2"
};

// path empty = the built-in default scene (assets/scenes/default.toml, compiled in).
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene load_scene_with(const std::string& path, const std::vector<SceneOverride>& overrides);
// A scene file's text (source_name: its path, for messages and for a base given as a relative path).
Scene parse_scene_text(const std::string& toml_text, const std::string& source_name);
void apply_override(Scene& scene, const std::string& assignment, const std::string& origin = "");  // "key=value"
void validate_scene(const Scene& scene);                             // throws SceneError
std::string scene_to_toml(const Scene& scene);                       // every key with its help, for --list-keys
// The resolved scene as a scene file (`silo scene show`): every key with a comment saying where its
// value came from. It reads back (as a file) as the same scene.
std::string scene_to_toml_with_origins(const Scene& scene);
// Which base a scene file inherited, in words ("" for the built-in default itself or a stored scene).
std::string scene_base_text(const Scene& scene);
const char* builtin_default_scene_toml();
const char* builtin_paper_scene_toml();

}  // namespace silo::app
