// The sweep's fits, claims and figures (app/sweep/sweep_fits.h, sweep_figures.h) on synthetic tables
// whose laws are known: c = 0.5 c0 (v_G/c0)^0.2, f ∝ Γ^-0.5, W = C sqrt(G) (D − k d)^1.5. No engine runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/sweep/sweep_figures.h"
#include "app/sweep/sweep_fits.h"

using namespace silo::app;
namespace fs = std::filesystem;

namespace {

// A table of G × E × D points, 2 replicas each, with the laws above (±1 % between the replicas) and
// each point's own errors at 2 %.
nlohmann::json synthetic_table(double c_factor_at_high_gamma = 1.0) {
  nlohmann::json t;
  t["sweep"] = {{"name", "synthetic"}, {"file", "synthetic.toml"}, {"replicas", 2}};
  t["status"] = "completed";
  t["rows"] = nlohmann::json::array();
  t["points"] = nlohmann::json::array();
  int index = 0;
  const double g_values[] = {0.5, 1, 2, 5}, e_values[] = {1e4, 1e5, 1e6, 1e7}, d_values[] = {6, 12};
  const double top_gamma = 5 * 9.8 / 1e4;
  for (double G : g_values)
    for (double E : e_values)
      for (double D : d_values) {
        const double gamma = G * 9.8 / E, c0 = std::sqrt(E), vg = std::sqrt(2 * 9.8 * G);
        double c = 0.5 * c0 * std::pow(vg / c0, 0.2);
        if (std::abs(gamma - top_gamma) < 1e-12) c *= c_factor_at_high_gamma;
        const double f = 3e-3 * std::pow(gamma, -0.5), w = 0.6 * std::sqrt(G * 9.8) * std::pow(D - 1.0, 1.5);
        const std::string label = "G=" + std::to_string(G) + "_E=" + std::to_string(E) + "_D=" + std::to_string(D);
        nlohmann::json means = {{"replicas", 2}};
        auto put = [&](const char* col, double v, double spread) { means[col] = {{"n", 2}, {"mean", v}, {"spread", spread}}; };
        put("wave_speed_m_per_s", c, 0.01 * c);
        put("wave_speed_err_m_per_s", 0.02 * c, 0);
        put("wave_frequency_hz", f, 0.01 * f);
        put("wave_frequency_err_hz", 0.02 * f, 0);
        put("discharge_rate_per_s", w, 0.01 * w);
        put("discharge_rate_err_per_s", 0.02 * w, 0);
        put("gamma", gamma, 0);
        put("c0_m_per_s", c0, 0);
        put("grain_speed_m_per_s", vg, 0);
        put("bulk_volume_fraction", 0.55 + 0.01 * std::log10(1e7 / E), 0);
        put("coordination_number", 4.5, 0);
        put("max_overlap_ratio", 0.1, 0);
        put("inertial_number_bulk", 5e-4, 0);
        t["points"].push_back({{"point", index}, {"label", label}, {"means", means}});
        for (int k = 0; k < 2; ++k)
          t["rows"].push_back({{"point", index}, {"label", label}, {"replica", k}, {"gravity_g", G}, {"youngs_modulus_pa", E},
                               {"outlet_width_m", D}, {"diameter_m", 1.0}, {"warnings", 0}});
        ++index;
      }
  return t;
}

const SweepClaim& claim_of(const SweepFits& f, const std::string& start) {
  for (const auto& c : f.claims)
    if (c.claim.rfind(start, 0) == 0) return c;
  throw std::runtime_error("no claim " + start);
}

}  // namespace

TEST(SweepFits, RecoverTheLawsThatMadeTheTable) {
  const SweepFits f = fit_sweep(synthetic_table());
  ASSERT_EQ(f.points.size(), 32u);
  ASSERT_TRUE(f.c_over_c0_vs_vg_over_c0.valid) << f.c_over_c0_vs_vg_over_c0.reason;
  EXPECT_NEAR(f.c_over_c0_vs_vg_over_c0.exponent, 0.2, 1e-6);
  ASSERT_TRUE(f.f_vs_gamma.valid);
  EXPECT_NEAR(f.f_vs_gamma.exponent, -0.5, 1e-6);
  // c = 0.5 c0^0.8 v_G^0.2 ∝ E^0.4 G^0.1: against Γ = G/E over this grid a clean −0.4 only if G is
  // fixed; the fit over all points lies between −0.4 and 0 and is not the paper's −1.
  ASSERT_TRUE(f.c_vs_gamma.valid);
  EXPECT_LT(f.c_vs_gamma.exponent, 0.0);
  EXPECT_GT(f.c_vs_gamma.exponent, -0.45);
  ASSERT_TRUE(f.discharge_vs_g.valid);
  EXPECT_NEAR(f.discharge_vs_g.exponent, 0.5, 1e-3);
  ASSERT_TRUE(f.beverloo.valid) << f.beverloo.reason;
  EXPECT_NEAR(f.beverloo.k, 1.0, 0.05);
  EXPECT_NEAR(f.beverloo.c, 0.6, 0.02);
  // The claims that the laws make true, and false.
  EXPECT_EQ(claim_of(f, "c/c0 against v_G/c0").verdict, "agrees");
  EXPECT_EQ(claim_of(f, "c < c0").verdict, "agrees");
  EXPECT_EQ(claim_of(f, "softer systems").verdict, "agrees");
  EXPECT_EQ(claim_of(f, "no dependence on the outlet").verdict, "agrees");
  EXPECT_EQ(claim_of(f, "f against Γ").verdict, "differs");  // −0.5, not −1
  EXPECT_EQ(claim_of(f, "discharge W").verdict, "agrees");
  EXPECT_EQ(claim_of(f, "inertial number").verdict, "agrees");
  EXPECT_EQ(claim_of(f, "the two largest-Γ").verdict, "differs");  // they follow the law
}

