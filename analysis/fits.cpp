#include "analysis/fits.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace silo::analysis {

LineFit fit_line(std::span<const double> xs, std::span<const double> ys, std::span<const double> sig) {
  LineFit f;
  const std::size_t n = std::min(xs.size(), ys.size());
  const bool weighted = sig.size() >= n && n > 0 &&
                        std::all_of(sig.begin(), sig.begin() + n, [](double s) { return s > 0 && std::isfinite(s); });
  f.n = static_cast<int>(n);
  if (n < 3) return f;
  // Normal equations (XᵀWX) β = XᵀW y with X = [1, x].
  Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weighted ? 1.0 / (sig[i] * sig[i]) : 1.0;
    const Eigen::Vector2d xi(1.0, xs[i]);
    a += w * xi * xi.transpose();
    b += w * ys[i] * xi;
  }
  if (!(std::abs(a.determinant()) > 1e-300 * std::max(1.0, a.squaredNorm()))) return f;
  const Eigen::Matrix2d inv = a.inverse();
  const Eigen::Vector2d beta = inv * b;
  double chi2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weighted ? 1.0 / (sig[i] * sig[i]) : 1.0;
    const double r = ys[i] - beta[0] - beta[1] * xs[i];
    chi2 += w * r * r;
  }
  f.chi2_reduced = chi2 / static_cast<double>(n - 2);
  const double scale = weighted ? std::max(1.0, f.chi2_reduced) : f.chi2_reduced;
  const Eigen::Matrix2d cov = inv * scale;
  f.intercept = beta[0];
  f.slope = beta[1];
  f.intercept_err = std::sqrt(cov(0, 0));
  f.slope_err = std::sqrt(cov(1, 1));
  f.covariance = cov(0, 1);
  f.valid = true;
  return f;
}

double PowerLawFit::operator()(double x) const { return prefactor * std::pow(x, exponent); }

PowerLawFit fit_power_law(std::span<const double> xs, std::span<const double> ys, std::span<const double> sig) {
  PowerLawFit p;
  const std::size_t n = std::min(xs.size(), ys.size());
  const bool with_sig = sig.size() >= n;
  std::vector<double> lx, ly, ls;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(xs[i] > 0) || !(ys[i] > 0) || !std::isfinite(xs[i]) || !std::isfinite(ys[i])) continue;
    lx.push_back(std::log(xs[i]));
    ly.push_back(std::log(ys[i]));
    if (with_sig) ls.push_back(sig[i] / ys[i]);  // σ_ln y = σ_y / y
  }
  p.n = static_cast<int>(lx.size());
  if (lx.size() < 3) {
    p.reason = "fewer than three positive points";
    return p;
  }
  const LineFit f = fit_line(lx, ly, ls);
  if (!f.valid) {
    p.reason = "degenerate x (all equal)";
    return p;
  }
  p.valid = true;
  p.exponent = f.slope;
  p.exponent_err = f.slope_err;
  p.prefactor = std::exp(f.intercept);
  p.prefactor_err = p.prefactor * f.intercept_err;
  p.chi2_reduced = f.chi2_reduced;
  return p;
}

double BeverlooFit::predict(double g, double d_out, double d) const {
  const double x = d_out - k * d;
  return x > 0 ? c * std::sqrt(g) * std::pow(x, 1.5) : 0.0;
}

