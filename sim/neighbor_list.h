// Verlet neighbour list with a skin, built from a 2D cell grid in (x, y) (the silo is one
// particle deep, so z needs no cells), with the tangential contact histories riding on it.
//
// Design (determinism): every pair appears once, owned by its lower tag, and its history is
// stored from the owner's side. Pair forces are computed independently per pair into per-pair
// slots; each particle then sums its pair forces in the order of its partners' tags (the
// "gather" index). So no force depends on memory order or thread count, and re-sorting the
// particles or changing the number of threads leaves every bit of the result unchanged.
// Histories survive rebuilds and re-sorting because they are looked up by the pair's tags.
//
// Design (speed): within each group of owners the pairs in contact at the build come first, so
// that about a third of the kernel's 64-pair blocks hold no contact (Idle): the kernel only looks
// at their distances, and a particle's sum leaves their (zero) results out while they stay so.
#pragma once
#include <cstdint>
#include <vector>

#include "sim/particles.h"

namespace silo::sim {

// The result of one pair's contact as one vector of 8 doubles (one cache line): a particle's sum
// over its pairs is then one load, multiply and add per pair (pair_forces.cpp).
struct alignas(64) PairResult {
  double fx, fy, fz;   // force on i, N (j gets the opposite)
  double tx, ty, tz;   // torque term -(R - delta/2) (n x F_t), the same on both bodies, N m
  double half_delta;   // delta/2, m (the torque arm is R - delta/2); 0 when not touching
  double unused;
};
static_assert(sizeof(PairResult) == 64);

struct CellGrid {
  double x_min = 0, y_min = 0;   // lower corner, m
  double cell = 1;               // cell edge, m (>= cutoff)
  int nx = 1, ny = 1;
  void setup(double x_lo, double x_hi, double y_lo, double y_hi, double cutoff);
  int cell_of(double x, double y) const;
};

class NeighborList {
 public:
  // Pairs, structure of arrays: i is the lower tag.
  std::vector<std::int32_t> pi, pj;
  std::vector<std::int32_t> tag_i, tag_j;         // the pair's tags (histories are keyed by them)
  std::vector<double> hx, hy, hz;                 // tangential history of the pair, m, from i's side
  // Per-pair results of the last force evaluation (zero when not touching), one line per pair.
  std::vector<PairResult> result;
  // Gather index: for particle k, entries gather_start[k] .. gather_start[k+1]; each entry is
  // pair*2 + side (side 1 when k is the pair's j), sorted by partner tag (an order that depends
  // neither on memory order, nor on the thread count, nor on when the list was built).
  std::vector<std::int32_t> gather_start, gather_entry;
  // The same, without the pairs in blocks that held no contact at the build (busy_start,
  // busy_entry), and per particle whether a pair of such a block may have a force this step
  // (sum_all, set by mark_active_idle_blocks). A particle with sum_all = 0 sums only its busy
  // entries: its other terms are +-0, and a sum that starts at +0 (or m g) is never -0, so
  // leaving them out changes no bit.
  std::vector<std::int32_t> busy_start, busy_entry;
  std::vector<std::uint8_t> sum_all;
  // Positions at the last build, for the skin criterion.
  std::vector<double> x0, y0, z0;
  std::int64_t builds = 0;
  bool idle_blocks = true;                        // false: every block Full (for tests: the same bits)
  std::int64_t idle_block_looks = 0;              // Idle blocks found holding a contact, in all
  std::int64_t idle_block_count = 0;              // Idle blocks at the last build
  int parallel_threshold = 2048;                  // fewer particles: build on one thread

  // Rebuild from the current positions within `cutoff`. Histories of pairs that exist in the
  // old list (by tag) are carried over; `max_tag` bounds the tags. The pairs closer than
  // `touch_distance` (in contact now) are listed first.
  void build(const Particles& p, const CellGrid& grid, double cutoff, double touch_distance, std::int32_t max_tag);
  std::size_t pair_count() const { return pi.size(); }
  // The pair kernel works in blocks of kPairBlock consecutive pairs. Per block: Full (it held a
  // contact at the build: evaluate), Idle (no contact at the build: look at the distances
  // first) or IdleZero (Idle, and its slots and histories are all zero since the last look).
  static constexpr int kPairBlock = 64;
  enum BlockState : std::uint8_t { Full, Idle, IdleZero };
  std::vector<std::uint8_t> block_state;
  // After the pair kernel: sum_all = 1 for both bodies of every pair in an Idle block (one
  // that held a contact at this step's look), 0 for every other particle.
  void mark_active_idle_blocks();
  // Every IdleZero block back to Idle (its slots and histories are to be zeroed again at the
  // next look: after refresh_forces puts histories back, for example).
  void forget_idle_zero();

 private:
  std::vector<std::int32_t> cell_start_, cell_items_, cell_of_;
  std::vector<std::int32_t> count_, count_far_;   // per owner: pairs touching at build, and the rest
  std::vector<std::uint8_t> touching_;             // per pair, in contact at the build (during build)
  std::vector<std::int32_t> marked_;               // the particles with sum_all = 1
  bool first_look_ = true;                         // sum_all is all 1 since the build
  // Old histories keyed by owner tag (CSR), used during build.
  std::vector<std::int32_t> old_start_, old_partner_;
  std::vector<double> old_h_;
  std::vector<std::int32_t> tmp_;
  void stash_histories(std::int32_t max_tag);
};

}  // namespace silo::sim
