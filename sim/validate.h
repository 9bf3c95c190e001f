// Validation of a SimConfig before anything runs: every problem names the scene key, the value
// and the allowed range, so the user can fix the file or the --set option.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/config.h"

namespace silo::sim {

struct ConfigIssue {
  std::string key;       // scene key, e.g. "particles.youngs_modulus_pa"
  std::string value;     // the value given
  std::string message;   // what is allowed
};

class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(std::vector<ConfigIssue> issues);
  const std::vector<ConfigIssue>& issues() const { return issues_; }

 private:
  std::vector<ConfigIssue> issues_;
};

std::vector<ConfigIssue> validate(const SimConfig& cfg);
void throw_if_invalid(const SimConfig& cfg);

// Most particles of diameter d that fit in the silo (a hexagonal packing of its width x height).
int max_particles_that_fit(const SimConfig& cfg);

}  // namespace silo::sim