TEST(SweepFits, TheLargestGammaDeviationIsFound) {
  // The two points at the largest Γ (G = 5, E = 1e4, both D) 30 % slow: they deviate downward.
  const SweepFits f = fit_sweep(synthetic_table(0.7));
  const SweepClaim& c = claim_of(f, "the two largest-Γ");
  EXPECT_EQ(c.verdict, "agrees") << c.measured;
  EXPECT_NE(c.measured.find("-30 %"), std::string::npos) << c.measured;
}

// A point run once carries at least the replicas' relative spread pooled over the replicated points: a
// single run's own error (2 % here) covers one flow history, not the scatter between packings (10 %).
TEST(SweepFits, APointRunOnceCarriesThePooledReplicaSpread) {
  nlohmann::json t = synthetic_table();
  for (std::size_t k = 0; k < t["points"].size(); ++k) {
    nlohmann::json& c = t["points"][k]["means"]["wave_speed_m_per_s"];
    if (k % 4 == 0) {
      c["n"] = 1;
      c["spread"] = nullptr;
    } else {
      c["spread"] = 0.1 * c["mean"].get<double>();
    }
  }
  const SweepFits f = fit_sweep(t);
  EXPECT_NEAR(f.pooled_c, 0.1, 1e-9);
  EXPECT_EQ(f.pooled_c_points, 24);
  EXPECT_NEAR(f.points[0].c_err, 0.1 * f.points[0].c, 1e-9 * f.points[0].c);  // not its own 2 %
  EXPECT_NEAR(f.points[1].c_err, 0.1 * f.points[1].c, 1e-9 * f.points[1].c);  // its replicas' spread
  EXPECT_NEAR(f.pooled_f, 0.01, 1e-9);  // the frequency's replicas spread 1 %
}

TEST(SweepFigures, SevenFiguresAndAReportThatNamesThem) {
  const fs::path dir = fs::temp_directory_path() / "silo-sweep-figures-test";
  fs::remove_all(dir);
  const SweepFigureFiles out = write_sweep_figures(synthetic_table(), dir);
  EXPECT_EQ(out.figures.size(), 7u);
  for (const std::string& s : out.skipped) ADD_FAILURE() << s;
  for (const std::string& p : out.figures) EXPECT_GT(fs::file_size(p), 10000u) << p;
  std::ifstream md(out.report);
  std::stringstream text;
  text << md.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("| c/c0 against v_G/c0 has a slope near 1/5"), std::string::npos);
  EXPECT_NE(s.find("**agrees**"), std::string::npos);
  EXPECT_NE(s.find("![c_vs_gamma](figures/c_vs_gamma.png)"), std::string::npos);
  fs::remove_all(dir);
}

// Softer systems have less frequent waves: a pair whose f falls by less than 2 combined errors (1 % each
// here: the replicas' spread) is within its errors and the claim holds; one that falls by 20 % is against
// it. The pair: G = 1, D = 6 at E = 1e6 and 1e7 (points 12 and 14), f made 2 % and then 20 % lower at 1e7.
TEST(SweepFits, AFrequencyLowerWithinItsErrorsDoesNotTurnTheSofterClaim) {
  for (const double ratio : {0.98, 0.8}) {
    nlohmann::json t = synthetic_table();
    const double f12 = t["points"][12]["means"]["wave_frequency_hz"]["mean"].get<double>();
    t["points"][14]["means"]["wave_frequency_hz"] = {{"n", 2}, {"mean", ratio * f12}, {"spread", 0.01 * ratio * f12}};
    t["points"][14]["means"]["wave_frequency_err_hz"] = {{"n", 2}, {"mean", 0.02 * ratio * f12}, {"spread", 0}};
    const SweepClaim& c = claim_of(fit_sweep(t), "softer systems");
    if (ratio > 0.9) {
      EXPECT_EQ(c.verdict, "agrees") << c.measured;
      EXPECT_NE(c.measured.find("(1 lower within 2 combined errors)"), std::string::npos) << c.measured;
    } else {
      EXPECT_EQ(c.verdict, "differs") << c.measured;
      EXPECT_NE(c.measured.find("lower in 0 (c) and 1 (f)"), std::string::npos) << c.measured;
    }
  }
}

// Runs made before ranges were rounded ran at E = 99999.99999999999 (1e4 * 1000^(1/3)): the fits group
// them with E = 1e5 (one series in the figures, one group in the claims), not as an E of their own.
TEST(SweepFits, ARunAtAnUnroundedRangeValueJoinsItsRoundedGroup) {
  nlohmann::json t = synthetic_table();
  for (auto& row : t["rows"])
    if (row["youngs_modulus_pa"] == 1e5 && row["gravity_g"] == 1.0) row["youngs_modulus_pa"] = 1e4 * std::cbrt(1000.0) * (1 - 1e-16);
  ASSERT_NE(t["rows"][20]["youngs_modulus_pa"].get<double>(), 1e5);  // G = 1, E = "1e5", D = 6
  const SweepFits f = fit_sweep(t), plain = fit_sweep(synthetic_table());
  std::set<double> e_values;
  for (const auto& p : f.points) e_values.insert(p.youngs_modulus_pa);
  EXPECT_EQ(e_values, (std::set<double>{1e4, 1e5, 1e6, 1e7}));
  EXPECT_EQ(claim_of(f, "softer systems").measured, claim_of(plain, "softer systems").measured);
}
