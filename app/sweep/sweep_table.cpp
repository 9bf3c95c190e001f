#include "app/sweep/sweep_table.h"

#include <cmath>
#include <sstream>

namespace silo::app {

namespace {

nlohmann::json at(const nlohmann::json& j, const std::vector<const char*>& path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return *p;
}

// The numeric columns and where each comes from in summary.json.
struct Source {
  const char* column;
  std::vector<const char*> path;
};
const std::vector<Source>& sources() {
  static const std::vector<Source> s = {
      {"discharge_rate_per_s", {"discharge", "rate_per_s"}},
      {"discharge_rate_err_per_s", {"discharge", "rate_err_per_s"}},
      {"wave_speed_m_per_s", {"waves", "speed_m_per_s"}},
      {"wave_speed_err_m_per_s", {"waves", "speed_err_m_per_s"}},
      {"wave_speed_over_c0", {"waves", "speed_over_c0"}},
      {"wave_frequency_hz", {"waves", "frequency_hz"}},
      {"wave_frequency_err_hz", {"waves", "frequency_err_hz"}},
      {"wavelength_m", {"waves", "wavelength_m"}},
      {"wavelength_err_m", {"waves", "wavelength_err_m"}},
      {"opening_front_speed_m_per_s", {"waves_static", "first_arrival_speed_m_per_s"}},
      {"bulk_volume_fraction", {"bulk_volume_fraction"}},
      {"coordination_number", {"coordination_number"}},
      {"max_overlap_ratio", {"max_overlap_ratio"}},
      {"inertial_number_bulk", {"inertial_number_bulk"}},
      {"inertial_number_outlet", {"inertial_number_outlet"}},
      {"gravity_g", {"scene", "gravity.g"}},
      {"youngs_modulus_pa", {"scene", "particles.youngs_modulus_pa"}},
      {"outlet_width_m", {"scene", "silo.outlet_width_m"}},
      {"diameter_m", {"scene", "particles.diameter_m"}},
      {"gamma", {"derived", "gamma"}},
      {"c0_m_per_s", {"derived", "c0_m_per_s"}},
      {"grain_speed_m_per_s", {"derived", "grain_speed_m_per_s"}},
      {"dt_s", {"scene", "time.dt_s"}},
      {"wall_time_s", {"wall_time_s"}},
  };
  return s;
}

}  // namespace

const std::vector<std::string>& sweep_columns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> v = {"point", "label", "replica", "seed", "status", "axes"};
    for (const Source& s : sources()) v.push_back(s.column);
    v.push_back("wave_speed_resolved");
    v.push_back("wave_frequency_resolved");
    v.push_back("state_hash");
    v.push_back("warnings");
    v.push_back("dir");
    return v;
  }();
  return c;
}

nlohmann::json sweep_row(const SweepPoint& p, int replica, std::uint64_t seed, const std::string& dir, const nlohmann::json& s) {
  nlohmann::json r;
  r["point"] = p.index;
  r["label"] = p.label;
  r["replica"] = replica;
  r["seed"] = seed;
  r["status"] = s.value("status", "missing");
  nlohmann::json axes = nlohmann::json::object();
  for (const auto& [k, v] : p.values) axes[k] = v;
  r["axes"] = axes;
  for (const Source& src : sources()) {
    const nlohmann::json v = at(s, src.path);
    r[src.column] = v.is_number() ? v : nlohmann::json(nullptr);
  }
  const nlohmann::json sr = at(s, {"waves", "speed_resolved"}), fr = at(s, {"waves", "frequency_resolved"});
  r["wave_speed_resolved"] = sr.is_boolean() && sr.get<bool>();
  r["wave_frequency_resolved"] = fr.is_boolean() && fr.get<bool>();
  r["state_hash"] = s.value("state_hash", "");
  r["warnings"] = s.contains("warnings") ? s["warnings"].size() : 0;
  r["dir"] = dir;
  return r;
}

nlohmann::json point_means(const std::vector<nlohmann::json>& rows) {
  nlohmann::json m = nlohmann::json::object();
  m["replicas"] = rows.size();
  for (const Source& src : sources()) {
    std::vector<double> x;
    for (const auto& r : rows)
      if (r[src.column].is_number()) x.push_back(r[src.column].get<double>());
    nlohmann::json e = {{"n", x.size()}};
    if (!x.empty()) {
      double mean = 0;
      for (double v : x) mean += v;
      mean /= static_cast<double>(x.size());
      e["mean"] = mean;
      if (x.size() >= 2) {
        double ss = 0;
        for (double v : x) ss += (v - mean) * (v - mean);
        e["spread"] = std::sqrt(ss / static_cast<double>(x.size() - 1));
      } else {
        e["spread"] = nullptr;
      }
    }
    m[src.column] = e;
  }
  return m;
}

std::string sweep_csv(const std::vector<nlohmann::json>& rows) {
  std::ostringstream o;
  const auto& cols = sweep_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) o << (i ? "," : "") << cols[i];
  o << "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (i) o << ",";
      const nlohmann::json& v = r[cols[i]];
      if (v.is_null()) continue;
      if (cols[i] == "axes") {
        std::string a;
        for (const auto& [k, x] : v.items()) a += (a.empty() ? "" : ";") + k + "=" + x.dump();
        o << a;
      } else if (v.is_string()) {
        o << v.get<std::string>();  // labels, status, hashes and dirs hold no commas
      } else {
        o << v.dump();
      }
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace silo::app