BeverlooFit fit_beverloo(std::span<const BeverlooRun> runs) {
  BeverlooFit fit;
  const std::size_t n = runs.size();
  fit.n = static_cast<int>(n);
  if (n < 3) {
    fit.reason = "needs at least three runs";
    return fit;
  }
  bool two_widths = false;
  for (const BeverlooRun& r : runs) two_widths = two_widths || std::abs(r.outlet_width_m - runs[0].outlet_width_m) > 1e-12;
  if (!two_widths) {
    fit.reason = "needs at least two outlet widths";
    return fit;
  }
  for (const BeverlooRun& r : runs)
    if (!(r.rate_per_s > 0) || !(r.gravity_m_per_s2 > 0) || !(r.diameter_m > 0)) {
      fit.reason = "rates, gravities and diameters must be positive";
      return fit;
    }
  const bool weighted = std::all_of(runs.begin(), runs.end(), [](const BeverlooRun& r) { return r.rate_err_per_s > 0; });
  // Linear start: y = (W/√G)^{2/3} = a D + b d, a = C^{2/3}, b = −a k.
  Eigen::MatrixXd x(n, 2);
  Eigen::VectorXd y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x(i, 0) = runs[i].outlet_width_m;
    x(i, 1) = runs[i].diameter_m;
    y[i] = std::pow(runs[i].rate_per_s / std::sqrt(runs[i].gravity_m_per_s2), 2.0 / 3.0);
  }
  const Eigen::Vector2d ab = x.colPivHouseholderQr().solve(y);
  if (!(ab[0] > 0)) {
    fit.reason = "rates do not grow with the outlet width";
    return fit;
  }
  double c = std::pow(ab[0], 1.5), k = -ab[1] / ab[0];
  // Gauss–Newton on r_i = (W_i − C √G_i x_i^{3/2}) / σ_i, x_i = D_i − k d_i.
  auto residuals = [&](double cc, double kk, Eigen::VectorXd& r, Eigen::MatrixXd* j) {
    r.resize(n);
    if (j) j->resize(n, 2);
    for (std::size_t i = 0; i < n; ++i) {
      const BeverlooRun& run = runs[i];
      const double s = weighted ? run.rate_err_per_s : 1.0;
      const double xi = run.outlet_width_m - kk * run.diameter_m;
      if (!(xi > 0)) return false;
      const double sg = std::sqrt(run.gravity_m_per_s2);
      r[i] = (run.rate_per_s - cc * sg * std::pow(xi, 1.5)) / s;
      if (j) {
        (*j)(i, 0) = sg * std::pow(xi, 1.5) / s;                       // ∂W/∂C
        (*j)(i, 1) = -cc * sg * 1.5 * std::sqrt(xi) * run.diameter_m / s;  // ∂W/∂k
      }
    }
    return true;
  };
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  if (!residuals(c, k, r, &jac)) {
    fit.reason = "linear start gives D <= k d";
    return fit;
  }
  for (int it = 0; it < 100; ++it) {
    const Eigen::Vector2d step = (jac.transpose() * jac).ldlt().solve(jac.transpose() * r);
    double lambda = 1.0;
    Eigen::VectorXd r_new;
    const double cost = r.squaredNorm();
    bool accepted = false;
    for (int h = 0; h < 30; ++h, lambda *= 0.5) {
      if (residuals(c + lambda * step[0], k + lambda * step[1], r_new, nullptr) && r_new.squaredNorm() <= cost) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    c += lambda * step[0];
    k += lambda * step[1];
    residuals(c, k, r, &jac);
    if (std::abs(lambda * step[0]) <= 1e-14 * std::abs(c) && std::abs(lambda * step[1]) <= 1e-14 * (1 + std::abs(k))) break;
  }
  const double dof = static_cast<double>(n) - 2.0;
  fit.chi2_reduced = dof > 0 ? r.squaredNorm() / dof : kNaN;
  const double scale = dof > 0 ? (weighted ? std::max(1.0, fit.chi2_reduced) : fit.chi2_reduced) : kNaN;
  const Eigen::Matrix2d cov = (jac.transpose() * jac).inverse() * scale;
  fit.c = c;
  fit.k = k;
  fit.c_err = std::sqrt(cov(0, 0));
  fit.k_err = std::sqrt(cov(1, 1));
  fit.covariance = cov(0, 1);
  fit.valid = true;
  return fit;
}

}  // namespace silo::analysis
