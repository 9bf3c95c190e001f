#include "sim/neighbor_list.h"

#include <algorithm>
#include <cmath>

namespace silo::sim {

void CellGrid::setup(double x_lo, double x_hi, double y_lo, double y_hi, double cutoff) {
  x_min = x_lo;
  y_min = y_lo;
  nx = std::max(1, static_cast<int>(std::floor((x_hi - x_lo) / cutoff)));
  cell = (x_hi - x_lo) / nx;
  if (cell < cutoff) cell = cutoff;
  ny = std::max(1, static_cast<int>(std::ceil((y_hi - y_lo) / cell)));
}

int CellGrid::cell_of(double x, double y) const {
  // Clamped while still a double: a centre far outside the grid (a particle the engine is about to
  // report as lost) would otherwise overflow the int conversion (found by fuzz/fuzz_checkpoint.cpp).
  const double fx = std::clamp(std::floor((x - x_min) / cell), 0.0, static_cast<double>(nx - 1));
  const double fy = std::clamp(std::floor((y - y_min) / cell), 0.0, static_cast<double>(ny - 1));
  return static_cast<int>(fy) * nx + static_cast<int>(fx);
}

// Keep the nonzero histories of the current list in a CSR keyed by the owner's tag.
void NeighborList::stash_histories(std::int32_t max_tag) {
  old_start_.assign(static_cast<std::size_t>(max_tag) + 2, 0);
  const std::size_t np = pi.size();
  auto nonzero = [&](std::size_t k) { return hx[k] != 0.0 || hy[k] != 0.0 || hz[k] != 0.0; };
  for (std::size_t k = 0; k < np; ++k)
    if (nonzero(k)) ++old_start_[tag_i[k] + 1];
  for (std::size_t t = 1; t < old_start_.size(); ++t) old_start_[t] += old_start_[t - 1];
  const std::int32_t total = old_start_.back();
  old_partner_.resize(total);
  old_h_.resize(static_cast<std::size_t>(total) * 3);
  tmp_.assign(old_start_.begin(), old_start_.end() - 1);
  for (std::size_t k = 0; k < np; ++k) {
    if (!nonzero(k)) continue;
    const std::int32_t slot = tmp_[tag_i[k]]++;
    old_partner_[slot] = tag_j[k];
    old_h_[3 * slot] = hx[k];
    old_h_[3 * slot + 1] = hy[k];
    old_h_[3 * slot + 2] = hz[k];
  }
}

void NeighborList::build(const Particles& p, const CellGrid& grid, double cutoff, double touch_distance,
                         std::int32_t max_tag) {
  stash_histories(max_tag);
  const int n = static_cast<int>(p.size());
  const int ncell = grid.nx * grid.ny;

  // Bin particles into cells (counting sort; items of a cell in increasing index).
  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  for (int i = 0; i < n; ++i) {
    cell_of_[i] = grid.cell_of(p.x[i], p.y[i]);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (int c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  tmp_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) cell_items_[tmp_[cell_of_[i]]++] = i;

  // Pairs (i, j) with tag_i < tag_j and |x_i - x_j| < cutoff, found in the 3x3 block of cells.
  // Two passes (count, then fill) so the list is the same whatever the thread count. In each
  // group of kOwnerGroup owners, the pairs touching now (|x_i - x_j| < touch_distance) come
  // first, then the rest (each part in owner order): contacts change slowly, so most blocks of
  // pairs in the second part hold no contact, and the pair kernel skips them after a look at
  // the distances (pair_forces.cpp). Groups keep each thread's share of the work even and the
  // pairs near their particles in memory.
  const double cut2 = cutoff * cutoff, touch2 = touch_distance * touch_distance;
  count_.assign(n + 1, 0);
  count_far_.assign(n + 1, 0);
  auto visit = [&](int i, auto&& emit) {
    const int c = cell_of_[i];
    const int cx = c % grid.nx, cy = c / grid.nx;
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
    const std::int32_t ti = p.tag[i];
    for (int oy = std::max(0, cy - 1); oy <= std::min(grid.ny - 1, cy + 1); ++oy)
      for (int ox = std::max(0, cx - 1); ox <= std::min(grid.nx - 1, cx + 1); ++ox) {
        const int cc = oy * grid.nx + ox;
        for (int s = cell_start_[cc]; s < cell_start_[cc + 1]; ++s) {
          const int j = cell_items_[s];
          if (p.tag[j] <= ti) continue;
          const double dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (r2 < cut2) emit(j, r2 < touch2);
        }
      }
  };
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
  for (int i = 0; i < n; ++i) {
    int near = 0, far = 0;
    visit(i, [&](int, bool touching) { ++(touching ? near : far); });
    count_[i + 1] = near;
    count_far_[i + 1] = far;
  }
  // count_[i + 1], count_far_[i + 1] -> where owner i's touching and other pairs start
  constexpr int kOwnerGroup = 2048;
  std::size_t np = 0;
  for (int g = 0; g < n; g += kOwnerGroup) {
    const int g_end = std::min(n, g + kOwnerGroup);
    for (int i = g; i < g_end; ++i) {
      const std::int32_t near = count_[i + 1];
      count_[i + 1] = static_cast<std::int32_t>(np);
      np += near;
    }
    for (int i = g; i < g_end; ++i) {
      const std::int32_t far = count_far_[i + 1];
      count_far_[i + 1] = static_cast<std::int32_t>(np);
      np += far;
    }
  }
  pi.resize(np); pj.resize(np); tag_i.resize(np); tag_j.resize(np);
  hx.assign(np, 0.0); hy.assign(np, 0.0); hz.assign(np, 0.0);
  result.assign(np, PairResult{});
  touching_.resize(np);
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
  for (int i = 0; i < n; ++i) {
    std::size_t k_near = count_[i + 1], k_far = count_far_[i + 1];
    const std::int32_t ti = p.tag[i];
    visit(i, [&](int j, bool touching) {
      const std::size_t k = touching ? k_near++ : k_far++;
      pi[k] = i;
      pj[k] = j;
      tag_i[k] = ti;
      tag_j[k] = p.tag[j];
      touching_[k] = touching;
      // Carry the history over from the old list, looked up by tags.
      for (int s = old_start_[ti]; s < old_start_[ti + 1]; ++s)
        if (old_partner_[s] == p.tag[j]) {
          hx[k] = old_h_[3 * s];
          hy[k] = old_h_[3 * s + 1];
          hz[k] = old_h_[3 * s + 2];
          break;
        }
    });
  }

  const std::size_t nblocks = (np + kPairBlock - 1) / kPairBlock;
  block_state.resize(nblocks);
  for (std::size_t b = 0; b < nblocks; ++b) {
    const auto first = touching_.begin() + b * kPairBlock;
    const auto last = touching_.begin() + std::min(np, (b + 1) * kPairBlock);
    block_state[b] = idle_blocks && std::find(first, last, 1) == last ? Idle : Full;
  }
  idle_block_count = std::count(block_state.begin(), block_state.end(), Idle);

  // Gather index: every particle's pairs, sorted by partner tag.
  gather_start.assign(n + 1, 0);
  for (std::size_t k = 0; k < np; ++k) {
    ++gather_start[pi[k] + 1];
    ++gather_start[pj[k] + 1];
  }
  for (int i = 0; i < n; ++i) gather_start[i + 1] += gather_start[i];
  gather_entry.resize(2 * np);
  tmp_.assign(gather_start.begin(), gather_start.end() - 1);
  for (std::size_t k = 0; k < np; ++k) {
    gather_entry[tmp_[pi[k]]++] = static_cast<std::int32_t>(2 * k);
    gather_entry[tmp_[pj[k]]++] = static_cast<std::int32_t>(2 * k + 1);
  }
#pragma omp parallel for schedule(static) if (n >= parallel_threshold)
  for (int i = 0; i < n; ++i) {
    auto partner_tag = [&](std::int32_t e) { return (e & 1) ? tag_i[e >> 1] : tag_j[e >> 1]; };
    std::sort(gather_entry.begin() + gather_start[i], gather_entry.begin() + gather_start[i + 1],
              [&](std::int32_t a, std::int32_t b) { return partner_tag(a) < partner_tag(b); });
  }

  // The busy entries: the same lists without the pairs of Idle blocks.
  busy_start.assign(n + 1, 0);
  busy_entry.resize(gather_entry.size());
  std::int32_t nb = 0;
  for (int i = 0; i < n; ++i) {
    for (int e = gather_start[i]; e < gather_start[i + 1]; ++e)
      if (block_state[(gather_entry[e] >> 1) / kPairBlock] == Full) busy_entry[nb++] = gather_entry[e];
    busy_start[i + 1] = nb;
  }
  busy_entry.resize(nb);
  sum_all.assign(n, 1);  // until the first look at the Idle blocks
  marked_.clear();
  first_look_ = true;

  x0 = p.x;
  y0 = p.y;
  z0 = p.z;
  ++builds;
}

void NeighborList::mark_active_idle_blocks() {
  if (first_look_) std::fill(sum_all.begin(), sum_all.end(), 0);
  first_look_ = false;
  for (std::int32_t i : marked_) sum_all[i] = 0;
  marked_.clear();
  const std::size_t np = pair_count();
  for (std::size_t b = 0; b < block_state.size(); ++b) {
    if (block_state[b] != Idle) continue;
    ++idle_block_looks;
    for (std::size_t k = b * kPairBlock; k < std::min(np, (b + 1) * kPairBlock); ++k)
      for (std::int32_t i : {pi[k], pj[k]})
        if (!sum_all[i]) {
          sum_all[i] = 1;
          marked_.push_back(i);
        }
  }
}

void NeighborList::forget_idle_zero() {
  for (auto& s : block_state)
    if (s == IdleZero) s = Idle;
}

}  // namespace silo::sim
