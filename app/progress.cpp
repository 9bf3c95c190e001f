#include "app/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace silo::app {

Progress::Progress(bool quiet, double plain_interval_s)
    : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), plain_interval_s_(plain_interval_s),
      last_(std::chrono::steady_clock::now()), start_(last_) {}

double Progress::wall_s_per_simulated_s(double t) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return t > 0 ? elapsed / t : 0;
}

void Progress::update(const std::string& phase, double t, double t_end, double steps_per_s, const std::string& extra) {
  char eta[48] = "ETA ?";
  if (t > 0 && t_end > t) std::snprintf(eta, sizeof eta, "ETA %.0f s", (t_end - t) * wall_s_per_simulated_s(t));
  update(phase, t, t_end, steps_per_s, extra, eta);
}

void Progress::update(const std::string& phase, double t, double t_end, double steps_per_s, const std::string& extra,
                      const std::string& eta_text) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.25 : plain_interval_s_)) return;
  last_ = now;
  char line[384];
  std::snprintf(line, sizeof line, "%s: t = %.3f / %.3f s, %.0f steps/s, %s%s%s", phase.c_str(), t, t_end, steps_per_s,
                extra.c_str(), eta_text.empty() ? "" : ", ", eta_text.c_str());
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s", line);
    open_line_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (open_line_) std::fprintf(stderr, "\n");
  open_line_ = false;
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::message(const std::string& line) {
  if (quiet_) return;
  finish();
  std::fprintf(stderr, "%s\n", line.c_str());
}

std::string format_duration(double s) {
  char b[32];
  if (s < 120) std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 7200) std::snprintf(b, sizeof b, "%.1f min", s / 60);
  else std::snprintf(b, sizeof b, "%.1f h", s / 3600);
  return b;
}

}  // namespace silo::app
