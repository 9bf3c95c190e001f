#include "sim/checkpoint_io.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace silo::sim {
namespace {

// "silocp03": 02 had no checksum, 01 an unused protocol phase after the outlet flag.
constexpr std::uint64_t kMagic = kCheckpointMagic;

std::uint64_t fnv1a(const char* p, std::size_t n) { return checkpoint_body_checksum(p, n); }

template <class T>
void put(std::ostream& f, const T& v) { f.write(reinterpret_cast<const char*>(&v), sizeof v); }
template <class T>
void put_vec(std::ostream& f, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  put(f, n);
  f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
template <class T>
bool get(std::istream& f, T& v) { return static_cast<bool>(f.read(reinterpret_cast<char*>(&v), sizeof v)); }
template <class T>
bool get_vec(std::istream& f, std::vector<T>& v, std::uint64_t file_size) {
  std::uint64_t n = 0;
  if (!get(f, n) || n > file_size / sizeof(T)) return false;  // a corrupt length cannot exceed the file
  v.resize(n);
  return static_cast<bool>(f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))));
}

template <class F>
void each_vector(Checkpoint& c, F&& f) {
  f(c.tag);
  for (const CheckpointParticleField& field : kCheckpointParticleFields) f(c.*field.member);
  f(c.wall_history);
  f(c.pair_tag_a); f(c.pair_tag_b); f(c.pair_history); f(c.exit_tag); f(c.exit_time_s);
}

std::string joined_ids(const std::vector<std::string>& ids) {
  std::string s;
  for (const std::string& id : ids) s += (s.empty() ? "" : ",") + id;
  return s;
}

}  // namespace

// FNV-1a, 64 bit, over the bytes between the magic and the checksum: any flipped byte changes it.
std::uint64_t checkpoint_body_checksum(const char* p, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 0x100000001b3ULL;
  return h;
}

void write_checkpoint_binary(const std::string& path, const Checkpoint& cp) {
  // The body in memory first, so that its checksum can follow it.
  std::ostringstream body;
  put(body, cp.step);
  put(body, cp.time_s);
  put(body, static_cast<std::uint8_t>(cp.outlet_open));
  put(body, cp.rng_state);
  Checkpoint& c = const_cast<Checkpoint&>(cp);
  each_vector(c, [&](auto& v) { put_vec(body, v); });
  // The wall ids, comma-separated, after the arrays (only when named: a flat silo's file is as before).
  if (!cp.wall_ids.empty()) {
    const std::string ids = joined_ids(cp.wall_ids);
    put_vec(body, std::vector<char>(ids.begin(), ids.end()));
  }
  const std::string b = body.str();
  const std::uint64_t sum = fnv1a(b.data(), b.size());
  // A name of this process's own: runs sharing the cache may write the same packing at once.
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp);
    put(f, kMagic);
    f.write(b.data(), static_cast<std::streamsize>(b.size()));
    put(f, sum);
    f.flush();
    if (!f) {
      f.close();
      std::remove(tmp.c_str());
      throw std::runtime_error("write failed: " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

bool read_checkpoint_binary(const std::string& path, Checkpoint& cp, std::string* why) {
  auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  std::ifstream f(path, std::ios::binary);
  if (!f) return fail("absent");
  const std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (all.size() < 2 * sizeof(std::uint64_t)) return fail("too short (" + std::to_string(all.size()) + " bytes)");
  std::uint64_t magic = 0, sum = 0;
  std::memcpy(&magic, all.data(), sizeof magic);
  if (magic != kMagic) return fail("not a silocp03 file (an older silo's cache, or damaged)");
  const std::size_t body_size = all.size() - 2 * sizeof(std::uint64_t);
  std::memcpy(&sum, all.data() + sizeof magic + body_size, sizeof sum);
  if (fnv1a(all.data() + sizeof magic, body_size) != sum) return fail("checksum mismatch (damaged)");
  std::istringstream body(all.substr(sizeof magic, body_size));
  std::uint8_t open = 0;
  if (!get(body, cp.step) || !get(body, cp.time_s) || !get(body, open) || !get(body, cp.rng_state)) return fail("truncated header");
  cp.outlet_open = open != 0;
  bool ok = true;
  each_vector(cp, [&](auto& v) { ok = ok && get_vec(body, v, body_size); });
  if (!ok) return fail("truncated arrays");
  cp.wall_ids.clear();
  if (body.peek() != std::char_traits<char>::eof()) {
    std::vector<char> ids;
    if (!get_vec(body, ids, body_size)) return fail("truncated wall ids");
    std::string id;
    for (char ch : ids) {
      if (ch == ',') cp.wall_ids.push_back(id), id.clear();
      else id += ch;
    }
    cp.wall_ids.push_back(id);
  }
  return true;
}

}  // namespace silo::sim
