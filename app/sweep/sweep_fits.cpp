#include "app/sweep/sweep_fits.h"

#include "app/sweep/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace silo::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kStandardGravity = 9.8;  // m/s² per g, as the scene's gravity.g

double num(const nlohmann::json& j, const char* key, double fallback = kNaN) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

// A point's mean of a column and its error: the replicas' spread when two or more resolved it, else
// the mean of the runs' own errors (err_column); n = replicas that resolved it.
void mean_and_error(const nlohmann::json& means, const char* column, const char* err_column, double& mean, double& err, int& n) {
  mean = err = kNaN;
  n = 0;
  if (!means.contains(column)) return;
  const nlohmann::json& m = means[column];
  n = m.value("n", 0);
  mean = num(m, "mean");
  const double spread = num(m, "spread");
  const double own = err_column && means.contains(err_column) ? num(means[err_column], "mean") : kNaN;
  err = n >= 2 && std::isfinite(spread) ? spread : own;
}


std::string pm(double v, double e) { return fmt(v) + " ± " + fmt(e, 2); }

// Least-squares power law over points with a positive x, y (and, where given, y errors).
analysis::PowerLawFit power_fit(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& e) {
  std::vector<double> xs, ys, es;
  bool all_err = true;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0)) continue;
    xs.push_back(x[i]);
    ys.push_back(y[i]);
    es.push_back(e[i]);
    all_err = all_err && e[i] > 0;
  }
  return analysis::fit_power_law(xs, ys, all_err ? std::span<const double>(es) : std::span<const double>());
}

std::string exponent_text(const analysis::PowerLawFit& f) {
  return f.valid ? pm(f.exponent, f.exponent_err) + " (" + std::to_string(f.n) + " points)" : "no fit (" + f.reason + ")";
}

// Within k standard errors of a target exponent.
bool near(const analysis::PowerLawFit& f, double target, double k = 2) {
  return f.valid && std::abs(f.exponent - target) <= k * f.exponent_err;
}

}  // namespace

