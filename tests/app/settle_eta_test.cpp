// The settle's ETA from the KE's decay (app/settle_eta.h), on synthetic KE records sampled every
// 0.01 s as sim::settle reports them: an exponential decay gives the time its closed form gives, a
// plateau, a growth or a bouncing record give none.
#include <gtest/gtest.h>

#include <cmath>

#include "app/settle_eta.h"

namespace silo::app {
namespace {

constexpr double kSample = 0.01;  // s, sim::settle's progress interval

// KE(t) = ke0 exp(-t / tau) sampled up to t_end; the target ke_target is reached at tau ln(ke0 / ke_target).
SettleEta decay(double ke0, double tau, double t_end) {
  SettleEta eta;
  for (double t = kSample; t <= t_end + 1e-9; t += kSample) eta.add(t, ke0 * std::exp(-t / tau));
  return eta;
}

TEST(SettleEta, ExponentialDecayGivesTheClosedFormTime) {
  // ke0 = 1 J, tau = 2 s, sampled to 5 s: the target 1e-5 J comes at 2 ln(1e5) = 23.03 s, 18.03 s from now.
  const SettleEstimate e = decay(1.0, 2.0, 5.0).estimate(1e-5);
  ASSERT_TRUE(e.known) << e.why_unknown;
  EXPECT_NEAR(e.time_to_target_s, 2.0 * std::log(1e5) - 5.0, 1e-6);
  EXPECT_NEAR(e.decade_s, 2.0 * std::log(10.0), 1e-9);  // 10x per tau ln 10 = 4.6 s
}

TEST(SettleEta, AFasterDecayGivesAShorterTime) {
  // tau = 0.5 s from 1e-2 J, sampled to 3 s: 1e-5 J at 0.5 ln(1e3) = 3.45 s, 0.45 s from now.
  const SettleEstimate e = decay(1e-2, 0.5, 3.0).estimate(1e-5);
  ASSERT_TRUE(e.known) << e.why_unknown;
  EXPECT_NEAR(e.time_to_target_s, 0.5 * std::log(1e3) - 3.0, 1e-6);
}

TEST(SettleEta, ABouncingDecayStillGivesItsMeanRate) {
  // A column bouncing while it settles: the decay times (1 + 0.3 sin(2 pi t / 0.6 s)), a 4 s window
  // at t = 8 s. The fit follows the mean decay: within 10 % of the smooth decay's time (the bounce
  // tilts the fit by about 4 %, app/settle_eta.h).
  SettleEta eta;
  for (double t = kSample; t <= 8.0 + 1e-9; t += kSample)
    eta.add(t, std::exp(-t / 2.0) * (1.0 + 0.3 * std::sin(2 * M_PI * t / 0.6)));
  const SettleEstimate e = eta.estimate(1e-5);
  ASSERT_TRUE(e.known) << e.why_unknown;
  const double exact = 2.0 * std::log(1e5) - 8.0;
  EXPECT_NEAR(e.time_to_target_s, exact, 0.1 * exact);
}

TEST(SettleEta, APlateauGivesNoEta) {
  // The KE stuck at 3e-4 J with a 10 % wobble (the measured "ETA 1563 s" settles looked like this): no ETA.
  SettleEta eta;
  for (double t = kSample; t <= 10.0 + 1e-9; t += kSample) eta.add(t, 3e-4 * (1.0 + 0.1 * std::sin(2 * M_PI * t / 0.7)));
  const SettleEstimate e = eta.estimate(1e-5);
  EXPECT_FALSE(e.known) << e.time_to_target_s;
  EXPECT_FALSE(e.why_unknown.empty());
}

TEST(SettleEta, ADecayThatStoppedGivesNoEta) {
  // 4 s of decay, then 6 s flat: the window (the last 5 s) holds the plateau only.
  SettleEta eta;
  for (double t = kSample; t <= 10.0 + 1e-9; t += kSample) eta.add(t, std::exp(-std::min(t, 4.0)));
  EXPECT_FALSE(eta.estimate(1e-5).known);
}

TEST(SettleEta, AGrowingKeGivesNoEta) {
  // The first fall of the column: the KE rises.
  SettleEta eta;
  for (double t = kSample; t <= 2.0 + 1e-9; t += kSample) eta.add(t, 1e-3 * t * t);
  const SettleEstimate e = eta.estimate(1e-5);
  EXPECT_FALSE(e.known);
  EXPECT_EQ(e.why_unknown, "KE not falling");
}

TEST(SettleEta, ResetForgetsTheOldDecay) {
  SettleEta eta = decay(1.0, 2.0, 5.0);
  ASSERT_TRUE(eta.estimate(1e-5).known);
  eta.reset();
  eta.add(5.01, 1e-2);
  const SettleEstimate e = eta.estimate(1e-5);
  EXPECT_FALSE(e.known);
  EXPECT_EQ(e.why_unknown, "too few KE samples yet");
}

TEST(SettleEta, TheLineSaysWhenTheTargetComesAfterTheCap) {
  SettleEstimate e;
  e.known = true;
  e.time_to_target_s = 18.0;
  e.decade_s = 4.6;
  // 2 wall seconds per simulated second: 36 s.
  EXPECT_EQ(settle_eta_text(e, 5.0, 40.0, false, 2.0).rfind("ETA 36 s", 0), 0u) << settle_eta_text(e, 5.0, 40.0, false, 2.0);
  // At t = 30 s of a 40 s cap the target (t = 48 s) is after the cap: no ETA, and it says why.
  const std::string past = settle_eta_text(e, 30.0, 40.0, false, 2.0);
  EXPECT_EQ(past.rfind("no ETA", 0), 0u) << past;
  EXPECT_NE(past.find("after the cap"), std::string::npos) << past;
  SettleEstimate unknown;
  unknown.why_unknown = "KE not falling steadily";
  EXPECT_EQ(settle_eta_text(unknown, 3.0, 40.0, false, 2.0), "no ETA yet (KE not falling steadily)");
}

}  // namespace
}  // namespace silo::app
