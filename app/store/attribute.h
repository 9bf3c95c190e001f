// Attribute: one (key, value) pair of the /scene group (and of /waves), value double, int64, string or a
// list of doubles (a 1-D float64 attribute, e.g. the scene's render.zoom_m).
#pragma once
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace silo::store {

/// An attribute value: HDF5 scalar float64, int64 or variable-length UTF-8 string, or a 1-D float64 array
/// (any length, also 0 or 1: only a scalar dataspace reads back as a scalar).
using AttributeValue = std::variant<double, std::int64_t, std::string, std::vector<double>>;

/// One named attribute.
struct Attribute {
  std::string key;       ///< attribute name, e.g. "particles.youngs_modulus_pa" (must not contain '/')
  AttributeValue value;  ///< its value
  bool operator==(const Attribute&) const = default;
};

/// The value of `key` in `attributes`, or nullptr if absent.
inline const AttributeValue* find_attribute(const std::vector<Attribute>& attributes, const std::string& key) {
  for (const Attribute& a : attributes)
    if (a.key == key) return &a.value;
  return nullptr;
}

}  // namespace silo::store
