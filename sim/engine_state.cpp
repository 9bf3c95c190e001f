// Engine state views: energies, hashes, snapshots, checkpoints and the run-time checks.
// Every view is computed in tag order so that it does not depend on memory order.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "sim/engine.h"

namespace silo::sim {
namespace {

// Memory index of every tag (-1 where the tag has left).
std::vector<std::int32_t> index_by_tag(const Particles& p, std::int32_t max_tag) {
  std::vector<std::int32_t> idx(max_tag, -1);
  for (std::size_t i = 0; i < p.size(); ++i) idx[p.tag[i]] = static_cast<std::int32_t>(i);
  return idx;
}

struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void add(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ULL;
  }
  void add(double v) { add(&v, sizeof v); }
};

}  // namespace

// E_k = sum_i 1/2 m v^2 + 1/2 I w^2, summed in tag order.
double Engine::kinetic_energy_j() const {
  const auto idx = index_by_tag(p_, max_tag_);
  double e = 0.0;
  for (std::int32_t i : idx) {
    if (i < 0) continue;
    const double m = p_.mass[i], I = 0.4 * m * p_.radius[i] * p_.radius[i];
    e += 0.5 * m * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]) +
         0.5 * I * (p_.wx[i] * p_.wx[i] + p_.wy[i] * p_.wy[i] + p_.wz[i] * p_.wz[i]);
  }
  return e;
}

double Engine::max_overlap_ratio() const {
  double m = 0.0;
  for (std::size_t k = 0; k < nl_.pair_count(); ++k) {
    const double rmin = std::min(p_.radius[nl_.pi[k]], p_.radius[nl_.pj[k]]);
    m = std::max(m, 2.0 * nl_.result[k].half_delta / rmin);
  }
  for (std::size_t i = 0; i < p_.size(); ++i) m = std::max(m, wall_overlap_ratio(i));
  return m;
}

// delta/R of particle i against the nearest wall (front/back and the wall list).
double Engine::wall_overlap_ratio(std::size_t i) const {
  const double R = p_.radius[i];
  double d = -1e300;  // no wall within R: a negative ratio (only the walls that touch count)
  for (std::size_t w = 0; w < walls_.size(); ++w)
    if (walls_.near_bounds(w, p_.x[i], p_.y[i], R)) d = std::max(d, R - walls_.nearest(w, p_.x[i], p_.y[i], geom_.plug_closed).distance);
  if (geom_.has_depth_walls) d = std::max({d, R - p_.z[i], R - (geom_.depth - p_.z[i])});
  return d / R;
}

std::uint64_t Engine::state_hash() const {
  const auto idx = index_by_tag(p_, max_tag_);
  Fnv f;
  f.add(&step_, sizeof step_);
  for (std::int32_t i : idx) {
    if (i < 0) continue;
    f.add(&p_.tag[i], sizeof(std::int32_t));
    for (const auto* a : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz, &p_.wx, &p_.wy, &p_.wz}) f.add((*a)[i]);
    double wh[3 * kMaxWallSlots];
    p_.wall_history_of(i, wh);
    f.add(wh, sizeof(double) * p_.wall_h.size());
  }
  for (const auto& e : exits_) {
    f.add(&e.tag, sizeof e.tag);
    f.add(e.time_s);
  }
  return f.h;
}

