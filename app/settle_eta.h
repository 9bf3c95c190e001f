// SettleEta: when will a settle's kinetic energy reach its target? A settle ends when the KE per
// particle falls below protocol.settle_ke_j, not at protocol.settle_max_time_s (the cap), so an ETA
// measured against the cap is wrong by as much as the cap is long (it printed "ETA 1563 s" for a settle
// that ended in seconds). Here the ETA comes from the KE itself.
//
// Under the settle drag the KE decays roughly exponentially, KE(t) ~ KE0 exp(-t / tau), so ln KE is a
// straight line in t. Over a recent window of the samples (the last max(min_window_s, fraction * t)
// simulated seconds, 2 s and half by default, so that the fall at the start is forgotten; a bounce of
// period P and relative amplitude A tilts the fitted rate by about 12 A P / (2 pi T^2) over a window T,
// 4 % of a 2 s decay time for A = 0.3, P = 0.6 s at T = 4 s) the line
//     ln KE = a + b t                                        (least squares)
// is fitted, and the target is reached after (ln target - (a + b t_now)) / b simulated seconds.
// It is given only when the fit says the KE falls steadily: enough samples, b < 0 with a standard
// error below a fifth of |b|, and the two halves of the window each falling at a rate within a factor
// of three of the other (a column still bouncing, or a plateau, gives no ETA: none is better than a
// wrong one). The caller turns simulated seconds into wall seconds.
#pragma once
#include <deque>
#include <string>

namespace silo::app {

struct SettleEstimate {
  bool known = false;             // a steady decay was measured
  double time_to_target_s = 0;    // simulated seconds until the KE reaches the target (known only)
  double decade_s = 0;            // simulated seconds for the KE to fall tenfold (known only)
  std::string why_unknown;        // e.g. "KE not falling steadily" (not known only)
};

class SettleEta {
 public:
  explicit SettleEta(double min_window_s = 2.0, double window_fraction = 0.5, int min_samples = 20);
  void add(double t_s, double ke_j);    // one sample (simulated time, KE per particle); KE <= 0 ignored
  void reset();                         // forget the samples (the drag changed: a new decay)
  SettleEstimate estimate(double target_ke_j) const;

 private:
  struct Sample {
    double t, log_ke;
  };
  double min_window_s_, window_fraction_;
  int min_samples_;
  std::deque<Sample> samples_;
};

// The settle's progress-line ETA: "ETA 42 s (KE 10x lower every 3.1 s)" from a known estimate whose
// target comes before t_end (the cap, or the extension's end when extended); otherwise "no ETA ..."
// with the reason. wall_per_simulated_s turns simulated seconds into wall seconds.
std::string settle_eta_text(const SettleEstimate& e, double t_s, double t_end_s, bool extended, double wall_per_simulated_s);

}  // namespace silo::app
