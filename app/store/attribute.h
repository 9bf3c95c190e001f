// Attribute: one (key, value) pair of the /scene group (and of /waves), value double, int64 or string.
#pragma once
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace silo::store {

/// A scalar attribute value: HDF5 float64, int64 or variable-length UTF-8 string.
using AttributeValue = std::variant<double, std::int64_t, std::string>;

/// One named scalar attribute.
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
