#include "app/scene_keys.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "render/mp4_writer.h"

namespace silo::app {
// A text value as a TOML basic string that is also a JSON string: quotes, backslashes and control
// characters escaped (\", \\, \n, \uXXXX; DEL too, which TOML forbids raw); bytes that are not UTF-8
// become U+FFFD. summary.json, the scene files written by --dump-scene and (before silo-run-2) run.h5's /scene
// read it back; run.h5 now stores the decoded text (app/store_output.cpp).
std::string quote_text(const std::string& value) {
  std::string q = nlohmann::json(value).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(q.size());
  for (char c : q) {
    if (c == '\x7f') out += "\\u007f";
    else out += c;
  }
  return out;
}

std::string unquote_text(const std::string& quoted) {
  if (quoted.size() >= 2 && quoted.front() == '"' && quoted.back() == '"') {
    try {
      const nlohmann::json j = nlohmann::json::parse(quoted);
      if (j.is_string()) return j.get<std::string>();
    } catch (const nlohmann::json::exception&) {
      // written unescaped by an older version: the characters between the quotes, as they are
    }
    return quoted.substr(1, quoted.size() - 2);
  }
  return quoted;
}

namespace {

std::string trim(std::string s) {
  auto ws = [](unsigned char c) { return std::isspace(c); };
  s.erase(s.begin(), std::find_if_not(s.begin(), s.end(), ws));
  s.erase(std::find_if_not(s.rbegin(), s.rend(), ws).base(), s.end());
  return s;
}

std::string unquote(std::string s) {
  s = trim(s);
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) return s.substr(1, s.size() - 2);
  return s;
}

double parse_real(const std::string& text) {
  const std::string t = trim(text);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(t, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != t.size()) throw std::invalid_argument("expected a number, got \"" + t + "\"");
  return v;
}

long long parse_integer(const std::string& text) {
  const double v = parse_real(text);
  if (v != std::floor(v) || std::fabs(v) > 9e15) throw std::invalid_argument("expected an integer, got \"" + trim(text) + "\"");
  return static_cast<long long>(v);
}

bool parse_bool(const std::string& text) {
  const std::string t = trim(text);
  if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "0" || t == "no" || t == "off") return false;
  throw std::invalid_argument("expected true or false, got \"" + t + "\"");
}

// The shortest text that reads back as the same double (0.66, not 0.66000000000000003).
std::string real_text(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string r(buf, res.ptr);
  if (r.find_first_of(".eEn") == std::string::npos) r += ".0";  // TOML float
  return r;
}

std::vector<double> parse_list(const std::string& text) {
  std::string t = trim(text);
  if (!t.empty() && t.front() == '[') t = t.substr(1);
  if (!t.empty() && t.back() == ']') t.pop_back();
  std::vector<double> out;
  std::stringstream ss(t);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!trim(item).empty()) out.push_back(parse_real(item));
  return out;
}

template <class Ref>
SceneKey real(std::string name, std::string help, Ref ref) {
  return {std::move(name), KeyType::Real, std::move(help), {},
          [ref](Scene& s, const std::string& t) { ref(s) = parse_real(t); },
          [ref](const Scene& s) { return real_text(ref(const_cast<Scene&>(s))); },
          [ref](const Scene& s) { return static_cast<double>(ref(const_cast<Scene&>(s))); }};
}

template <class Ref>
SceneKey integer(std::string name, std::string help, Ref ref) {
  return {std::move(name), KeyType::Integer, std::move(help), {},
          [ref](Scene& s, const std::string& t) {
            const long long v = parse_integer(t);
            using T = std::remove_reference_t<decltype(ref(s))>;
            const double lo = static_cast<double>(std::numeric_limits<T>::min());
            const double hi = static_cast<double>(std::numeric_limits<T>::max());
            if (static_cast<double>(v) < lo || static_cast<double>(v) > hi)
              throw std::invalid_argument("integer out of range: " + trim(t));
            ref(s) = static_cast<T>(v);
          },
          [ref](const Scene& s) { return std::to_string(ref(const_cast<Scene&>(s))); },
          [ref](const Scene& s) { return static_cast<double>(ref(const_cast<Scene&>(s))); }};
}

template <class Ref>
SceneKey boolean(std::string name, std::string help, Ref ref) {
  return {std::move(name), KeyType::Boolean, std::move(help), {},
          [ref](Scene& s, const std::string& t) { ref(s) = parse_bool(t); },
          [ref](const Scene& s) { return std::string(ref(const_cast<Scene&>(s)) ? "true" : "false"); },
          [ref](const Scene& s) { return ref(const_cast<Scene&>(s)) ? 1.0 : 0.0; }};
}

template <class Ref>
SceneKey text(std::string name, std::string help, Ref ref) {
  return {std::move(name), KeyType::Text, std::move(help), {},
          [ref](Scene& s, const std::string& t) { ref(s) = unquote(t); },
          [ref](const Scene& s) { return quote_text(ref(const_cast<Scene&>(s))); },
          [](const Scene&) { return std::nan(""); }};
}