Snapshot Engine::snapshot() const {
  Snapshot s;
  s.time_s = time_;
  s.step = step_;
  s.outlet_open = outlet_open();
  s.discharged = static_cast<std::int64_t>(exits_.size());
  const std::size_t n = p_.size();
  // Contact counts, overlaps and virials per memory index, then copied out in tag order.
  std::vector<std::int32_t> contacts(n, 0);
  std::vector<double> overlap(n, 0.0), virial(n, 0.0);
  for (std::size_t k = 0; k < nl_.pair_count(); ++k) {
    const double hd = nl_.result[k].half_delta;
    if (hd <= 0.0) continue;
    const int i = nl_.pi[k], j = nl_.pj[k];
    const double dx = p_.x[i] - p_.x[j], dy = p_.y[i] - p_.y[j], dz = p_.z[i] - p_.z[j];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    // F_n = F . n (F_t is perpendicular to n), compression positive.
    const double fn = (nl_.result[k].fx * dx + nl_.result[k].fy * dy + nl_.result[k].fz * dz) / r;
    ++contacts[i];
    ++contacts[j];
    overlap[i] = std::max(overlap[i], 2.0 * hd / p_.radius[i]);
    overlap[j] = std::max(overlap[j], 2.0 * hd / p_.radius[j]);
    virial[i] += (p_.radius[i] - hd) * fn;
    virial[j] += (p_.radius[j] - hd) * fn;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double R = p_.radius[i];
    // Every wall's overlap, in slot order (the front and back walls at theirs).
    double deltas[kMaxWallSlots] = {};
    for (std::size_t w = 0; w < walls_.size(); ++w)
      if (walls_.near_bounds(w, p_.x[i], p_.y[i], R)) deltas[walls_.slot(w)] = R - walls_.nearest(w, p_.x[i], p_.y[i], geom_.plug_closed).distance;
    deltas[kSlotFront] = geom_.has_depth_walls ? R - p_.z[i] : 0.0;
    deltas[kSlotBack] = geom_.has_depth_walls ? R - (geom_.depth - p_.z[i]) : 0.0;
    for (int s = 0; s < walls_.slots(); ++s) {
      const double d = deltas[s];
      if (d <= 0.0) continue;
      overlap[i] = std::max(overlap[i], d / R);
      // Hertz elastic part only (the damping part needs the contact's velocity).
      const double fne = mat_.kn_coeff * std::sqrt(R * d) * d;
      virial[i] += (R - d) * fne;
    }
  }
  const auto idx = index_by_tag(p_, max_tag_);
  s.tag.reserve(n);
  for (std::int32_t i : idx) {
    if (i < 0) continue;
    s.tag.push_back(p_.tag[i]);
    s.x.push_back(p_.x[i]); s.y.push_back(p_.y[i]); s.z.push_back(p_.z[i]);
    s.vx.push_back(p_.vx[i]); s.vy.push_back(p_.vy[i]); s.vz.push_back(p_.vz[i]);
    s.radius.push_back(p_.radius[i]);
    s.contacts.push_back(contacts[i]);
    s.overlap_max_ratio.push_back(overlap[i]);
    s.virial_trace_n_m.push_back(virial[i]);
  }
  return s;
}

Checkpoint Engine::checkpoint() const {
  Checkpoint c;
  c.step = step_;
  c.time_s = time_;
  c.outlet_open = outlet_open();
  c.rng_state = rng_state_;
  // The flat silo's checkpoints name no walls: their layout is the one they always had.
  if (walls_.slot_ids() != flat_silo_wall_ids()) c.wall_ids = walls_.slot_ids();
  const auto idx = index_by_tag(p_, max_tag_);
  for (std::int32_t i : idx) {
    if (i < 0) continue;
    c.tag.push_back(p_.tag[i]);
    for (const CheckpointParticleField& field : kCheckpointParticleFields) (c.*field.member).push_back((p_.*field.particles)[i]);
    double h[3 * kMaxWallSlots];
    p_.wall_history_of(i, h);
    c.wall_history.insert(c.wall_history.end(), h, h + p_.wall_h.size());
  }
  // Touching pairs with their histories, sorted by (tag_a, tag_b).
  std::vector<std::size_t> ks;
  for (std::size_t k = 0; k < nl_.pair_count(); ++k)
    if (nl_.hx[k] != 0.0 || nl_.hy[k] != 0.0 || nl_.hz[k] != 0.0) ks.push_back(k);
  std::sort(ks.begin(), ks.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(nl_.tag_i[a], nl_.tag_j[a]) < std::pair(nl_.tag_i[b], nl_.tag_j[b]);
  });
  for (std::size_t k : ks) {
    c.pair_tag_a.push_back(nl_.tag_i[k]);
    c.pair_tag_b.push_back(nl_.tag_j[k]);
    c.pair_history.insert(c.pair_history.end(), {nl_.hx[k], nl_.hy[k], nl_.hz[k]});
  }
  for (const auto& e : exits_) {
    c.exit_tag.push_back(e.tag);
    c.exit_time_s.push_back(e.time_s);
  }
  return c;
}

