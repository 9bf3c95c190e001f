#include "sim/particles.h"

namespace silo::sim {

void Particles::gather(const std::vector<std::int32_t>& order) {
  const std::size_t n = order.size();
  std::vector<double> tmp(n);
  for_each_scalar_array([&](std::vector<double>& a) {
    for (std::size_t k = 0; k < n; ++k) tmp[k] = a[order[k]];
    a.assign(tmp.begin(), tmp.end());
  });
  std::vector<std::int32_t> tag_new(n);
  for (std::size_t k = 0; k < n; ++k) tag_new[k] = tag[order[k]];
  tag.swap(tag_new);
  std::vector<std::uint8_t> wt(n);
  for (std::size_t k = 0; k < n; ++k) wt[k] = wall_touch[order[k]];
  wall_touch.swap(wt);
}

}  // namespace silo::sim