template <class E, class Ref>
SceneKey choice(std::string name, std::string help, std::vector<std::pair<std::string, E>> options, Ref ref) {
  std::vector<std::string> names;
  for (auto& o : options) names.push_back(o.first);
  return {std::move(name), KeyType::Choice, std::move(help), names,
          [ref, options, names](Scene& s, const std::string& t) {
            const std::string v = unquote(t);
            for (auto& o : options)
              if (o.first == v) {
                ref(s) = o.second;
                return;
              }
            std::string all;
            for (auto& n : names) all += (all.empty() ? "" : ", ") + ("\"" + n + "\"");
            throw std::invalid_argument("expected one of " + all + ", got \"" + v + "\"");
          },
          [ref, options](const Scene& s) {
            for (auto& o : options)
              if (o.second == ref(const_cast<Scene&>(s))) return "\"" + o.first + "\"";
            return std::string("\"?\"");
          },
          [](const Scene&) { return std::nan(""); }};
}

template <class Ref>
SceneKey real_list(std::string name, std::string help, Ref ref) {
  return {std::move(name), KeyType::RealList, std::move(help), {},
          [ref](Scene& s, const std::string& t) { ref(s) = parse_list(t); },
          [ref](const Scene& s) {
            std::string out = "[";
            for (double v : ref(const_cast<Scene&>(s))) out += (out.size() > 1 ? ", " : "") + real_text(v);
            return out + "]";
          },
          [](const Scene&) { return std::nan(""); }};
}

std::vector<std::pair<std::string, std::string>> x264_preset_choices() {
  std::vector<std::pair<std::string, std::string>> c;
  for (const std::string& p : render::x264_presets()) c.emplace_back(p, p);
  return c;
}

#define REF(expr) [](Scene& s) -> auto& { return s.expr; }

