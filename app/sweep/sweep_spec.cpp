#include "app/sweep/sweep_spec.h"

#include <toml++/toml.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "app/scene_file.h"

namespace silo::app {

namespace {

std::runtime_error bad(const std::string& file, const std::string& what) {
  return std::runtime_error(file + ": " + what + " (docs/sweep.md lists the form)");
}

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::vector<double> numbers(const toml::array& a, const std::string& file, const std::string& what) {
  std::vector<double> v;
  for (const auto& x : a) {
    if (auto d = x.value<double>()) v.push_back(*d);
    else throw bad(file, what + ": every entry must be a number");
  }
  return v;
}

}  // namespace

double round_to_12_digits(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return std::strtod(b, nullptr);
}

std::vector<std::string> SweepPoint::sets() const {
  std::vector<std::string> s;
  for (const auto& [k, v] : values) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    s.push_back(k + "=" + b);
  }
  return s;
}

SweepSpec read_sweep(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": no such sweep file");
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw bad(path, std::string("not valid TOML: ") + std::string(e.description()));
  }
  SweepSpec s;
  s.source = path;
  const auto* sw = t["sweep"].as_table();
  if (!sw) throw bad(path, "no [sweep] table");
  s.name = (*sw)["name"].value_or(std::string("sweep"));
  const std::string scene = (*sw)["scene"].value_or(std::string());
  if (!scene.empty()) {
    const std::filesystem::path p = std::filesystem::path(scene).is_absolute()
                                        ? std::filesystem::path(scene)
                                        : std::filesystem::path(path).parent_path() / scene;
    s.scene = p.lexically_normal().string();
  }
  s.replicas = static_cast<int>((*sw)["replicas"].value_or(int64_t{1}));
  if (s.replicas < 1) throw bad(path, "replicas must be at least 1");
  s.drain_time_s = (*sw)["drain_time_s"].value_or(0.0);
  if (s.drain_time_s < 0) throw bad(path, "drain_time_s must be positive");
  s.render = (*sw)["render"].value_or(false);
  if (const auto* set = (*sw)["set"].as_array())
    for (const auto& x : *set) {
      if (auto str = x.value<std::string>()) s.sets.push_back(*str);
      else throw bad(path, "set: every entry must be a \"key=value\" string");
    }
  const auto* axes = t["axis"].as_array();
  if (!axes || axes->empty()) throw bad(path, "no [[axis]] tables");
  for (const auto& node : *axes) {
    const auto* a = node.as_table();
    if (!a) throw bad(path, "[[axis]] must be tables");
    SweepAxis ax;
    ax.key = (*a)["key"].value_or(std::string());
    if (ax.key.empty()) throw bad(path, "an [[axis]] without key");
    if (const auto* v = (*a)["values"].as_array()) {
      ax.values = numbers(*v, path, "axis " + ax.key + " values");
    } else if (const auto* r = (*a)["log_range"].as_array()) {
      const auto x = numbers(*r, path, "axis " + ax.key + " log_range");
      if (x.size() != 3 || !(x[0] > 0) || !(x[1] > 0) || x[2] < 1 || x[2] != std::floor(x[2]))
        throw bad(path, "axis " + ax.key + ": log_range = [from > 0, to > 0, count ≥ 1]");
      const int n = static_cast<int>(x[2]);
      for (int i = 0; i < n; ++i) ax.values.push_back(n == 1 ? x[0] : round_to_12_digits(x[0] * std::pow(x[1] / x[0], double(i) / (n - 1))));
    } else if (const auto* r = (*a)["range"].as_array()) {
      const auto x = numbers(*r, path, "axis " + ax.key + " range");
      if (x.size() != 3 || x[2] < 1 || x[2] != std::floor(x[2])) throw bad(path, "axis " + ax.key + ": range = [from, to, count ≥ 1]");
      const int n = static_cast<int>(x[2]);
      for (int i = 0; i < n; ++i) ax.values.push_back(n == 1 ? x[0] : round_to_12_digits(x[0] + (x[1] - x[0]) * i / (n - 1)));
    } else {
      throw bad(path, "axis " + ax.key + ": give values, log_range or range");
    }
    if (ax.values.empty()) throw bad(path, "axis " + ax.key + " has no values");
    s.axes.push_back(std::move(ax));
  }
  // Every point must be a valid scene before anything runs: the first bad one is named.
  // Each override is named by where it is written in the sweep file.
  for (const SweepPoint& p : sweep_points(s)) {
    std::vector<SceneOverride> sets;
    for (const std::string& x : s.sets) sets.push_back({x, path + " [sweep] set \"" + x + "\""});
    const std::vector<std::string> axis_sets = p.sets();
    for (std::size_t a = 0; a < axis_sets.size(); ++a)
      sets.push_back({axis_sets[a], path + " [[axis]] " + p.values[a].first + " = " + number_text(p.values[a].second)});
    try {
      (void)load_scene_with(s.scene, sets);
    } catch (const std::exception& e) {
      throw bad(path, "point " + p.label + " is not a valid scene: " + e.what());
    }
  }
  return s;
}

