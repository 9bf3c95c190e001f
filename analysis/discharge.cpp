#include "analysis/discharge.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/fits.h"
#include "analysis/peak.h"

namespace silo::analysis {

RateFit fit_discharge(std::span<const double> exit_times, double t_open, const DischargeOptions& opt) {
  RateFit f;
  std::vector<double> t;
  for (double x : exit_times)
    if (std::isfinite(x) && x >= t_open) t.push_back(x);
  std::sort(t.begin(), t.end());
  if (t.size() < 2) {
    f.reason = "fewer than two exits after the opening";
    return f;
  }
  const double t_end = t.back();
  const double t_start = t_open + std::max(opt.transient_fraction * (t_end - t_open), opt.transient_min_s);
  f.fit_start_s = t_start;
  f.fit_end_s = t_end;
  std::vector<double> w;
  for (double x : t)
    if (x >= t_start) w.push_back(x);
  f.n_used = static_cast<int>(w.size());
  if (static_cast<int>(w.size()) < std::max(3, opt.min_exits)) {
    f.reason = "only " + std::to_string(w.size()) + " exits after the transient";
    return f;
  }
  const double span = w.back() - w.front();
  if (!(span > 0)) {
    f.reason = "all exits at the same time";
    return f;
  }
  // Rate between the first and last exit of the window: (n − 1) intervals over their total time.
  f.rate_per_s = (static_cast<double>(w.size()) - 1.0) / span;
  // Batch means: B equal blocks of [t_1, t_n], rate_b = (exits in block) / block length.
  const int nb = std::max(2, opt.blocks);
  std::vector<double> counts(nb, 0.0);
  for (std::size_t i = 1; i < w.size(); ++i) {  // count intervals ending in each block (n − 1 in total)
    const int b = std::min(nb - 1, static_cast<int>((w[i] - w.front()) / span * nb));
    counts[b] += 1;
  }
  std::vector<double> rates;
  for (double c : counts) rates.push_back(c / (span / nb));
  double mean, sd;
  mean_std(rates, mean, sd);
  f.rate_err_per_s = sd / std::sqrt(static_cast<double>(nb));
  // Cross-check: slope of the staircase N(t_i) = i.
  std::vector<double> n(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) n[i] = static_cast<double>(i);
  const LineFit lf = fit_line(w, n);
  f.slope_rate_per_s = lf.slope;
  f.valid = true;
  return f;
}

}  // namespace silo::analysis