std::vector<SceneKey> make_keys() {
  using sim::Dimension;
  using sim::InitMethod;
  using sim::Precision;
  return {
      text("name", "scene name", REF(name)),
      text("description", "what the scene is for", REF(description)),
      integer("particles.count", "number of spheres", REF(sim.count)),
      real("particles.diameter_m", "sphere diameter d, m", REF(sim.diameter_m)),
      real("particles.density_kg_per_m3", "density rho, kg/m^3", REF(sim.density_kg_per_m3)),
      real("particles.youngs_modulus_pa", "Young's modulus E, Pa", REF(sim.youngs_modulus_pa)),
      real("particles.poisson_ratio", "Poisson ratio nu", REF(sim.poisson_ratio)),
      real("particles.restitution", "coefficient of restitution e", REF(sim.restitution)),
      real("particles.friction", "friction coefficient mu", REF(sim.friction)),
      real("silo.width_m", "silo width W (x), m", REF(sim.width_m)),
      real("silo.height_m", "silo height H (y), m", REF(sim.height_m)),
      real("silo.depth_m", "silo depth (z, between front and back walls), m", REF(sim.depth_m)),
      real("silo.outlet_width_m", "outlet width D, centred, m", REF(sim.outlet_width_m)),
      real("silo.hopper_half_angle_deg", "a wedge above the outlet: its walls' half-angle from the vertical, degrees (0 = a flat floor)", REF(sim.hopper_half_angle_deg)),
      real("gravity.g", "gravity G in multiples of g = 9.8 m/s^2", REF(sim.gravity_g)),
      real("time.dt_s", "time step, s (set from the rule when time.dt_rule = \"contact\")", REF(sim.dt_s)),
      choice<sim::TimeStepRule>("time.dt_rule", "\"fixed\" (time.dt_s as given) or \"contact\" (a fraction of the Hertz collision time)",
                                {{"fixed", sim::TimeStepRule::Fixed}, {"contact", sim::TimeStepRule::Contact}}, REF(sim.dt_rule)),
      real("time.dt_contact_fraction", "with dt_rule = \"contact\": dt = this fraction of the Hertz collision time", REF(sim.dt_contact_fraction)),
      real("neighbours.skin_m", "Verlet skin, m", REF(sim.skin_m)),
      integer("neighbours.sort_every", "spatial re-sort every N list builds (0 = never)", REF(sim.sort_every_rebuilds)),
      choice<InitMethod>("protocol.init", "initial positions: \"random\" (the paper's) or \"lattice\" (jittered hexagonal, faster)",
                         {{"random", InitMethod::Random}, {"lattice", InitMethod::Lattice}}, REF(sim.init)),
      integer("protocol.seed", "random seed", REF(sim.seed)),
      real("protocol.init_speed_m_per_s", "random initial speed per component, m/s", REF(sim.init_speed_m_per_s)),
      real("protocol.settle_ke_j", "settling ends below this kinetic energy per particle, J", REF(sim.settle_ke_per_particle_j)),
      real("protocol.settle_max_time_s", "longest settling at the full drag, s", REF(sim.settle_max_time_s)),
      real("protocol.settle_damping_per_s", "temporary drag while settling, 1/s", REF(sim.settle_damping_per_s)),
      real("protocol.settle_extension", "a settle still moving at settle_max_time_s goes on for this many times as long at a quarter of the drag (0 = stop at the cap)", REF(sim.settle_extension)),
      real("protocol.drain_time_s", "simulated time after the plug is removed, s", REF(sim.drain_time_s)),
      choice<Dimension>("model.dimension", "\"quasi2d\" (spheres between front and back walls) or \"2d\" (centres in one plane)",
                        {{"quasi2d", Dimension::Quasi2D}, {"2d", Dimension::Strict2D}}, REF(sim.dimension)),
      choice<Precision>("model.precision", "\"double\" (the reference) or \"mixed\" (contact forces in float, positions and velocities in double)", {{"double", Precision::Double}, {"mixed", Precision::Mixed}},
                        REF(sim.precision)),
      integer("run.threads", "simulation threads (0 = all cores)", REF(sim.threads)),
      real("output.sample_interval_s", "spacetime sampling interval, s (0 = from c0 and the bin height)", REF(output.sample_interval_s)),
      real("output.bin_height_m", "spacetime height bin, m", REF(output.bin_height_m)),
      real("output.frame_interval_s", "simulated time between frames, s (0 = none)", REF(output.frame_interval_s)),
      real_list("output.frame_times_s", "extra frames at these simulated times after opening, s", REF(output.frame_times_s)),
      boolean("output.png", "write PNG frames", REF(output.png)),
      boolean("output.movie", "write movie.mp4", REF(output.movie)),
      integer("output.movie_fps", "movie frames per second (1 s of movie = frame_interval_s x movie_fps simulated s)", REF(output.movie_fps)),
      integer("output.movie_crf", "movie quality, x264 CRF 0-51 (lower = better and larger; 18-23 typical)", REF(output.movie_crf)),
      choice<std::string>("output.movie_preset", "x264 speed preset: slower ones give smaller files at the same quality",
                          x264_preset_choices(), REF(output.movie_preset)),
      integer("output.frame_width_px", "frame width, px", REF(output.frame_width_px)),
      integer("output.frame_height_px", "frame height, px", REF(output.frame_height_px)),
      boolean("output.store_frames", "store frame positions and velocities in run.h5", REF(output.store_frames)),
      boolean("output.vtk", "write the frames and the spacetime as VTK XML (frames.pvd, spacetime.vti) for ParaView and VisIt",
              REF(output.vtk)),
      boolean("output.lammps_dump", "write the frames as a LAMMPS text dump (frames.dump) for OVITO", REF(output.lammps_dump)),
      real("output.flush_interval_s", "wall-clock seconds between flushes of run.h5", REF(output.flush_interval_s)),
      real("output.checkpoint_interval_s", "simulated seconds between checkpoints in run.h5", REF(output.checkpoint_interval_s)),
      real("render.vy_range_m_per_s", "colour range of vy, +- m/s (0 = from the scene)", REF(render.vy_range_m_per_s)),
      real_list("render.zoom_m", "view window [x0, y0, x1, y1], m (empty = the filled column)", REF(render.zoom_m)),
      choice<SpacetimePanel>("render.spacetime_panel",
                             "the frames' spacetime panel: \"anomaly\" (vy minus its running median per bin, what the tracker reads) or \"vy\" (raw mean vy)",
                             {{"anomaly", SpacetimePanel::Anomaly}, {"vy", SpacetimePanel::Vy}}, REF(render.spacetime_panel)),
  };
}

const std::map<std::string, std::string>& aliases() {
  static const std::map<std::string, std::string> a = {
      {"G", "gravity.g"},          {"E", "particles.youngs_modulus_pa"}, {"D", "silo.outlet_width_m"},
      {"N", "particles.count"},    {"W", "silo.width_m"},                {"H", "silo.height_m"},
      {"dt", "time.dt_s"},         {"seed", "protocol.seed"},            {"threads", "run.threads"},
      {"drain", "protocol.drain_time_s"}};
  return a;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return row[b.size()];
}

}  // namespace

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = make_keys();
  return keys;
}

std::string resolve_alias(const std::string& name) {
  auto it = aliases().find(name);
  return it == aliases().end() ? name : it->second;
}

const SceneKey* find_key(const std::string& name) {
  const std::string full = resolve_alias(name);
  for (const auto& k : scene_keys())
    if (k.name == full) return &k;
  return nullptr;
}

std::string closest_key(const std::string& name) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& k : scene_keys()) {
    // Compare with the whole key and with its last part.
    const std::string tail = k.name.substr(k.name.find('.') + 1);
    const std::size_t d = std::min(edit_distance(name, k.name), edit_distance(name, tail) + 2);
    if (d < best_d) {
      best_d = d;
      best = k.name;
    }
  }
  return best_d <= std::max<std::size_t>(3, name.size() / 3) ? best : "";
}

}  // namespace silo::app