std::vector<SweepPoint> sweep_points(const SweepSpec& spec) {
  std::vector<SweepPoint> out;
  std::size_t total = 1;
  for (const SweepAxis& a : spec.axes) total *= a.values.size();
  for (std::size_t i = 0; i < total; ++i) {
    SweepPoint p;
    p.index = static_cast<int>(i);
    std::size_t rest = i;
    std::vector<std::pair<std::string, double>> rev;
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      const SweepAxis& ax = spec.axes[a];
      rev.emplace_back(ax.key, ax.values[rest % ax.values.size()]);
      rest /= ax.values.size();
    }
    p.values.assign(rev.rbegin(), rev.rend());
    for (const auto& [k, v] : p.values) p.label += (p.label.empty() ? "" : "_") + k + "=" + number_text(v);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<SweepPoint> shard_points(const std::vector<SweepPoint>& points, int i, int n) {
  if (n < 1 || i < 1 || i > n) throw std::runtime_error("--shard I/N needs 1 <= I <= N");
  std::vector<SweepPoint> out;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(n)) == i - 1) out.push_back(points[k]);
  return out;
}

std::vector<SweepPoint> selection_first(const SweepSpec& spec, const std::vector<SweepPoint>& points, const std::vector<std::string>& only) {
  std::vector<SweepPoint> ordered = points;
  std::stable_partition(ordered.begin(), ordered.end(), [&](const SweepPoint& p) { return point_selected(spec, p, only); });
  return ordered;
}

bool point_selected(const SweepSpec& spec, const SweepPoint& point, const std::vector<std::string>& only) {
  for (const std::string& filter : only) {
    const std::size_t eq = filter.find('=');
    const std::string key = filter.substr(0, eq);
    const SweepAxis* axis = nullptr;
    for (const SweepAxis& a : spec.axes)
      if (a.key == key) axis = &a;
    if (eq == std::string::npos || eq + 1 >= filter.size() || !axis) {
      std::string keys;
      for (const SweepAxis& a : spec.axes) keys += (keys.empty() ? "" : ", ") + a.key;
      throw std::runtime_error("--only " + filter + ": give AXIS=V[,V...] with AXIS one of the sweep's axes (" + keys + ")");
    }
    auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); };
    double value = 0;
    for (const auto& [k, v] : point.values)
      if (k == key) value = v;
    bool any = false;
    std::size_t from = eq + 1;
    while (from <= filter.size()) {
      const std::size_t comma = std::min(filter.find(',', from), filter.size());
      const std::string text = filter.substr(from, comma - from);
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      bool on_axis = !text.empty() && end && *end == '\0';
      if (on_axis) {
        on_axis = false;
        for (double a : axis->values) on_axis = on_axis || same(a, v);
      }
      if (!on_axis) {
        std::string values;
        for (double a : axis->values) values += (values.empty() ? "" : ", ") + number_text(a);
        throw std::runtime_error("--only " + filter + ": '" + text + "' is not a value of axis " + key + " (" + values + ")");
      }
      any = any || same(v, value);
      from = comma + 1;
    }
    if (!any) return false;
  }
  return true;
}

}  // namespace silo::app
