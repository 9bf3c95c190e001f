#include "app/accuracy/accuracy_rungs.h"

#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

namespace silo::app {

const std::vector<std::string>& reference_sets() {
  static const std::vector<std::string> sets = {"model.dimension=quasi2d", "model.precision=double", "time.dt_rule=fixed"};
  return sets;
}

const std::vector<Rung>& rung_table() {
  static const std::vector<Rung> table = {
      {"reference", {}, false, "quasi-2D, double precision, the scene's fixed time.dt_s"},
      {"replica", {}, true, "the reference from a start with one particle moved by 1e-9 m: the chaos floor"},
      {"contact_dt", {"time.dt_rule=contact"}, false, "dt = time.dt_contact_fraction x the Hertz collision time"},
      {"2d", {"model.dimension=2d"}, false, "strict 2D: centres in one plane, no front/back walls"},
      {"mixed", {"model.precision=mixed"}, false, "forces in float, positions in double"},
      {"contact_dt+mixed", {"time.dt_rule=contact", "model.precision=mixed"}, false, "contact_dt and mixed"},
      {"all", {"model.dimension=2d", "model.precision=mixed", "time.dt_rule=contact"}, false, "2d, mixed and contact_dt"},
  };
  return table;
}

std::vector<Rung> select_rungs(const std::string& names_csv) {
  const auto& table = rung_table();
  if (names_csv.empty()) return table;
  std::vector<bool> wanted(table.size(), false);
  wanted[0] = true;  // the reference is always run: every error is relative to it
  std::stringstream in(names_csv);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    std::size_t k = 0;
    while (k < table.size() && table[k].name != name) ++k;
    if (k == table.size()) {
      std::string known;
      for (const auto& r : table) known += (known.empty() ? "" : ", ") + r.name;
      throw std::invalid_argument("--rungs: unknown rung '" + name + "' (known: " + known + ")");
    }
    wanted[k] = true;
  }
  std::vector<Rung> out;
  for (std::size_t k = 0; k < table.size(); ++k)
    if (wanted[k]) out.push_back(table[k]);
  return out;
}

std::vector<std::string> full_overrides(const Rung& rung) {
  std::vector<std::string> out = reference_sets();
  for (const auto& s : rung.sets) {
    const std::string key = s.substr(0, s.find('='));
    bool replaced = false;
    for (auto& o : out)
      if (o.substr(0, o.find('=')) == key) {
        o = s;
        replaced = true;
      }
    if (!replaced) out.push_back(s);
  }
  return out;
}

std::string overrides_as_toml(const std::vector<std::string>& sets) {
  // Grouped by section, in first-seen order; a value that is not a number or a boolean is quoted.
  std::vector<std::string> sections;
  std::map<std::string, std::string> lines;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    const std::string key = s.substr(0, eq), value = s.substr(eq + 1);
    const auto dot = key.find('.');
    const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
    const std::string leaf = dot == std::string::npos ? key : key.substr(dot + 1);
    char* end = nullptr;
    std::strtod(value.c_str(), &end);
    const bool bare = (!value.empty() && end && *end == '\0') || value == "true" || value == "false";
    if (!lines.count(section)) sections.push_back(section);
    lines[section] += leaf + " = " + (bare ? value : "\"" + value + "\"") + "\n";
  }
  std::string out;
  for (const auto& sec : sections) out += (sec.empty() ? "" : "[" + sec + "]\n") + lines[sec];
  return out;
}

}  // namespace silo::app
