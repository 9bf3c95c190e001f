// Progress of long runs on stderr: a line redrawn in place on a terminal, plain periodic lines
// when stderr is not a terminal (logs, CI), nothing with --quiet.
#pragma once
#include <chrono>
#include <string>

namespace silo::app {

// A duration for progress lines and ETAs: "42 s", "3.5 min", "2.1 h".
std::string format_duration(double seconds);

class Progress {
 public:
  Progress(bool quiet, double plain_interval_s = 10.0);
  // phase: "settle" or "drain"; t and t_end simulated seconds; extra: e.g. "left 3120". The ETA is
  // the time left to t_end at this phase's pace so far.
  void update(const std::string& phase, double t_s, double t_end_s, double steps_per_s, const std::string& extra);
  // The same line with the caller's own ETA text (e.g. "ETA 42 s", or "no ETA yet (why)"; "" = none):
  // for a phase whose end is not t_end (a settle ends when its KE reaches the target, app/settle_eta.h).
  void update(const std::string& phase, double t_s, double t_end_s, double steps_per_s, const std::string& extra,
              const std::string& eta_text);
  // Wall seconds per simulated second in this phase so far (0 before any simulated time).
  double wall_s_per_simulated_s(double t_s) const;
  void finish();                               // ends the in-place line
  void message(const std::string& line);       // a line of its own (warnings, notes)

 private:
  bool quiet_, tty_;
  double plain_interval_s_;
  bool open_line_ = false;
  std::chrono::steady_clock::time_point last_, start_;
};

}  // namespace silo::app
