// Reading a scene: the built-in default or a TOML file, then --set key=value overrides, then
// validation. Every problem names the file, the key, the value and what was expected.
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

// path empty = the built-in default scene (assets/scenes/default.toml, compiled in).
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene parse_scene_text(const std::string& toml_text, const std::string& source_name);
void apply_override(Scene& scene, const std::string& assignment);   // "key=value"
void validate_scene(const Scene& scene);                             // throws SceneError
std::string scene_to_toml(const Scene& scene);                       // every key, for run records
const char* builtin_default_scene_toml();

}  // namespace silo::app
