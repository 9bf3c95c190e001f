#include "sim/checkpoint_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/particles.h"
#include "sim/walls/wall_list.h"

namespace silo::sim {

namespace {

std::string say(const char* fmt, long long a = 0, long long b = 0, double x = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, x);
  return buf;
}

}  // namespace

std::string checkpoint_problem(const Checkpoint& c, const SimConfig& cfg) {
  const std::size_t n = c.tag.size();
  const long long N = static_cast<long long>(n);
  // Sizes.
  for (const CheckpointParticleField& field : kCheckpointParticleFields) {
    const std::size_t size = (c.*field.member).size();
    if (size != n) return std::string("checkpoint: ") + field.name + say(" holds %lld values for %lld particles", static_cast<long long>(size), N);
  }
  const int slots = c.wall_slots();
  if (slots > kMaxWallSlots) return say("checkpoint: %lld walls named, at most %lld", slots, kMaxWallSlots);
  if (c.wall_history.size() != n * slots * 3)
    return say("checkpoint: wall_history holds %lld values, expected %lld", static_cast<long long>(c.wall_history.size()), N * slots * 3) +
           " (" + std::to_string(slots) + " walls x 3 per particle)";
  // Each wall the checkpoint names must be one of the scene's (its histories go to that wall's slot).
  {
    const std::vector<std::string> scene_ids = WallList(cfg).slot_ids();
    for (const std::string& id : c.wall_ids)
      if (std::find(scene_ids.begin(), scene_ids.end(), id) == scene_ids.end())
        return "checkpoint: it holds contact histories of a wall '" + id + "' that the scene does not have";
  }
  const std::size_t p = c.pair_tag_a.size();
  if (c.pair_tag_b.size() != p || c.pair_history.size() != 3 * p)
    return say("checkpoint: the pair arrays disagree (%lld first tags, %lld second tags)", static_cast<long long>(p),
               static_cast<long long>(c.pair_tag_b.size())) + ", " + std::to_string(c.pair_history.size()) + " history values";
  if (c.exit_time_s.size() != c.exit_tag.size())
    return say("checkpoint: %lld exit tags but %lld exit times", static_cast<long long>(c.exit_tag.size()), static_cast<long long>(c.exit_time_s.size()));
  // Tags.
  const long long count = cfg.count;
  if (N + static_cast<long long>(c.exit_tag.size()) > count)
    return say("checkpoint: %lld particles and %lld exits, more than the scene's particles.count", N, static_cast<long long>(c.exit_tag.size())) +
           " = " + std::to_string(count);
  std::vector<std::uint8_t> state(static_cast<std::size_t>(count), 0);  // 1 = in the silo, 2 = exited
  for (std::size_t k = 0; k < n; ++k) {
    const long long t = c.tag[k];
    if (t < 0 || t >= count) return say("checkpoint: particle %lld has tag %lld, outside [0, particles.count)", static_cast<long long>(k), t);
    if (k > 0 && c.tag[k] <= c.tag[k - 1]) return say("checkpoint: tags not strictly increasing at particle %lld (tag %lld)", static_cast<long long>(k), t);
    state[static_cast<std::size_t>(t)] = 1;
  }
  for (std::size_t e = 0; e < c.exit_tag.size(); ++e) {
    const long long t = c.exit_tag[e];
    if (t < 0 || t >= count) return say("checkpoint: exit %lld has tag %lld, outside [0, particles.count)", static_cast<long long>(e), t);
    if (state[static_cast<std::size_t>(t)] != 0) return say("checkpoint: tag %lld is both in the silo and among the exits (exit %lld)", t, static_cast<long long>(e));
    state[static_cast<std::size_t>(t)] = 2;
    if (!std::isfinite(c.exit_time_s[e])) return say("checkpoint: exit %lld (tag %lld) has a non-finite time", static_cast<long long>(e), t);
  }
  for (std::size_t q = 0; q < p; ++q) {
    const long long a = c.pair_tag_a[q], b = c.pair_tag_b[q];
    auto live = [&](long long t) { return t >= 0 && t < count && state[static_cast<std::size_t>(t)] == 1; };
    if (!live(a) || !live(b))
      return say("checkpoint: pair %lld refers to tag %lld, which is not a particle in the silo", static_cast<long long>(q), live(a) ? b : a);
    if (a >= b) return say("checkpoint: pair %lld has tags %lld", static_cast<long long>(q), a) + " and " + std::to_string(b) + " (the first must be below the second)";
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(c.pair_history[3 * q + i]) <= 10 * cfg.diameter_m))
        return say("checkpoint: pair %lld (tags %lld) has a non-finite or impossible history (beyond ten diameters)", static_cast<long long>(q), a);
  }
  // Numbers.
  if (c.step < 0 || !std::isfinite(c.time_s) || c.time_s < 0) return say("checkpoint: step %lld, time %g s", c.step, 0, c.time_s);
  const double d = cfg.diameter_m;
  // No grain of the scene moves faster than ten times the larger of the sound speed c0 and the speed of
  // a fall through ten silo heights; anything faster is a damaged file (a velocity of 1e150 m/s passed
  // the finiteness check and threw the engine's cell grid out of range: fuzz/fuzz_checkpoint.cpp).
  const double max_speed = 10 * std::max(std::sqrt(cfg.youngs_modulus_pa / cfg.density_kg_per_m3),
                                          std::sqrt(2 * kEarthGravity * cfg.gravity_g * 10 * (cfg.height_m + d)));
  for (std::size_t k = 0; k < n; ++k) {
    const long long t = c.tag[k];
    for (const CheckpointParticleField& field : kCheckpointParticleFields)
      if (!std::isfinite((c.*field.member)[k]))
        return say("checkpoint: particle tag %lld has a non-finite value (NaN or infinity)", t) + " in " + field.name;
    for (int i = 0; i < slots * 3; ++i)
      if (!std::isfinite(c.wall_history[k * slots * 3 + i])) return say("checkpoint: particle tag %lld has a non-finite wall history", t);
    if (!(c.radius[k] > 0)) return say("checkpoint: particle tag %lld has radius %g m", t, 0, c.radius[k]);
    if (c.x[k] < -d || c.x[k] > cfg.width_m + d || c.z[k] < -d || c.z[k] > cfg.depth_m + d)
      return say("checkpoint: particle tag %lld lies outside the silo's walls (x = %g m", t, 0, c.x[k]) + ", z = " + std::to_string(c.z[k]) + " m)";
    if (std::abs(c.y[k]) > 10 * (cfg.height_m + d)) return say("checkpoint: particle tag %lld lies far outside the silo (y = %g m)", t, 0, c.y[k]);
    const double speed = std::sqrt(c.vx[k] * c.vx[k] + c.vy[k] * c.vy[k] + c.vz[k] * c.vz[k]);
    if (!(speed <= max_speed)) return say("checkpoint: particle tag %lld moves at %g m/s", t, 0, speed) + " (at most " + std::to_string(max_speed) + " m/s is possible in this scene)";
    // Forces and torques below those of a full-diameter overlap (Hertz: F ~ E d^2), ten times over; a
    // stored force of 1e29 N kicked the velocities to overflow in the first half step.
    const double max_force = 10 * cfg.youngs_modulus_pa * d * d;
    for (double f : {c.fx[k], c.fy[k], c.fz[k]})
      if (!(std::abs(f) <= max_force)) return say("checkpoint: particle tag %lld carries a force of %g N", t, 0, f) + " (at most " + std::to_string(max_force) + " N in this scene)";
    for (double q : {c.tx[k], c.ty[k], c.tz[k]})
      if (!(std::abs(q) <= max_force * d)) return say("checkpoint: particle tag %lld carries a torque of %g N m", t, 0, q);
    // The tangential histories are displacements: a contact breaks long before it slides a diameter.
    for (int i = 0; i < slots * 3; ++i)
      if (!(std::abs(c.wall_history[k * slots * 3 + i]) <= 10 * d))
        return say("checkpoint: particle tag %lld has a wall history of %g m", t, 0, c.wall_history[k * slots * 3 + i]);
    const double spin = std::sqrt(c.wx[k] * c.wx[k] + c.wy[k] * c.wy[k] + c.wz[k] * c.wz[k]);
    if (!(spin * c.radius[k] <= max_speed)) return say("checkpoint: particle tag %lld spins at %g rad/s", t, 0, spin);
  }
  return "";
}

}  // namespace silo::sim