// Checks that stop a run that has gone wrong, naming the step, the particle and the value:
// a non-finite state, a particle outside the silo other than through the outlet, an overlap
// beyond the model's range. Overlaps beyond Hertz's validity (delta/R > 0.1) warn once.
void Engine::check_state() {
  auto fail = [&](std::int32_t tag, const std::string& what) {
    std::ostringstream s;
    s << "step " << step_ << " (t = " << time_ << " s): particle " << tag << " " << what;
    throw SimError(s.str());
  };
  const std::size_t n = p_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double v[] = {p_.x[i], p_.y[i], p_.z[i], p_.vx[i], p_.vy[i], p_.vz[i], p_.wx[i], p_.wy[i], p_.wz[i]};
    for (double a : v)
      if (!std::isfinite(a)) {
        std::ostringstream s;
        s << "has a non-finite state: x = (" << p_.x[i] << ", " << p_.y[i] << ", " << p_.z[i] << ") m, v = (" << p_.vx[i]
          << ", " << p_.vy[i] << ", " << p_.vz[i] << ") m/s; the time step may be unstable";
        fail(p_.tag[i], s.str());
      }
    const double x = p_.x[i], y = p_.y[i], z = p_.z[i];
    // Outside: the centre deeper behind a wall's surface than the overlap limit allows (delta > limit R,
    // i.e. more than (limit − 1) R behind it), above the silo, or as far through the front or back wall.
    const double behind_limit = (kOverlapLimit - 1.0) * p_.radius[i];
    const Wall* through = walls_.behind(x, y, geom_.plug_closed, behind_limit);
    const bool depth_out = geom_.has_depth_walls && (z < -behind_limit || z > geom_.depth + behind_limit);
    if (through || depth_out || y > geom_.height + 10 * cfg_.diameter_m) {
      std::ostringstream where;
      where << "left the silo through a wall";
      if (through) where << " (" << through->id() << ")";
      else if (depth_out) where << " (" << (z < 0.0 ? "front" : "back") << ")";
      else where << " (above the top)";
      where << ": x = (" << x << ", " << y << ", " << z << ") m";
      fail(p_.tag[i], where.str());
    }
  }
  const double ratio = max_overlap_ratio();
  max_overlap_seen_ = std::max(max_overlap_seen_, ratio);
  if (ratio >= kOverlapLimit) {
    // Find the particle for the message.
    for (std::size_t k = 0; k < nl_.pair_count(); ++k) {
      const double r = 2.0 * nl_.result[k].half_delta / std::min(p_.radius[nl_.pi[k]], p_.radius[nl_.pj[k]]);
      if (r >= kOverlapLimit) {
        std::ostringstream s;
        s << "overlaps particle " << nl_.tag_j[k] << " by delta/R = " << r
          << ", beyond the contact model's range (centres within a twentieth of a diameter: passing through each other)";
        fail(nl_.tag_i[k], s.str());
      }
    }
    // Otherwise a wall: the particle with the largest overlap (the lower tag on a tie).
    std::size_t worst = 0;
    double worst_ratio = -1.0;
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const double r = wall_overlap_ratio(i);
      if (r > worst_ratio || (r == worst_ratio && p_.tag[i] < p_.tag[worst])) {
        worst = i;
        worst_ratio = r;
      }
    }
    std::ostringstream s;
    s << "is pressed into a wall by delta/R = " << worst_ratio << " at x = (" << p_.x[worst] << ", " << p_.y[worst]
      << ", " << p_.z[worst] << ") m, beyond the contact model's range";
    fail(p_.tag[worst], s.str());
  }
  if (ratio > kHertzValidity && !warned_overlap_) {
    warned_overlap_ = true;
    std::ostringstream s;
    s << "step " << step_ << " (t = " << time_ << " s): max overlap delta/R = " << ratio
      << " exceeds 0.1, where Hertz contact is outside its validity; results there are qualitative";
    if (on_warning) on_warning(s.str());
  }
}

}  // namespace silo::sim
