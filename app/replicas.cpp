#include "app/replicas.h"
#include "app/progress.h"
#include "app/output_dir.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "app/scene_file.h"
#include "pipeline/signals.h"

namespace silo::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// Regularised lower incomplete gamma P(a, x) by its series (x < a + 1).
double gamma_p_series(double a, double x) {
  double ap = a, del = 1.0 / a, sum = del;
  for (int n = 0; n < 1000; ++n) {
    ap += 1.0;
    del *= x / ap;
    sum += del;
    if (std::fabs(del) < std::fabs(sum) * 1e-15) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Regularised upper incomplete gamma Q(a, x) by its continued fraction (x ≥ a + 1; modified Lentz).
double gamma_q_fraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

// A headline number of a replica's summary.json.
ReplicaValue measured_value(const nlohmann::json& summary, const std::string& report, const std::string& name,
                            const std::string& unit) {
  ReplicaValue v{kNaN, kNaN, ""};
  if (!summary.contains(report)) {
    v.reason = "no \"" + report + "\" in summary.json";
    return v;
  }
  const nlohmann::json& r = summary[report];
  const std::string key = name + "_" + unit, err = name + "_err_" + unit;
  if (r.value(name + "_resolved", false) && r.contains(key) && r[key].is_number()) {
    v.value = r[key].get<double>();
    if (r.contains(err) && r[err].is_number()) v.error = r[err].get<double>();
  } else {
    v.reason = r.value(name + "_unresolved_reason", std::string("unresolved"));
  }
  return v;
}

ReplicaValue discharge_value(const nlohmann::json& summary) {
  ReplicaValue v{kNaN, kNaN, ""};
  const nlohmann::json d = summary.value("discharge", nlohmann::json::object());
  if (d.value("valid", false) && d.contains("rate_per_s") && d["rate_per_s"].is_number()) {
    v.value = d["rate_per_s"].get<double>();
    if (d.contains("rate_err_per_s") && d["rate_err_per_s"].is_number()) v.error = d["rate_err_per_s"].get<double>();
  } else {
    v.reason = d.value("reason", std::string("no discharge fit"));
  }
  return v;
}

ReplicaValue phi_value(const nlohmann::json& summary) {
  ReplicaValue v{kNaN, kNaN, ""};
  if (summary.contains("bulk_volume_fraction") && summary["bulk_volume_fraction"].is_number())
    v.value = summary["bulk_volume_fraction"].get<double>();
  else
    v.reason = "no bulk volume fraction";
  return v;
}

struct Quantity {
  const char* name;   // key in replicas.json
  const char* label;  // for the printed table
  const char* unit;
  const char* source;  // where in summary.json
  ReplicaValue (*read)(const nlohmann::json&);
};

const Quantity kQuantities[] = {
    {"discharge_rate_per_s", "discharge rate", "/s", "discharge.rate_per_s ± rate_err_per_s", discharge_value},
    {"flow_wave_speed_m_per_s", "flow-wave speed", "m/s", "waves.speed_m_per_s ± speed_err_m_per_s",
     [](const nlohmann::json& s) { return measured_value(s, "waves", "speed", "m_per_s"); }},
    {"flow_wave_frequency_hz", "flow-wave frequency", "Hz", "waves.frequency_hz ± frequency_err_hz",
     [](const nlohmann::json& s) { return measured_value(s, "waves", "frequency", "hz"); }},
    {"flow_wave_wavelength_m", "flow-wave wavelength", "m", "waves.wavelength_m ± wavelength_err_m",
     [](const nlohmann::json& s) { return measured_value(s, "waves", "wavelength", "m"); }},
    {"static_front_speed_m_per_s", "static-front speed", "m/s", "waves_static.speed_m_per_s ± speed_err_m_per_s",
     [](const nlohmann::json& s) { return measured_value(s, "waves_static", "speed", "m_per_s"); }},
    {"bulk_volume_fraction", "bulk phi", "", "bulk_volume_fraction (no single-run error)", phi_value},
};

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

}  // namespace

bool ReplicaValue::resolved() const { return std::isfinite(value); }
bool ReplicaValue::has_error() const { return std::isfinite(error) && error > 0; }

double chi2_upper_tail(double x, int dof) {
  if (dof <= 0) return kNaN;
  if (!(x > 0)) return 1.0;
  const double a = 0.5 * dof, h = 0.5 * x;
  if (!std::isfinite(h)) return 0.0;
  return h < a + 1.0 ? 1.0 - gamma_p_series(a, h) : gamma_q_fraction(a, h);
}

double chi2_quantile_upper(double p, int dof) {
  if (dof <= 0 || !(p > 0 && p < 1)) return kNaN;
  double lo = 0, hi = dof + 10.0 * std::sqrt(2.0 * dof) + 50.0;
  while (chi2_upper_tail(hi, dof) > p) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi2_upper_tail(mid, dof) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ReplicaStats replica_stats(const std::vector<ReplicaValue>& values) {
  ReplicaStats s;
  std::vector<ReplicaValue> v;
  for (const auto& x : values)
    if (x.resolved()) v.push_back(x);
  s.n = static_cast<int>(v.size());
  s.mean = s.spread = s.sem = s.mean_reported_error = s.weighted_mean = s.chi2 = s.chi2_per_dof = s.p_value =
      s.chi2_per_dof_95 = s.error_factor = kNaN;
  if (s.n == 0) {
    s.chi2_reason = "no replica resolved it";
    s.verdict = "no replica resolved it";
    return s;
  }
  double sum = 0;
  for (const auto& x : v) sum += x.value;
  s.mean = sum / s.n;
  int n_err = 0;
  double err_sum = 0;
  for (const auto& x : v)
    if (x.has_error()) {
      ++n_err;
      err_sum += x.error;
    }
  if (n_err > 0) s.mean_reported_error = err_sum / n_err;
  if (s.n < 2) {
    s.chi2_reason = "fewer than 2 replicas resolved it";
    s.verdict = "only 1 replica resolved it: no spread";
    return s;
  }
  double ss = 0;
  for (const auto& x : v) ss += (x.value - s.mean) * (x.value - s.mean);
  s.spread = std::sqrt(ss / (s.n - 1));
  s.sem = s.spread / std::sqrt(static_cast<double>(s.n));
  if (n_err < s.n) {
    s.chi2_reason = n_err == 0 ? "the runs report no error for it" : "a replica reports no error for it";
    s.verdict = "no single-run error to compare with: the spread is the error";
    return s;
  }
  double w_sum = 0, wx = 0;
  for (const auto& x : v) {
    const double w = 1.0 / (x.error * x.error);
    w_sum += w;
    wx += w * x.value;
  }
  s.weighted_mean = wx / w_sum;
  s.chi2 = 0;
  for (const auto& x : v) s.chi2 += std::pow((x.value - s.weighted_mean) / x.error, 2);
  s.dof = s.n - 1;
  s.chi2_per_dof = s.chi2 / s.dof;
  s.p_value = chi2_upper_tail(s.chi2, s.dof);
  s.chi2_per_dof_95 = chi2_quantile_upper(0.05, s.dof) / s.dof;
  s.errors_cover = s.p_value >= 0.05;
  s.error_factor = std::sqrt(s.chi2_per_dof);
  s.chi2_valid = true;
  if (s.errors_cover)
    s.verdict = "errors cover the scatter" +
                fmt(" (chi2/dof = %.3g for %.0f dof, p = %.3g; the 95%% limit is %.3g)", s.chi2_per_dof, s.dof, s.p_value,
                    s.chi2_per_dof_95);
  else
    s.verdict = "the single-run error does NOT cover what a replica does: the scatter is " +
                fmt("%.2g times the reported errors (sqrt(chi2/dof); chi2/dof = %.3g for %.0f dof, p = %.2g;", s.error_factor,
                    s.chi2_per_dof, s.dof, s.p_value) +
                fmt(" the 95%% limit is %.3g)", s.chi2_per_dof_95);
  return s;
}

nlohmann::json aggregate_replicas(const std::vector<nlohmann::json>& summaries, const std::vector<std::uint64_t>& seeds) {
  nlohmann::json q = nlohmann::json::object();
  for (const Quantity& quantity : kQuantities) {
    std::vector<ReplicaValue> values;
    nlohmann::json each = nlohmann::json::array();
    for (std::size_t k = 0; k < summaries.size(); ++k) {
      const ReplicaValue v = quantity.read(summaries[k]);
      values.push_back(v);
      nlohmann::json e = {{"replica", k}, {"seed", k < seeds.size() ? nlohmann::json(seeds[k]) : nlohmann::json(nullptr)},
                          {"value", num(v.value)}, {"err", num(v.has_error() ? v.error : kNaN)}};
      if (!v.resolved()) e["unresolved_reason"] = v.reason;
      each.push_back(e);
    }
    const ReplicaStats s = replica_stats(values);
    nlohmann::json j = {{"source", quantity.source},
                        {"n_resolved", s.n},
                        {"n_replicas", summaries.size()},
                        {"mean", num(s.mean)},
                        {"spread", num(s.spread)},
                        {"sem", num(s.sem)},
                        {"mean_reported_err", num(s.mean_reported_error)},
                        {"values", each}};
    if (s.chi2_valid) {
      j["weighted_mean"] = s.weighted_mean;
      j["chi2"] = s.chi2;
      j["dof"] = s.dof;
      j["chi2_per_dof"] = s.chi2_per_dof;
      j["p_value"] = s.p_value;
      j["chi2_per_dof_95"] = s.chi2_per_dof_95;
      j["errors_cover_scatter"] = s.errors_cover;
      j["error_factor"] = s.error_factor;
    } else {
      j["chi2"] = nullptr;
      j["chi2_reason"] = s.chi2_reason;
      j["errors_cover_scatter"] = nullptr;
    }
    j["verdict"] = s.verdict;
    q[quantity.name] = j;
  }
  return {{"statistic",
           "chi2 = sum_k ((x_k - xw) / err_k)^2 about the inverse-variance weighted mean xw of the resolved replica "
           "values, with each replica's own reported error err_k; dof = n - 1. The errors cover the scatter when "
           "P(chi2(dof) >= chi2) >= 0.05 (chi2/dof consistent with 1 at the 95% level); otherwise error_factor = "
           "sqrt(chi2/dof) says how much larger the replica scatter is than the single-run error. spread is the "
           "sample standard deviation (n - 1), sem = spread / sqrt(n)."},
          {"quantities", q}};
}

void print_replica_table(const nlohmann::json& agg, std::size_t n_summaries) {
  for (const Quantity& quantity : kQuantities) {
    const nlohmann::json& q = agg["quantities"][quantity.name];
    auto d = [&](const char* key) { return q[key].is_number() ? q[key].get<double>() : kNaN; };
    if (q["n_resolved"].get<int>() == 0) {
      std::printf("  %-21s unresolved in every replica\n", quantity.label);
      continue;
    }
    std::printf("  %-21s mean %.4g %s, spread %.2g, sem %.2g, mean reported error %.2g (%d of %zu resolved)\n      %s\n",
                quantity.label, d("mean"), quantity.unit, d("spread"), d("sem"), d("mean_reported_err"),
                q["n_resolved"].get<int>(), n_summaries, q["verdict"].get<std::string>().c_str());
  }
}

int replicas_command(const GlobalOptions& g, const RunOptions& o) {
  if (!o.resume.empty()) throw std::runtime_error("--replicas cannot be combined with --resume (resume each replica's run.h5)");
  if (o.replicas < 2) throw std::runtime_error("--replicas needs N >= 2");
  const Scene scene = load_scene(o.scene, o.sets);  // refuses bad input before anything runs
  const std::uint64_t seed0 = scene.sim.seed;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + o.out + ": " + ec.message());
  const int n = o.replicas;
  auto say = [&](const std::string& line) {
    if (g.quiet) return;
    std::fflush(stdout);  // the runs' own summaries go to stdout: keep the order on a shared terminal
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
  };

  std::vector<nlohmann::json> summaries;
  std::vector<std::uint64_t> seeds;
  nlohmann::json runs = nlohmann::json::array();
  bool interrupted = false, failed = false;
  const auto wall0 = std::chrono::steady_clock::now();
  auto write_aggregate = [&](const std::string& status) {
    nlohmann::json j = aggregate_replicas(summaries, seeds);
    j["scene"] = scene.name;
    j["status"] = status;
    j["replicas_requested"] = n;
    j["replicas_completed"] = summaries.size();
    j["base_seed"] = seed0;
    j["perturbation"] =
        "replica k runs with protocol.seed = base_seed + k (k = 0 is the plain run): the seed draws the initial "
        "positions (the lattice's jitter of +-0.01 d in x and y and the random depth z, or the random start's "
        "positions and velocities), so each replica settles a packing of its own";
    j["runs"] = runs;
    j["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    write_text_atomically(o.out + "/replicas.json", j.dump(2) + "\n");
  };

  // Ctrl-C anywhere in the loop (a settle included) asks the current replica to stop; none starts after it.
  pipeline::install_stop_handlers();
  for (int k = 0; k < n; ++k) {
    if (pipeline::stop_requested()) {
      interrupted = true;
      break;
    }
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(k);
    RunOptions rk = o;
    rk.replicas = 1;
    rk.out = o.out + "/replica_" + std::to_string(k);
    rk.no_render = o.no_render || (k > 0 && !o.render_replicas);
    rk.sets.push_back("protocol.seed=" + std::to_string(seed));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::string eta = k == 0 ? "" : ", overall ETA " + format_duration(elapsed / k * (n - k));
    say("replicas: replica " + std::to_string(k + 1) + "/" + std::to_string(n) + " (seed " + std::to_string(seed) +
        ") -> " + rk.out + "/" + eta);
    const auto t0 = std::chrono::steady_clock::now();
    int rc = 0;
    std::string error;
    try {
      rc = run_command(g, rk);
    } catch (const std::exception& e) {
      rc = 2;
      error = e.what();
      say(std::string("replicas: replica ") + std::to_string(k) + " failed: " + e.what());
    }
    pipeline::install_stop_handlers();  // the run restored the default actions at its end
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json run = {{"replica", k}, {"seed", seed}, {"dir", "replica_" + std::to_string(k)}, {"exit_code", rc},
                          {"wall_time_s", wall}};
    if (!error.empty()) run["error"] = error;
    const std::string summary_path = rk.out + "/summary.json";
    if (rc == 0 && std::filesystem::exists(summary_path)) {
      std::ifstream f(summary_path);
      nlohmann::json s = nlohmann::json::parse(f);
      run["status"] = s.value("status", "completed");
      run["state_hash"] = s.value("state_hash", "");
      run["settled_from_cache"] = s["settle"].value("from_cache", false);
      summaries.push_back(std::move(s));
      seeds.push_back(seed);
    } else {
      // An interrupted or failed replica is listed but not counted: its numbers cover a shorter drain.
      run["status"] = (rc == 130 || rc == 143) ? "interrupted" : "failed";
      if (rc != 130) failed = true;
    }
    runs.push_back(run);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (rc == 130 || rc == 143 || pipeline::stop_requested()) {
      interrupted = true;
      say("replicas: stopped by request after replica " + std::to_string(k) + "; " + std::to_string(summaries.size()) +
          " complete");
      break;
    }
    say("replicas: replica " + std::to_string(k + 1) + "/" + std::to_string(n) + " done in " + format_duration(wall) +
        (k + 1 < n ? "; overall ETA " + format_duration(total / (k + 1) * (n - k - 1)) : ""));
    write_aggregate("running");
  }
  pipeline::uninstall_stop_handlers();
  const std::string status = interrupted ? "interrupted" : (failed ? "failed" : "completed");
  write_aggregate(status);

  if (!g.quiet) {
    const nlohmann::json agg = aggregate_replicas(summaries, seeds);
    std::printf("silo run --replicas %d: %s -> %s/replicas.json (%zu of %d replicas %s)\n", n, scene.name.c_str(),
                o.out.c_str(), summaries.size(), n, status.c_str());
    print_replica_table(agg, summaries.size());
  }
  if (interrupted) return exit_code_for_stop(pipeline::stop_signal());
  return failed ? 3 : 0;
}

}  // namespace silo::app
