#include "app/packing_cache.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include "app/pipeline/signals.h"
#include "app/progress.h"
#include "app/settle_eta.h"
#include "sim/checkpoint_io.h"

namespace silo::app {

std::string cache_directory() {
  if (const char* d = std::getenv("SILO_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/silo";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/silo";
  return "/tmp/silo-cache";
}

std::string settle_key(const sim::SimConfig& c) {
  std::ostringstream s;
  s.precision(17);
  // Version tag first: bump it when the engine's settling changes (v3: the low-drag extension).
  s << "v3|" << c.count << '|' << c.diameter_m << '|' << c.density_kg_per_m3 << '|' << c.youngs_modulus_pa << '|'
    << c.poisson_ratio << '|' << c.restitution << '|' << c.friction << '|' << c.width_m << '|' << c.height_m << '|'
    << c.depth_m << '|' << c.gravity_g << '|' << c.dt_s << '|' << static_cast<int>(c.init) << '|' << c.seed << '|'
    << c.init_speed_m_per_s << '|' << c.settle_ke_per_particle_j << '|' << c.settle_max_time_s << '|'
    << c.settle_damping_per_s << '|' << c.settle_extension << '|' << static_cast<int>(c.dimension) << '|' << static_cast<int>(c.precision);
  // A hopper's wedge ends at the outlet's edges, so its packing depends on D (a flat silo's does not:
  // the plug is in while it settles). Flat silos keep the key they always had.
  if (c.hopper_half_angle_deg > 0) s << "|hopper|" << c.hopper_half_angle_deg << '|' << c.outlet_width_m;
  // FNV-1a 64 of the description.
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : s.str()) h = (h ^ ch) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string settle_warning(const sim::SettleResult& r, const sim::SimConfig& cfg) {
  if (r.converged) return "";
  char b[320];
  std::snprintf(b, sizeof b,
                "settle did not converge: stopped at its cap of %.3g s (%lld steps) with a kinetic energy of %.2e J "
                "per particle, above the target %.2e J; the packing was still moving when the outlet opened "
                "(raise protocol.settle_max_time_s)",
                r.settle_time_s, static_cast<long long>(r.settle_steps), r.ke_per_particle_j, cfg.settle_ke_per_particle_j);
  return b;
}

std::string settle_record_path(const std::string& cache_file) {
  const std::string ext = ".bin";
  const bool has_ext = cache_file.size() >= ext.size() && cache_file.compare(cache_file.size() - ext.size(), ext.size(), ext) == 0;
  return (has_ext ? cache_file.substr(0, cache_file.size() - ext.size()) : cache_file) + ".settle.json";
}

namespace {
constexpr const char* kRecordFormat = "silo settle record 1";
}

void write_settle_record(const std::string& path, const sim::SettleResult& r) {
  const nlohmann::json j = {{"format", kRecordFormat},
                            {"converged", r.converged},
                            {"kinetic_energy_per_particle_j", r.ke_per_particle_j},
                            {"simulated_s", r.settle_time_s},
                            {"steps", r.settle_steps},
                            {"extended", r.extended}};
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp);
    f << j.dump(2) << "\n";
    if (!f) throw std::runtime_error("write failed: " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

int remove_orphaned_temporaries(const std::string& dir) {
  // NAME.tmpPID is written by process PID and renamed when complete; one whose process is gone was
  // left by a kill (the cache never otherwise forgets it).
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".tmp");
    if (at == std::string::npos || at + 4 >= name.size()) continue;
    const std::string digits = name.substr(at + 4);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid > 0 && (::kill(pid, 0) == 0 || errno != ESRCH)) continue;  // alive (or not ours to judge)
    std::error_code rm;
    if (std::filesystem::remove(entry.path(), rm)) ++removed;
  }
  return removed;
}

bool read_settle_record(const std::string& path, sim::SettleResult& r) {
  std::ifstream f(path);
  if (!f) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    if (j.at("format").get<std::string>() != kRecordFormat) return false;
    sim::SettleResult x;
    x.converged = j.at("converged").get<bool>();
    x.ke_per_particle_j = j.at("kinetic_energy_per_particle_j").get<double>();
    x.settle_time_s = j.at("simulated_s").get<double>();
    x.settle_steps = j.at("steps").get<std::int64_t>();
    x.extended = j.value("extended", false);
    r = x;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

Prepared prepare_settled_once(const sim::SimConfig& cfg, Progress& progress, bool use_cache, bool open) {
  Prepared out;
  const std::string dir = cache_directory();
  out.cache_file = dir + "/settled-" + settle_key(cfg) + ".bin";
  const std::string record_file = settle_record_path(out.cache_file);
  sim::Checkpoint cp;
  sim::SettleResult record;
  std::string why;
  bool cached = use_cache && sim::read_checkpoint_binary(out.cache_file, cp, &why);
  // A damaged or foreign entry is said, removed and settled again, so that it does not fail every
  // later run of the scene.
  auto discard = [&](const std::string& reason) {
    progress.message("note: the cached packing " + out.cache_file + " is unusable (" + reason + "); removed, settling afresh");
    std::error_code ec;
    std::filesystem::remove(out.cache_file, ec);
    std::filesystem::remove(record_file, ec);
    cached = false;
  };
  if (use_cache && !cached && why != "absent") discard(why);
  if (cached && !read_settle_record(record_file, record)) {
    // A packing without its settle record (an older cache): whether it converged is unknown.
    progress.message("note: the cached packing " + out.cache_file +
                     " has no settle record (an older silo's cache); settling afresh");
    cached = false;
  }
  if (cached) {
    try {
      out.engine = std::make_unique<sim::Engine>(cfg, cp);  // checks the checkpoint (sim/checkpoint_check.h)
      out.from_cache = true;
      out.settle = record;
    } catch (const sim::SimError& e) {
      discard(e.what());
    }
  }
  if (!cached) {
    const auto t0 = std::chrono::steady_clock::now();
    out.engine = std::make_unique<sim::Engine>(cfg);
    auto last = t0;
    std::int64_t last_steps = 0;
    SettleEta eta;  // the ETA from the KE's own decay (app/settle_eta.h), not from the cap
    bool extended = false;
    out.settle = sim::settle(*out.engine, [&](double t, double ke) {
      if (pipeline::stop_requested()) throw SettleInterrupted(t, out.engine->step_count());
      // Past the cap the settle is in its low-drag extension (sim/protocol.h): another drag, another decay.
      if (!extended && t > cfg.settle_max_time_s + 0.5 * cfg.dt_s) {
        extended = true;
        eta.reset();
      }
      eta.add(t, ke);
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      const std::int64_t steps = out.engine->step_count();
      if (dt > 0.5) {
        const double t_end = extended ? (1.0 + cfg.settle_extension) * cfg.settle_max_time_s : cfg.settle_max_time_s;
        char extra[96];
        std::snprintf(extra, sizeof extra, "KE %.2e of target %.1e J/particle", ke, cfg.settle_ke_per_particle_j);
        progress.update("settle", t, t_end, (steps - last_steps) / dt, extra,
                        settle_eta_text(eta.estimate(cfg.settle_ke_per_particle_j), t, t_end, extended,
                                        progress.wall_s_per_simulated_s(t)));
        last = now;
        last_steps = steps;
      }
    });
    progress.finish();
    out.settle_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (use_cache) {
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      remove_orphaned_temporaries(dir);
      try {
        sim::write_checkpoint_binary(out.cache_file, out.engine->checkpoint());
        write_settle_record(record_file, out.settle);
      } catch (const std::exception& e) {
        progress.message(std::string("note: could not cache the settled packing: ") + e.what());
      }
    }
  }
  if (const std::string w = settle_warning(out.settle, cfg); !w.empty()) {
    progress.message("warning: " + w);
    out.warnings.push_back(w);
  }
  if (open) sim::open_and_reset(*out.engine);
  return out;
}

}  // namespace

bool collapse_failure(const std::string& what) {
  return what.find("beyond the contact model's range") != std::string::npos || what.find("left the silo through") != std::string::npos;
}

double settle_retry_damping_per_s(const sim::SimConfig& cfg) {
  //   c = max(5 c_0, 2.2 sqrt(g G / d))
  return std::max(5.0 * cfg.settle_damping_per_s, 2.2 * std::sqrt(cfg.gravity_m_per_s2() / cfg.diameter_m));
}

// At large Γ (soft grains under strong gravity) the settle's collapse can press grains beyond the
// contact model's range whatever the step (docs/sweep.md, "The high-G, low-E corners"): the paper's
// G = 20, E = 1e4 corner fails with the default drag of 2 /s, and carries with about 2.2 sqrt(g G/d)
// (30 /s at 20 g). So a settle that fails that way is tried again with that drag, then twice it; the
// run says so (a warning), and the packing is cached under the drag that carried it. A scene that
// settles with its own drag is untouched (its packing, cache key and hashes are those of before).
Prepared prepare_settled(const sim::SimConfig& cfg, Progress& progress, bool use_cache, bool open) {
  sim::SimConfig c = cfg;
  std::vector<std::string> failures;
  for (int attempt = 0;; ++attempt) {
    try {
      Prepared out = prepare_settled_once(c, progress, use_cache, open);
      if (!failures.empty()) {
        char w[160];
        std::snprintf(w, sizeof w, "settled with a drag of %.3g /s (with protocol.settle_damping_per_s = %.3g /s the settle's collapse failed: ",
                      c.settle_damping_per_s, cfg.settle_damping_per_s);
        const std::string text = std::string(w) + failures.front() + ")";
        progress.message("warning: " + text);
        out.warnings.insert(out.warnings.begin(), text);
        out.settle_damping_per_s = c.settle_damping_per_s;
      }
      return out;
    } catch (const sim::SimError& e) {
      if (attempt >= 2 || !collapse_failure(e.what())) throw;
      failures.push_back(e.what());
      c.settle_damping_per_s = attempt == 0 ? settle_retry_damping_per_s(cfg) : 2.0 * c.settle_damping_per_s;
      char m[64];
      std::snprintf(m, sizeof m, "%.3g /s", c.settle_damping_per_s);
      progress.message(std::string("note: the settle failed (") + e.what() + "); settling again with a drag of " + m);
    }
  }
}

}  // namespace silo::app
