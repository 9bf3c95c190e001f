// The scene keys: one table that names every parameter, its type, unit and range, and knows
// how to read and write it. The TOML reader, --set, the HDF5 /scene attributes and
// summary.json all go through it, so a key is spelled once.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "app/scene.h"

namespace silo::app {

enum class KeyType { Real, Integer, Boolean, Text, Choice, RealList };

// A text value as a quoted TOML basic string (also a JSON string): quotes, backslashes and control
// characters escaped. SceneKey::get() of a text key returns this.
std::string quote_text(const std::string& value);
// The value of such a quoted string (escapes decoded); an unquoted text is returned as it is, and a
// quoted one that does not decode (written unescaped by an older version) loses its quotes only.
std::string unquote_text(const std::string& quoted);

struct SceneKey {
  std::string name;                       // dotted TOML key, e.g. "particles.youngs_modulus_pa"
  KeyType type;
  std::string help;                       // one line, with the unit
  std::vector<std::string> choices;       // for Choice
  // Set from text (a --set value or a TOML scalar rendered as text). Throws std::invalid_argument
  // with what was expected.
  std::function<void(Scene&, const std::string&)> set;
  std::function<std::string(const Scene&)> get;   // the value as text (TOML syntax)
  std::function<double(const Scene&)> number;     // numeric value for Real/Integer/Boolean (NaN otherwise)
};

const std::vector<SceneKey>& scene_keys();
const SceneKey* find_key(const std::string& name);      // nullptr if unknown (aliases resolved)
std::string resolve_alias(const std::string& name);     // "E" -> "particles.youngs_modulus_pa", ...
std::string closest_key(const std::string& name);       // best guess for an unknown key ("" if none close)

}  // namespace silo::app
