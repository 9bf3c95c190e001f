#include "app/sweep/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "app/output_dir.h"
#include "render/chart_png.h"

namespace silo::app {

namespace {

namespace fs = std::filesystem;
using render::ChartSeries;
using render::ChartSpec;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Distinguishable colours for series (one per E, G or D value).
render::Rgb8 palette(std::size_t i) {
  static const render::Rgb8 c[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189},
                                   {255, 127, 14}, {23, 190, 207}, {140, 86, 75}, {227, 119, 194}};
  return c[i % (sizeof c / sizeof c[0])];
}


// A fitted power law drawn as a line over [x0, x1] (32 points in log x).
ChartSeries law_line(const std::string& label, render::Rgb8 color, double x0, double x1, double prefactor, double exponent, bool dashed) {
  ChartSeries s;
  s.label = label;
  s.color = color;
  s.markers = false;
  s.line = true;
  s.dashed = dashed;
  for (int i = 0; i <= 32; ++i) {
    const double x = x0 * std::pow(x1 / x0, i / 32.0);
    s.x.push_back(x);
    s.y.push_back(prefactor * std::pow(x, exponent));
  }
  return s;
}

// The x range of the positive finite values.
std::pair<double, double> positive_range(const std::vector<double>& x) {
  double lo = 1e300, hi = -1e300;
  for (double v : x)
    if (v > 0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  return {lo, hi};
}

// Points grouped by one scene value (E, G or D), one series each, sorted by x.
template <class Key, class X, class Y, class E>
std::vector<ChartSeries> grouped(const std::vector<SweepPointValues>& P, Key key, const std::string& name, const std::string& unit,
                                 X xof, Y yof, E eof) {
  std::map<double, std::vector<const SweepPointValues*>> g;
  for (const auto& p : P) g[key(p)].push_back(&p);
  std::vector<ChartSeries> out;
  std::size_t i = 0;
  for (auto& [k, pts] : g) {
    std::sort(pts.begin(), pts.end(), [&](auto* a, auto* b) { return xof(*a) < xof(*b); });
    ChartSeries s;
    s.label = name + " = " + fmt(k) + unit;
    s.color = palette(i++);
    s.line = true;
    for (const auto* p : pts) s.x.push_back(xof(*p)), s.y.push_back(yof(*p)), s.y_err.push_back(eof(*p));
    out.push_back(s);
  }
  return out;
}

// The points averaged over the scene value a figure does not show: per cell of equal key(p) the
// mean of p.*value over the points that resolved it (p.*n > 0), with the error sqrt(Σ σ²) / n.
template <class Key>
std::vector<SweepPointValues> cell_means(const std::vector<SweepPointValues>& P, Key key, double SweepPointValues::*value,
                                         double SweepPointValues::*err, int SweepPointValues::*n) {
  std::map<std::pair<double, double>, std::vector<const SweepPointValues*>> cell;
  for (const auto& p : P)
    if (p.*n > 0) cell[key(p)].push_back(&p);
  std::vector<SweepPointValues> merged;
  for (const auto& [k, v] : cell) {
    SweepPointValues m = *v.front();
    double sum = 0, var = 0;
    for (const auto* p : v) sum += p->*value, var += p->*err * p->*err;
    m.*value = sum / v.size();
    m.*err = std::sqrt(var) / v.size();
    merged.push_back(m);
  }
  return merged;
}

}  // namespace

SweepFigureFiles write_sweep_figures(const nlohmann::json& table, const fs::path& dir) {
  SweepFigureFiles out;
  const SweepFits fits = fit_sweep(table);
  const auto& P = fits.points;
  const fs::path fig_dir = dir / "figures";
  fs::create_directories(fig_dir);
  auto draw = [&](const std::string& name, const ChartSpec& spec) {
    std::string err;
    const fs::path p = fig_dir / (name + ".png");
    if (render::write_chart_png(p.string(), spec, &err)) out.figures.push_back(p.string());
    else out.skipped.push_back(name + ": " + err);
  };
  auto c_of = [](const SweepPointValues& p) { return p.c_n > 0 ? p.c : kNaN; };
  auto f_of = [](const SweepPointValues& p) { return p.f_n > 0 ? p.f : kNaN; };
  auto by_e = [](const SweepPointValues& p) { return p.youngs_modulus_pa; };

  // 1. The phase space: E against G, with lines of equal Γ = ρ G d / E (E = ρ d G / Γ).
  {
    ChartSpec c;
    c.title = "phase space: the sweep's points and lines of equal Gamma";
    c.x_label = "G (g)";
    c.y_label = "E (Pa)";
    c.log_x = c.log_y = true;
    ChartSeries pts;
    pts.label = "points";
    pts.color = palette(0);
    std::set<double> gammas;
    for (const auto& p : P) {
      pts.x.push_back(p.gravity_g), pts.y.push_back(p.youngs_modulus_pa);
      if (p.gamma > 0) gammas.insert(std::stod(fmt(p.gamma, 2)));
    }
    c.series.push_back(pts);
    const auto [g0, g1] = positive_range(pts.x);
    std::size_t k = 0;
    // At most 8 iso-Γ lines, spread over the range.
    std::vector<double> gl(gammas.begin(), gammas.end());
    const std::size_t step = std::max<std::size_t>(1, gl.size() / 8);
    for (std::size_t i = 0; i < gl.size(); i += step) {
      // E = G[g] · 9.8 · ρ d / Γ; with the points' own ρ d (Γ E / (G · 9.8) of any point) = 1 in the paper.
      double rho_d = 1;
      for (const auto& p : P)
        if (p.gamma > 0 && p.gravity_g > 0) { rho_d = p.gamma * p.youngs_modulus_pa / (p.gravity_g * 9.8); break; }
      ChartSeries line = law_line(k < 3 ? "Gamma = " + fmt(gl[i], 2) : "", {150, 150, 150}, g0 / 1.5, g1 * 1.5, 9.8 * rho_d / gl[i], 1.0, true);
      line.line_width = 1.0f;
      c.series.push_back(line);
      ++k;
    }
    draw("phase_space", c);
  }
  // 2–3. c and f against Γ with their power laws.
  auto against_gamma = [&](const std::string& name, const std::string& ylabel, auto yof, auto eof, const analysis::PowerLawFit& fit) {
    ChartSpec c;
    c.title = ylabel + " against Gamma";
    c.x_label = "Gamma = rho G d / E";
    c.y_label = ylabel;
    c.log_x = c.log_y = true;
    c.series = grouped(P, by_e, "E", " Pa", [](const SweepPointValues& p) { return p.gamma; }, yof, eof);
    for (auto& s : c.series) s.line = false;
    std::vector<double> gx;
    for (const auto& p : P) gx.push_back(p.gamma);
    const auto [x0, x1] = positive_range(gx);
    if (fit.valid)
      c.series.push_back(law_line("fit: exponent " + fmt(fit.exponent) + " +- " + fmt(fit.exponent_err, 2), {0, 0, 0}, x0, x1, fit.prefactor, fit.exponent, false));
    draw(name, c);
  };
  against_gamma("c_vs_gamma", "c (m/s)", c_of, [](const SweepPointValues& p) { return p.c_err; }, fits.c_vs_gamma);
  against_gamma("f_vs_gamma", "f (Hz)", f_of, [](const SweepPointValues& p) { return p.f_err; }, fits.f_vs_gamma);
  // 4. c against G, one series per E.
  {
    ChartSpec c;
    c.title = "wave speed against gravity";
    c.x_label = "G (g)";
    c.y_label = "c (m/s)";
    c.log_x = c.log_y = true;
    // Per (E, G) the mean over D (the waves do not depend on D).
    const std::vector<SweepPointValues> merged = cell_means(
        P, [](const SweepPointValues& p) { return std::pair{p.youngs_modulus_pa, p.gravity_g}; }, &SweepPointValues::c,
        &SweepPointValues::c_err, &SweepPointValues::c_n);
    c.series = grouped(merged, by_e, "E", " Pa", [](const SweepPointValues& p) { return p.gravity_g; }, c_of,
                       [](const SweepPointValues& p) { return p.c_err; });
    draw("c_vs_G", c);
  }
  // 5. c/c0 against v_G/c0 with the fit and the 1/5 and 1/6 laws through the data's centre.
  {
    ChartSpec c;
    c.title = "c/c0 against v_G/c0";
    c.x_label = "v_G / c0";
    c.y_label = "c / c0";
    c.log_x = c.log_y = true;
    c.series = grouped(P, by_e, "E", " Pa", [](const SweepPointValues& p) { return p.grain_speed_m_per_s / p.c0_m_per_s; },
                       [](const SweepPointValues& p) { return p.c_n > 0 ? p.c / p.c0_m_per_s : kNaN; },
                       [](const SweepPointValues& p) { return p.c_err / p.c0_m_per_s; });
    for (auto& s : c.series) s.line = false;
    const auto& fit = fits.c_over_c0_vs_vg_over_c0;
    std::vector<double> xs;
    double lx = 0, ly = 0;
    int n = 0;
    for (const auto& p : P) {
      const double x = p.grain_speed_m_per_s / p.c0_m_per_s;
      xs.push_back(x);
      if (p.c_n > 0 && x > 0) lx += std::log(x), ly += std::log(p.c / p.c0_m_per_s), ++n;
    }
    const auto [x0, x1] = positive_range(xs);
    if (fit.valid) c.series.push_back(law_line("fit: exponent " + fmt(fit.exponent) + " +- " + fmt(fit.exponent_err, 2), {0, 0, 0}, x0, x1, fit.prefactor, fit.exponent, false));
    if (n > 0) {
      const double cx = lx / n, cy = ly / n;
      c.series.push_back(law_line("1/5 (Hertzian shock)", {200, 60, 60}, x0, x1, std::exp(cy - 0.2 * cx), 0.2, true));
      c.series.push_back(law_line("1/6 (linear)", {60, 60, 200}, x0, x1, std::exp(cy - cx / 6.0), 1.0 / 6.0, true));
    }
    draw("c_over_c0_vs_vG_over_c0", c);
  }
  // 6. The discharge against D per G, with the Beverloo fit W = C sqrt(G) (D − k d)^{3/2}.
  {
    ChartSpec c;
    c.title = "discharge against the outlet width";
    c.x_label = "D (m)";
    c.y_label = "W (particles/s)";
    // Per (G, D) the mean over E.
    const std::vector<SweepPointValues> merged = cell_means(
        P, [](const SweepPointValues& p) { return std::pair{p.gravity_g, p.outlet_width_m}; }, &SweepPointValues::w,
        &SweepPointValues::w_err, &SweepPointValues::w_n);
    auto by_g = [](const SweepPointValues& p) { return p.gravity_g; };
    c.series = grouped(merged, by_g, "G", " g", [](const SweepPointValues& p) { return p.outlet_width_m; },
                       [](const SweepPointValues& p) { return p.w; }, [](const SweepPointValues& p) { return p.w_err; });
    for (auto& s : c.series) s.line = false;
    if (fits.beverloo.valid) {
      std::size_t i = 0;
      std::set<double> gs;
      double d0 = 1e300, d1 = -1e300, dd = 1;
      for (const auto& p : merged) gs.insert(p.gravity_g), d0 = std::min(d0, p.outlet_width_m), d1 = std::max(d1, p.outlet_width_m), dd = p.diameter_m;
      for (double g : gs) {
        ChartSeries s;
        s.label = i == 0 ? "Beverloo: k = " + fmt(fits.beverloo.k) + " +- " + fmt(fits.beverloo.k_err, 2) : "";
        s.color = palette(i++);
        s.markers = false;
        s.line = true;
        s.dashed = true;
        for (int j = 0; j <= 32; ++j) {
          const double d = d0 + (d1 - d0) * j / 32.0;
          s.x.push_back(d);
          s.y.push_back(fits.beverloo.predict(g * 9.8, d, dd));
        }
        c.series.push_back(s);
      }
    }
    draw("discharge_vs_D", c);
  }
  // 7. The discharge against G per D (log–log), with the fit at the most common D and √G.
  {
    ChartSpec c;
    c.title = "discharge against gravity";
    c.x_label = "G (g)";
    c.y_label = "W (particles/s)";
    c.log_x = c.log_y = true;
    // Per (D, G) the mean over E.
    const std::vector<SweepPointValues> merged = cell_means(
        P, [](const SweepPointValues& p) { return std::pair{p.outlet_width_m, p.gravity_g}; }, &SweepPointValues::w,
        &SweepPointValues::w_err, &SweepPointValues::w_n);
    auto by_d = [](const SweepPointValues& p) { return p.outlet_width_m; };
    c.series = grouped(merged, by_d, "D", " m", [](const SweepPointValues& p) { return p.gravity_g; },
                       [](const SweepPointValues& p) { return p.w; }, [](const SweepPointValues& p) { return p.w_err; });
    const auto& fit = fits.discharge_vs_g;
    std::vector<double> gx;
    for (const auto& p : P) gx.push_back(p.gravity_g);
    const auto [x0, x1] = positive_range(gx);
    if (fit.valid) {
      c.series.push_back(law_line("fit: exponent " + fmt(fit.exponent) + " +- " + fmt(fit.exponent_err, 2), {0, 0, 0}, x0, x1, fit.prefactor, fit.exponent, false));
      c.series.push_back(law_line("sqrt(G)", {120, 120, 120}, x0, x1, fit.prefactor * std::pow(std::sqrt(x0 * x1), fit.exponent - 0.5), 0.5, true));
    }
    draw("discharge_vs_G", c);
  }
  out.report = (dir / "sweep.md").string();
  write_text_atomically(out.report, sweep_report_markdown(table, fits, out.figures));
  return out;
}

std::string sweep_report_markdown(const nlohmann::json& table, const SweepFits& fits, const std::vector<std::string>& figures) {
  std::ostringstream o;
  const nlohmann::json sw = table.value("sweep", nlohmann::json::object());
  o << "# Sweep " << sw.value("name", std::string("?")) << ": the paper's claims\n\n";
  o << "From `" << sw.value("file", std::string("?")) << "`: " << fits.points.size() << " points x " << sw.value("replicas", 0)
    << " replicas, status `" << table.value("status", std::string("?")) << "`, silo " << table.value("silo_version", std::string("?"))
    << " (" << table.value("silo_commit", std::string("?")) << "). Each point's value is the mean over the replicas that resolved it; "
       "its error is their spread (sample standard deviation) with two or more, else the single run's own error, and at "
       "least the replicas' relative spread pooled over the replicated points: a single run's error covers one flow "
       "history, and two or three replicas' spread is itself uncertain (c "
    << (fits.pooled_c_points ? fmt(100 * fits.pooled_c, 2) + " % over " + std::to_string(fits.pooled_c_points) + " points" : std::string("not pooled"))
    << ", f " << (fits.pooled_f_points ? fmt(100 * fits.pooled_f, 2) + " % over " + std::to_string(fits.pooled_f_points) + " points" : std::string("not pooled"))
    << ", discharge " << (fits.pooled_w_points ? fmt(100 * fits.pooled_w, 2) + " % over " + std::to_string(fits.pooled_w_points) + " points" : std::string("not pooled"))
    << ").\n\n";
  o << "## The claims\n\n| the paper | silo | measured |\n|---|---|---|\n";
  for (const auto& c : fits.claims) o << "| " << c.claim << " | **" << c.verdict << "** | " << c.measured << " |\n";
  auto fit_line = [&](const char* what, const analysis::PowerLawFit& f) {
    o << "- " << what << ": ";
    if (f.valid) o << "exponent " << fmt(f.exponent) << " ± " << fmt(f.exponent_err, 2) << ", prefactor " << fmt(f.prefactor) << " (" << f.n
                   << " points, χ²/dof " << fmt(f.chi2_reduced, 2) << ")\n";
    else o << "no fit (" << f.reason << ")\n";
  };
  o << "\n## Fits\n\n";
  fit_line("c against Γ", fits.c_vs_gamma);
  fit_line("f against Γ", fits.f_vs_gamma);
  fit_line("c/c0 against v_G/c0", fits.c_over_c0_vs_vg_over_c0);
  fit_line("discharge against G (most common D)", fits.discharge_vs_g);
  o << "- Beverloo W = C sqrt(G) (D − k d)^{3/2}: ";
  if (fits.beverloo.valid) o << "C = " << fmt(fits.beverloo.c) << " ± " << fmt(fits.beverloo.c_err, 2) << ", k = " << fmt(fits.beverloo.k) << " ± "
                             << fmt(fits.beverloo.k_err, 2) << " (" << fits.beverloo.n << " points)\n";
  else o << "no fit (" << (fits.beverloo.reason.empty() ? "fewer than 3 points" : fits.beverloo.reason) << ")\n";
  o << "\n## Points\n\n| point | G (g) | E (Pa) | D (m) | Γ | c (m/s) | c/c0 | f (Hz) | W (1/s) | φ | Z | max δ/R | I bulk | warnings |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto val = [](double v, double e, int n) {
    if (n == 0 || !std::isfinite(v)) return std::string("unresolved");
    return fmt(v) + (std::isfinite(e) ? " ± " + fmt(e, 2) : "") + " (" + std::to_string(n) + ")";
  };
  for (const auto& p : fits.points)
    o << "| " << p.label << " | " << fmt(p.gravity_g) << " | " << fmt(p.youngs_modulus_pa) << " | " << fmt(p.outlet_width_m) << " | " << fmt(p.gamma, 2)
      << " | " << val(p.c, p.c_err, p.c_n) << " | " << (p.c_n ? fmt(p.c / p.c0_m_per_s) : "–") << " | " << val(p.f, p.f_err, p.f_n) << " | "
      << val(p.w, p.w_err, p.w_n) << " | " << fmt(p.phi) << " | " << fmt(p.z) << " | " << fmt(p.max_overlap, 2) << " | " << fmt(p.inertial_bulk, 2)
      << " | " << p.warnings << " |\n";
  o << "\n## Figures\n\n";
  for (const std::string& f : figures) {
    const std::string name = fs::path(f).filename().string();
    o << "![" << fs::path(f).stem().string() << "](figures/" << name << ")\n";
  }
  return o.str();
}

}  // namespace silo::app
