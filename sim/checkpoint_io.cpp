#include "sim/checkpoint_io.h"

#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <stdexcept>

namespace silo::sim {
namespace {

constexpr std::uint64_t kMagic = 0x73696c6f63703032ULL;  // "silocp02" (01 had an unused protocol phase after the outlet flag)

template <class T>
void put(std::ofstream& f, const T& v) { f.write(reinterpret_cast<const char*>(&v), sizeof v); }
template <class T>
void put_vec(std::ofstream& f, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  put(f, n);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
template <class T>
bool get(std::ifstream& f, T& v) { return static_cast<bool>(f.read(reinterpret_cast<char*>(&v), sizeof v)); }
template <class T>
bool get_vec(std::ifstream& f, std::vector<T>& v, std::uint64_t file_size) {
  std::uint64_t n = 0;
  if (!get(f, n) || n > file_size / sizeof(T)) return false;  // a corrupt length cannot exceed the file
  v.resize(n);
  return static_cast<bool>(f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))));
}

template <class F>
void each_vector(Checkpoint& c, F&& f) {
  f(c.tag); f(c.radius); f(c.x); f(c.y); f(c.z); f(c.vx); f(c.vy); f(c.vz); f(c.wx); f(c.wy); f(c.wz);
  f(c.fx); f(c.fy); f(c.fz); f(c.tx); f(c.ty); f(c.tz); f(c.wall_history);
  f(c.pair_tag_a); f(c.pair_tag_b); f(c.pair_history); f(c.exit_tag); f(c.exit_time_s);
}

}  // namespace

void write_checkpoint_binary(const std::string& path, const Checkpoint& cp) {
  // A name of this process's own: runs sharing the cache may write the same packing at once.
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp);
    put(f, kMagic);
    put(f, cp.step);
    put(f, cp.time_s);
    put(f, static_cast<std::uint8_t>(cp.outlet_open));
    put(f, cp.rng_state);
    Checkpoint& c = const_cast<Checkpoint&>(cp);
    each_vector(c, [&](auto& v) { put_vec(f, v); });
    if (!f) throw std::runtime_error("write failed: " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

bool read_checkpoint_binary(const std::string& path, Checkpoint& cp) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return false;
  std::uint64_t magic = 0;
  std::uint8_t open = 0;
  if (!get(f, magic) || magic != kMagic) return false;
  if (!get(f, cp.step) || !get(f, cp.time_s) || !get(f, open) || !get(f, cp.rng_state)) return false;
  cp.outlet_open = open != 0;
  bool ok = true;
  each_vector(cp, [&](auto& v) { ok = ok && get_vec(f, v, file_size); });
  return ok && cp.x.size() == cp.tag.size();
}

}  // namespace silo::sim
