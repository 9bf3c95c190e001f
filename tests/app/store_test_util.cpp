#include "store_test_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <limits>

namespace silo::store::test {

ScratchDir::ScratchDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : "store";
  dir_ = std::filesystem::temp_directory_path() / ("silo_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

namespace {
// splitmix64: a tiny, fixed generator so the data is the same on every machine.
std::uint64_t next(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

std::vector<double> awkward_doubles(std::size_t n, std::uint64_t seed) {
  using L = std::numeric_limits<double>;
  const double specials[] = {L::quiet_NaN(), -0.0, L::denorm_min(), L::max(), -L::max(), L::infinity(), L::epsilon()};
  std::vector<double> v(n);
  std::uint64_t s = seed;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t r = next(s);
    // Mostly ordinary numbers with full 53-bit mantissas, every 11th a special value.
    v[i] = (i % 11 == 5) ? specials[r % 7] : (static_cast<double>(r >> 11) * 0x1.0p-53 - 0.5) * 1e3;
  }
  return v;
}

std::vector<std::int32_t> awkward_ints(std::size_t n, std::uint64_t seed) {
  std::vector<std::int32_t> v(n);
  std::uint64_t s = seed;
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::int32_t>(static_cast<std::uint32_t>(next(s)));
  if (n > 1) v[0] = std::numeric_limits<std::int32_t>::min(), v[1] = std::numeric_limits<std::int32_t>::max();
  return v;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

sim::Snapshot make_snapshot(std::size_t n, std::uint64_t seed) {
  sim::Snapshot s;
  s.time_s = 1.25 + static_cast<double>(seed);
  s.step = static_cast<std::int64_t>(12500 + seed);
  s.outlet_open = seed % 2 == 1;
  s.discharged = static_cast<std::int64_t>(seed * 3);
  s.tag = awkward_ints(n, seed);
  s.x = awkward_doubles(n, seed + 1), s.y = awkward_doubles(n, seed + 2), s.z = awkward_doubles(n, seed + 3);
  s.vx = awkward_doubles(n, seed + 4), s.vy = awkward_doubles(n, seed + 5), s.vz = awkward_doubles(n, seed + 6);
  s.radius = awkward_doubles(n, seed + 7);
  return s;
}

sim::Checkpoint make_checkpoint(std::size_t n, std::size_t pairs, std::size_t exits, std::uint64_t seed) {
  sim::Checkpoint c;
  c.step = 1234567890123LL + static_cast<std::int64_t>(seed);
  c.time_s = 0.1 + 0.2;  // 0.30000000000000004: not representable in decimal exactly
  c.outlet_open = true;
  c.rng_state = std::numeric_limits<std::uint64_t>::max() - seed;  // needs the full unsigned range
  c.tag = awkward_ints(n, seed);
  std::uint64_t k = seed * 100;
  for (const sim::CheckpointParticleField& field : sim::kCheckpointParticleFields) c.*field.member = awkward_doubles(n, ++k);
  c.wall_history = awkward_doubles(n * 5 * 3, ++k);
  c.pair_tag_a = awkward_ints(pairs, ++k);
  c.pair_tag_b = awkward_ints(pairs, ++k);
  c.pair_history = awkward_doubles(pairs * 3, ++k);
  c.exit_tag = awkward_ints(exits, ++k);
  c.exit_time_s = awkward_doubles(exits, ++k);
  return c;
}

std::string checkpoint_difference(const sim::Checkpoint& a, const sim::Checkpoint& b) {
  if (a.step != b.step) return "step";
  if (std::bit_cast<std::uint64_t>(a.time_s) != std::bit_cast<std::uint64_t>(b.time_s)) return "time_s";
  if (a.outlet_open != b.outlet_open) return "outlet_open";
  if (a.rng_state != b.rng_state) return "rng_state";
  if (a.tag != b.tag) return "tag";
  if (a.pair_tag_a != b.pair_tag_a) return "pair_tag_a";
  if (a.pair_tag_b != b.pair_tag_b) return "pair_tag_b";
  if (a.exit_tag != b.exit_tag) return "exit_tag";
  if (a.wall_ids != b.wall_ids) return "wall_ids";
  for (const sim::CheckpointParticleField& field : sim::kCheckpointParticleFields)
    if (!bitwise_equal(a.*field.member, b.*field.member)) return field.name;
  const std::pair<const char*, std::vector<double> sim::Checkpoint::*> reals[] = {
      {"wall_history", &sim::Checkpoint::wall_history}, {"pair_history", &sim::Checkpoint::pair_history},
      {"exit_time_s", &sim::Checkpoint::exit_time_s}};
  for (const auto& [name, member] : reals)
    if (!bitwise_equal(a.*member, b.*member)) return name;
  return "";
}

std::string snapshot_difference(const sim::Snapshot& a, const sim::Snapshot& b) {
  if (std::bit_cast<std::uint64_t>(a.time_s) != std::bit_cast<std::uint64_t>(b.time_s)) return "time_s";
  if (a.step != b.step) return "step";
  if (a.outlet_open != b.outlet_open) return "outlet_open";
  if (a.discharged != b.discharged) return "discharged";
  if (a.tag != b.tag) return "tag";
  const std::pair<const char*, std::vector<double> sim::Snapshot::*> reals[] = {
      {"x", &sim::Snapshot::x},   {"y", &sim::Snapshot::y},   {"z", &sim::Snapshot::z},          {"vx", &sim::Snapshot::vx},
      {"vy", &sim::Snapshot::vy}, {"vz", &sim::Snapshot::vz}, {"radius", &sim::Snapshot::radius}};
  for (const auto& [name, member] : reals)
    if (!bitwise_equal(a.*member, b.*member)) return name;
  return "";
}

}  // namespace silo::store::test