std::string fmt(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::vector<SweepPointValues> sweep_point_values(const nlohmann::json& table) {
  // Scene values per point label from the first row that has them.
  std::map<std::string, const nlohmann::json*> first_row;
  std::map<std::string, int> warnings;
  static const nlohmann::json kNone = nlohmann::json::array();
  const nlohmann::json& rows = table.contains("rows") ? table["rows"] : kNone;
  const nlohmann::json& points = table.contains("points") ? table["points"] : kNone;
  for (const nlohmann::json& r : rows) {
    const std::string label = r.value("label", "");
    if (!first_row.count(label) || !(*first_row[label])["gravity_g"].is_number()) first_row[label] = &r;
    warnings[label] += r.value("warnings", 0);
  }
  std::vector<SweepPointValues> out;
  for (const nlohmann::json& p : points) {
    SweepPointValues v;
    v.label = p.value("label", "");
    const nlohmann::json& m = p.contains("means") ? p["means"] : nlohmann::json::object();
    auto mean_of = [&](const char* c) { return m.contains(c) ? num(m[c], "mean") : kNaN; };
    if (first_row.count(v.label)) {
      const nlohmann::json& r = *first_row[v.label];
      v.gravity_g = round_to_12_digits(num(r, "gravity_g"));
      v.youngs_modulus_pa = round_to_12_digits(num(r, "youngs_modulus_pa"));
      v.outlet_width_m = round_to_12_digits(num(r, "outlet_width_m"));
      v.diameter_m = num(r, "diameter_m", 1.0);
    }
    v.gamma = mean_of("gamma");
    v.c0_m_per_s = mean_of("c0_m_per_s");
    v.grain_speed_m_per_s = mean_of("grain_speed_m_per_s");
    mean_and_error(m, "wave_speed_m_per_s", "wave_speed_err_m_per_s", v.c, v.c_err, v.c_n);
    mean_and_error(m, "wave_frequency_hz", "wave_frequency_err_hz", v.f, v.f_err, v.f_n);
    mean_and_error(m, "discharge_rate_per_s", "discharge_rate_err_per_s", v.w, v.w_err, v.w_n);
    v.phi = mean_of("bulk_volume_fraction");
    v.z = mean_of("coordination_number");
    v.max_overlap = mean_of("max_overlap_ratio");
    v.inertial_bulk = mean_of("inertial_number_bulk");
    v.warnings = warnings[v.label];
    out.push_back(v);
  }
  return out;
}

namespace {
// sqrt(Σ (n_i − 1) (s_i/m_i)² / Σ (n_i − 1)) over the points whose quantity has n ≥ 2 replicas; every
// point then gets err = max(its own, pooled · mean).
void pool_and_floor(std::vector<SweepPointValues>& points, double SweepPointValues::*mean, double SweepPointValues::*err,
                    int SweepPointValues::*n, double& pooled, int& pooled_points) {
  double num = 0, den = 0;
  pooled_points = 0;
  for (const SweepPointValues& p : points)
    if (p.*n >= 2 && std::isfinite(p.*err) && std::abs(p.*mean) > 0) {
      const double rel = p.*err / std::abs(p.*mean);
      num += (p.*n - 1) * rel * rel;
      den += p.*n - 1;
      ++pooled_points;
    }
  pooled = den > 0 ? std::sqrt(num / den) : kNaN;
  if (!(den > 0)) return;
  // Every point, not only those run once: the spread of two or three replicas is itself uncertain (two
  // replicas at 171 and 168 m/s said 2 % where six packings of another point scatter by 13 %).
  for (SweepPointValues& p : points)
    if (p.*n >= 1 && std::isfinite(p.*mean)) p.*err = std::max(std::isfinite(p.*err) ? p.*err : 0.0, pooled * std::abs(p.*mean));
}
}  // namespace

SweepFits fit_sweep(const nlohmann::json& table) {
  SweepFits s;
  s.points = sweep_point_values(table);
  pool_and_floor(s.points, &SweepPointValues::c, &SweepPointValues::c_err, &SweepPointValues::c_n, s.pooled_c, s.pooled_c_points);
  pool_and_floor(s.points, &SweepPointValues::f, &SweepPointValues::f_err, &SweepPointValues::f_n, s.pooled_f, s.pooled_f_points);
  pool_and_floor(s.points, &SweepPointValues::w, &SweepPointValues::w_err, &SweepPointValues::w_n, s.pooled_w, s.pooled_w_points);
  const auto& P = s.points;
  std::vector<double> gam, c, ce, f, fe, vg_c0, c_c0, c_c0_e;
  for (const auto& p : P) {
    gam.push_back(p.gamma);
    c.push_back(p.c_n > 0 ? p.c : kNaN);
    ce.push_back(p.c_err);
    f.push_back(p.f_n > 0 ? p.f : kNaN);
    fe.push_back(p.f_err);
    vg_c0.push_back(p.grain_speed_m_per_s / p.c0_m_per_s);
    c_c0.push_back(p.c_n > 0 ? p.c / p.c0_m_per_s : kNaN);
    c_c0_e.push_back(p.c_err / p.c0_m_per_s);
  }
  s.c_vs_gamma = power_fit(gam, c, ce);
  s.f_vs_gamma = power_fit(gam, f, fe);
  s.c_over_c0_vs_vg_over_c0 = power_fit(vg_c0, c_c0, c_c0_e);

  // Discharge against G at the most common outlet width; Beverloo over all points.
  std::map<double, int> d_count;
  for (const auto& p : P) ++d_count[p.outlet_width_m];
  double d_common = 0;
  int best = 0;
  for (const auto& [d, n] : d_count)
    if (n > best) best = n, d_common = d;
  std::vector<double> gx, wy, we;
  std::vector<analysis::BeverlooRun> bev;
  for (const auto& p : P) {
    if (!(p.w_n > 0)) continue;
    bev.push_back({p.gravity_g * kStandardGravity, p.outlet_width_m, p.diameter_m, p.w, std::isfinite(p.w_err) ? p.w_err : 0.0});
    if (p.outlet_width_m != d_common) continue;
    gx.push_back(p.gravity_g);
    wy.push_back(p.w);
    we.push_back(p.w_err);
  }
  s.discharge_vs_g = power_fit(gx, wy, we);
  if (bev.size() >= 3) s.beverloo = analysis::fit_beverloo(bev);

  // ---- the paper's claims ----
  auto claim = [&](std::string what, std::string verdict, std::string measured) {
    s.claims.push_back({std::move(what), std::move(verdict), std::move(measured)});
  };
  // c ~ 100 m/s in the soft systems (the smallest E of the sweep).
  {
    double e_min = 1e300;
    for (const auto& p : P) e_min = std::min(e_min, p.youngs_modulus_pa);
    std::vector<double> soft;
    for (const auto& p : P)
      if (p.youngs_modulus_pa == e_min && p.c_n > 0) soft.push_back(p.c);
    if (soft.empty()) {
      claim("c ~ 100 m/s in the soft systems", "cannot tell", "no resolved wave speed at the smallest E");
    } else {
      const auto [lo, hi] = std::minmax_element(soft.begin(), soft.end());
      const bool order = *lo >= 30 && *hi <= 300;
      claim("c ~ 100 m/s in the soft systems", order ? "agrees" : "differs",
            "at E = " + fmt(e_min) + " Pa: c = " + fmt(*lo) + " to " + fmt(*hi) + " m/s over " + std::to_string(soft.size()) + " points");
    }
  }
  // c < c0 everywhere.
  {
    int n = 0, below = 0;
    double worst = 0;
    for (const auto& p : P)
      if (p.c_n > 0) ++n, below += p.c < p.c0_m_per_s, worst = std::max(worst, p.c / p.c0_m_per_s);
    claim("c < c0 everywhere", n == 0 ? "cannot tell" : (below == n ? "agrees" : "differs"),
          std::to_string(below) + " of " + std::to_string(n) + " resolved points below c0; largest c/c0 = " + fmt(worst));
  }
  // Softer systems give slower, less frequent waves: at fixed G and D, c and f rise with E. A pair that
  // falls by less than 2 combined errors is within its errors, not against the claim.
  {
    std::map<std::pair<double, double>, std::vector<const SweepPointValues*>> groups;
    for (const auto& p : P) groups[{p.gravity_g, p.outlet_width_m}].push_back(&p);
    int pairs_c = 0, up_c = 0, down_c = 0, pairs_f = 0, up_f = 0, down_f = 0;
    auto compare = [](double lo, double lo_err, double hi, double hi_err, int& pairs, int& up, int& down) {
      ++pairs;
      up += hi > lo;
      down += lo - hi > 2.0 * std::hypot(lo_err, hi_err);
    };
    for (auto& [key, g] : groups) {
      std::sort(g.begin(), g.end(), [](auto* a, auto* b) { return a->youngs_modulus_pa < b->youngs_modulus_pa; });
      for (std::size_t i = 1; i < g.size(); ++i) {
        const SweepPointValues &a = *g[i - 1], &b = *g[i];
        if (a.c_n > 0 && b.c_n > 0) compare(a.c, a.c_err, b.c, b.c_err, pairs_c, up_c, down_c);
        if (a.f_n > 0 && b.f_n > 0) compare(a.f, a.f_err, b.f, b.f_err, pairs_f, up_f, down_f);
      }
    }
    auto within = [](int pairs, int up, int down) {
      return pairs - up - down > 0 ? " (" + std::to_string(pairs - up - down) + " lower within 2 combined errors)" : std::string();
    };
    const std::string m = "c rises with E in " + std::to_string(up_c) + " of " + std::to_string(pairs_c) + within(pairs_c, up_c, down_c) +
                          " neighbouring pairs at fixed G and D, f in " + std::to_string(up_f) + " of " + std::to_string(pairs_f) +
                          within(pairs_f, up_f, down_f) + "; beyond their errors lower in " + std::to_string(down_c) + " (c) and " +
                          std::to_string(down_f) + " (f)";
    claim("softer systems have slower, less frequent waves", pairs_c == 0 ? "cannot tell" : (down_c == 0 && down_f == 0 ? "agrees" : "differs"), m);
  }
  // No dependence on D: at fixed G and E, the c of different D within 2 combined errors.
  {
    std::map<std::pair<double, double>, std::vector<const SweepPointValues*>> groups;
    for (const auto& p : P)
      if (p.c_n > 0 && p.c_err > 0) groups[{p.gravity_g, p.youngs_modulus_pa}].push_back(&p);
    int n_groups = 0, consistent = 0;
    double worst_z = 0, worst_rel = 0;
    for (const auto& [key, g] : groups) {
      if (g.size() < 2) continue;
      ++n_groups;
      const auto [lo, hi] = std::minmax_element(g.begin(), g.end(), [](auto* a, auto* b) { return a->c < b->c; });
      const double z = ((*hi)->c - (*lo)->c) / std::hypot((*hi)->c_err, (*lo)->c_err);
      const double rel = ((*hi)->c - (*lo)->c) / (0.5 * ((*hi)->c + (*lo)->c));
      consistent += z <= 2;
      worst_z = std::max(worst_z, z);
      worst_rel = std::max(worst_rel, rel);
    }
    claim("no dependence on the outlet width D", n_groups == 0 ? "cannot tell" : (consistent == n_groups ? "agrees" : "differs"),
          std::to_string(consistent) + " of " + std::to_string(n_groups) +
              " (G, E) groups have their c over D within 2 combined errors; the largest spread is " + fmt(100 * worst_rel, 2) +
              " % (" + fmt(worst_z, 2) + " σ)");
  }
  // c and f against Γ: the paper fits Γ^-1 (its Fig. 3a-b).
  claim("c against Γ follows a −1 power law (Fig. 3a)", s.c_vs_gamma.valid ? (near(s.c_vs_gamma, -1) ? "agrees" : "differs") : "cannot tell",
        "fitted exponent " + exponent_text(s.c_vs_gamma));
  claim("f against Γ follows a −1 power law (Fig. 3b)", s.f_vs_gamma.valid ? (near(s.f_vs_gamma, -1) ? "agrees" : "differs") : "cannot tell",
        "fitted exponent " + exponent_text(s.f_vs_gamma));
  // c/c0 against v_G/c0: 1/5 (Hertzian shock) or 1/6 (linear).
  {
    const auto& fit = s.c_over_c0_vs_vg_over_c0;
    const bool ok = near(fit, 0.2) || near(fit, 1.0 / 6.0);
    claim("c/c0 against v_G/c0 has a slope near 1/5 (shock) or 1/6 (linear) (Fig. 4b)", fit.valid ? (ok ? "agrees" : "differs") : "cannot tell",
          "fitted exponent " + exponent_text(fit) + (fit.valid ? "; " + fmt(std::abs(fit.exponent - 0.2) / fit.exponent_err, 2) + " σ from 1/5, " +
                                                                   fmt(std::abs(fit.exponent - 1.0 / 6.0) / fit.exponent_err, 2) + " σ from 1/6"
                                                             : ""));
  }
  // The largest-Γ conditions deviate (downward in the paper) from the others' c/c0 law.
  {
    std::vector<const SweepPointValues*> r;
    for (const auto& p : P)
      if (p.c_n > 0) r.push_back(&p);
    std::sort(r.begin(), r.end(), [](auto* a, auto* b) { return a->gamma > b->gamma; });
    if (r.size() < 6) {
      claim("the two largest-Γ (high G, low E) conditions deviate", "cannot tell", std::to_string(r.size()) + " resolved points (needs 6)");
    } else {
      std::vector<double> x, y, e;
      for (std::size_t i = 2; i < r.size(); ++i)
        x.push_back(r[i]->grain_speed_m_per_s / r[i]->c0_m_per_s), y.push_back(r[i]->c / r[i]->c0_m_per_s), e.push_back(r[i]->c_err / r[i]->c0_m_per_s);
      const analysis::PowerLawFit rest = power_fit(x, y, e);
      double ss = 0;
      for (std::size_t i = 0; i < x.size(); ++i) ss += std::pow(std::log(y[i] / rest(x[i])), 2);
      const double rms = std::sqrt(ss / std::max<std::size_t>(1, x.size() - 2));
      std::string m;
      int below = 0;
      for (int i = 0; i < 2; ++i) {
        const double resid = std::log((r[i]->c / r[i]->c0_m_per_s) / rest(r[i]->grain_speed_m_per_s / r[i]->c0_m_per_s));
        below += resid < -2 * rms;
        m += (i ? "; " : "") + r[i]->label + ": " + fmt(100 * (std::exp(resid) - 1), 2) + " % from the others' law";
      }
      claim("the two largest-Γ (high G, low E) conditions deviate downward", rest.valid ? (below == 2 ? "agrees" : "differs") : "cannot tell",
            m + " (the others scatter by " + fmt(100 * rms, 2) + " % rms)");
    }
  }
  // φ and Z at 1 g; I in the bulk.
  {
    double phi_lo = 1e300, phi_hi = -1e300, z_lo = 1e300, z_hi = -1e300;
    int n = 0;
    for (const auto& p : P)
      if (std::abs(p.gravity_g - 1.0) < 1e-9 && std::isfinite(p.phi))
        ++n, phi_lo = std::min(phi_lo, p.phi), phi_hi = std::max(phi_hi, p.phi), z_lo = std::min(z_lo, p.z), z_hi = std::max(z_hi, p.z);
    if (n == 0) {
      claim("φ from 0.528 (stiffest) to 0.703 (softest) at 1 g", "cannot tell", "no point at G = 1");
      claim("coordination number 4.27 to 5.45 at 1 g", "cannot tell", "no point at G = 1");
    } else {
      claim("φ from 0.528 (stiffest) to 0.703 (softest) at 1 g", phi_lo >= 0.508 && phi_hi <= 0.723 ? "agrees" : "differs",
            "φ = " + fmt(phi_lo) + " to " + fmt(phi_hi) + " over " + std::to_string(n) + " points at 1 g (the verdict: within the paper's range ± 0.02)");
      claim("coordination number 4.27 to 5.45 at 1 g", std::isfinite(z_lo) && z_lo >= 4.07 && z_hi <= 5.65 ? "agrees" : "differs",
            "Z = " + fmt(z_lo) + " to " + fmt(z_hi) + " (the verdict: within the paper's range ± 0.2)");
    }
    int ni = 0, below = 0;
    double imax = 0;
    for (const auto& p : P)
      if (std::isfinite(p.inertial_bulk)) ++ni, below += p.inertial_bulk < 1e-3, imax = std::max(imax, p.inertial_bulk);
    claim("inertial number I < 1e-3 in the bulk", ni == 0 ? "cannot tell" : (below == ni ? "agrees" : "differs"),
          std::to_string(below) + " of " + std::to_string(ni) + " points; largest bulk I = " + fmt(imax));
  }
  // Beverloo: W ∝ √G.
  claim("discharge W ∝ √G (Beverloo)", s.discharge_vs_g.valid ? (near(s.discharge_vs_g, 0.5) ? "agrees" : "differs") : "cannot tell",
        "at D = " + fmt(d_common) + " m: W ∝ G^" + exponent_text(s.discharge_vs_g));
  return s;
}

}  // namespace silo::app
