#include "render/png_encode.h"

#include <zlib.h>  // crc32

#include <algorithm>
#include <array>
#include <cstring>
#include <queue>

namespace silo::render {

// Adler-32 (RFC 1950 8.2): s1 = 1 + sum of the bytes d_p, s2 = sum of s1 after each byte, mod 65521;
// over n bytes s2 grows by n s1 + sum_p (n - p) d_p. Computed in 32 lanes (byte p = 32 j + k goes to
// lane k) so that the loop vectorises (zlib's byte-at-a-time loop took a third of the encoder):
// a_k = sum_j d_jk and b_k = sum_j (J - j) d_jk (b_k += a_k after each row of 32), and then
// sum_p (n - p) d_p = 32 sum_k b_k - sum_k k a_k. J <= 2048 rows keep b_k below 2^32.
std::uint32_t adler32_lanes(const std::uint8_t* d, std::size_t size) {
  constexpr std::uint64_t kMod = 65521;
  constexpr std::size_t kLanes = 32, kRows = 2048;
  std::uint64_t s1 = 1, s2 = 0;
  std::size_t at = 0;
  while (size - at >= kLanes) {
    const std::size_t rows = std::min(kRows, (size - at) / kLanes);
    std::uint32_t a[kLanes] = {}, b[kLanes] = {};
    for (std::size_t j = 0; j < rows; ++j) {
      const std::uint8_t* q = d + at + j * kLanes;
      for (std::size_t k = 0; k < kLanes; ++k) {
        a[k] += q[k];
        b[k] += a[k];
      }
    }
    std::uint64_t sum_a = 0, sum_b = 0, sum_ka = 0;
    for (std::size_t k = 0; k < kLanes; ++k) {
      sum_a += a[k];
      sum_b += b[k];
      sum_ka += k * a[k];
    }
    const std::uint64_t n = rows * kLanes;
    s2 = (s2 + n * s1 + kLanes * sum_b - sum_ka) % kMod;
    s1 = (s1 + sum_a) % kMod;
    at += n;
  }
  for (; at < size; ++at) {  // the last bytes
    s1 = (s1 + d[at]) % kMod;
    s2 = (s2 + s1) % kMod;
  }
  return static_cast<std::uint32_t>((s2 << 16) | s1);
}

namespace {

// ---------------------------------------------------------------------------------------------
// Bits, least significant first (RFC 1951 3.1.1), four bytes at a time into out from out->size() on
// (every put is at most 16 bits, so the 64-bit accumulator never holds more than 47).
struct BitWriter {
  std::vector<std::uint8_t>* out;
  std::size_t pos;
  std::uint64_t acc = 0;
  int n = 0;
  explicit BitWriter(std::vector<std::uint8_t>* o) : out(o), pos(o->size()) {}
  void put(std::uint32_t bits, int count) {
    acc |= static_cast<std::uint64_t>(bits) << n;
    n += count;
    if (n >= 32) {
      if (pos + 4 > out->size()) out->resize(std::max<std::size_t>(2 * out->size(), pos + 4096));
      const std::uint32_t word = static_cast<std::uint32_t>(acc);
      for (int k = 0; k < 4; ++k) (*out)[pos + k] = static_cast<std::uint8_t>(word >> (8 * k));
      pos += 4;
      acc >>= 32;
      n -= 32;
    }
  }
  // The last bits (padded with zeros to a byte); out ends at them.
  void flush() {
    out->resize(pos);
    for (; n > 0; n -= 8, acc >>= 8) out->push_back(static_cast<std::uint8_t>(acc));
    acc = 0;
    n = 0;
    pos = out->size();
  }
};

// Length codes 257..285 and distance codes 0..29: base values and extra bits (RFC 1951 3.2.5).
constexpr int kLenBase[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr int kLenExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr int kDistBase[30] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025, 1537, 2049, 3073,
                               4097, 6145, 8193, 12289, 16385, 24577};
constexpr int kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

// Index into kLenBase of a match length 3..258 (the symbol is 257 + it), from a table.
int length_code(int len) {
  static const std::array<std::uint8_t, 259> table = [] {
    std::array<std::uint8_t, 259> t{};
    for (int l = 3; l <= 258; ++l) {
      int c = 28;
      while (kLenBase[c] > l) --c;
      t[l] = static_cast<std::uint8_t>(c);
    }
    return t;
  }();
  return table[len];
}
int distance_code(int dist) {
  int c = 29;
  while (kDistBase[c] > dist) --c;
  return c;
}

// Code lengths of a Huffman code for the counts, none longer than max_bits (counts of 0 get no
// code). Built by merging the two rarest (ties by index, so the result is deterministic); while the
// longest code is too long, the counts are halved (rounded up) and the code built again.
std::vector<int> code_lengths(std::vector<std::uint64_t> count, int max_bits) {
  const int n = static_cast<int>(count.size());
  std::vector<int> len(n, 0);
  for (;;) {
    using Node = std::pair<std::uint64_t, int>;  // (weight, id)
    std::priority_queue<Node, std::vector<Node>, std::greater<Node>> q;
    std::vector<int> parent;
    for (int s = 0; s < n; ++s)
      if (count[s] > 0) {
        q.push({count[s], static_cast<int>(parent.size())});
        parent.push_back(-1);
      }
    std::vector<int> leaf_of_symbol(n, -1);
    for (int s = 0, k = 0; s < n; ++s)
      if (count[s] > 0) leaf_of_symbol[s] = k++;
    const int leaves = static_cast<int>(parent.size());
    if (leaves == 1) {  // one symbol still needs a 1-bit code
      for (int s = 0; s < n; ++s) len[s] = count[s] > 0 ? 1 : 0;
      return len;
    }
    while (q.size() > 1) {
      const Node a = q.top(); q.pop();
      const Node b = q.top(); q.pop();
      const int id = static_cast<int>(parent.size());
      parent.push_back(-1);
      parent[a.second] = id;
      parent[b.second] = id;
      q.push({a.first + b.first, id});
    }
    int longest = 0;
    for (int s = 0; s < n; ++s) {
      len[s] = 0;
      if (leaf_of_symbol[s] < 0) continue;
      for (int v = leaf_of_symbol[s]; parent[v] >= 0; v = parent[v]) ++len[s];
      longest = std::max(longest, len[s]);
    }
    (void)leaves;
    if (longest <= max_bits) return len;
    for (auto& c : count)
      if (c > 0) c = (c + 1) / 2;
  }
}

// Canonical codes from lengths (RFC 1951 3.2.2), bit-reversed for the LSB-first writer.
std::vector<std::uint32_t> canonical_codes(const std::vector<int>& len) {
  int max_len = 0;
  for (int l : len) max_len = std::max(max_len, l);
  std::vector<int> bl_count(max_len + 1, 0), next(max_len + 2, 0);
  for (int l : len)
    if (l) ++bl_count[l];
  int code = 0;
  for (int bits = 1; bits <= max_len; ++bits) {
    code = (code + bl_count[bits - 1]) << 1;
    next[bits] = code;
  }
  std::vector<std::uint32_t> out(len.size(), 0);
  for (std::size_t s = 0; s < len.size(); ++s) {
    if (!len[s]) continue;
    std::uint32_t c = static_cast<std::uint32_t>(next[len[s]]++), r = 0;
    for (int b = 0; b < len[s]; ++b) r |= ((c >> b) & 1u) << (len[s] - 1 - b);
    out[s] = r;
  }
  return out;
}

// Length of the common run of a[0..] and b[0..], at most max.
inline int match_length(const std::uint8_t* a, const std::uint8_t* b, int max) {
  int n = 0;
  while (n + 8 <= max) {
    std::uint64_t x, y;
    std::memcpy(&x, a + n, 8);
    std::memcpy(&y, b + n, 8);
    if (x != y) return n + (__builtin_ctzll(x ^ y) >> 3);
    n += 8;
  }
  while (n < max && a[n] == b[n]) ++n;
  return n;
}

// A token: a literal byte (dist 0) or a match (length 3..258, distance 1..32768).
struct Token {
  std::uint16_t len_or_byte;
  std::uint16_t dist;
};

// One dynamic-Huffman deflate block of the tokens (RFC 1951 3.2.7), final or not.
void write_block(const Token* tokens, std::size_t nt, std::size_t stride, bool final, BitWriter& w) {
  // Only two distances occur: their codes once.
  const int dist_code_3 = distance_code(3), dist_code_row = distance_code(static_cast<int>(std::min<std::size_t>(stride, 32768)));
  auto dist_code_of = [&](int dist) { return dist == 3 ? dist_code_3 : dist_code_row; };
  // Counts and codes. Two distance codes at least, and a literal beside the end of block, so that
  // every tree has two leaves (some decoders refuse a one-code tree).
  std::vector<std::uint64_t> lit_count(286, 0), dist_count(30, 0);
  for (std::size_t k = 0; k < nt; ++k) {
    const Token& t = tokens[k];
    if (t.dist == 0) {
      ++lit_count[t.len_or_byte];
    } else {
      ++lit_count[257 + length_code(t.len_or_byte)];
      ++dist_count[dist_code_of(t.dist)];
    }
  }
  lit_count[256] = 1;
  if (lit_count[0] == 0) lit_count[0] = 1;
  for (int c : {0, 1})
    if (dist_count[c] == 0) dist_count[c] = 1;
  const std::vector<int> lit_len = code_lengths(lit_count, 15), dist_len = code_lengths(dist_count, 15);
  const std::vector<std::uint32_t> lit_code = canonical_codes(lit_len), dist_code = canonical_codes(dist_len);
  int nlit = 286, ndist = 30;
  while (nlit > 257 && lit_len[nlit - 1] == 0) --nlit;
  while (ndist > 1 && dist_len[ndist - 1] == 0) --ndist;
  // The code lengths themselves, sent with the code-length code (symbols 0..15 only, no repeats).
  std::vector<std::uint64_t> cl_count(19, 0);
  for (int s = 0; s < nlit; ++s) ++cl_count[lit_len[s]];
  for (int s = 0; s < ndist; ++s) ++cl_count[dist_len[s]];
  if (std::count_if(cl_count.begin(), cl_count.end(), [](std::uint64_t c) { return c > 0; }) < 2)
    cl_count[cl_count[0] ? 1 : 0] = 1;
  const std::vector<int> cl_len = code_lengths(cl_count, 7);
  const std::vector<std::uint32_t> cl_code = canonical_codes(cl_len);
  static constexpr int kClOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  int nclen = 19;
  while (nclen > 4 && cl_len[kClOrder[nclen - 1]] == 0) --nclen;

  w.put(final ? 1 : 0, 1);  // BFINAL
  w.put(2, 2);              // BTYPE = dynamic Huffman
  w.put(static_cast<std::uint32_t>(nlit - 257), 5);
  w.put(static_cast<std::uint32_t>(ndist - 1), 5);
  w.put(static_cast<std::uint32_t>(nclen - 4), 4);
  for (int k = 0; k < nclen; ++k) w.put(static_cast<std::uint32_t>(cl_len[kClOrder[k]]), 3);
  for (int s = 0; s < nlit; ++s) w.put(cl_code[lit_len[s]], cl_len[lit_len[s]]);
  for (int s = 0; s < ndist; ++s) w.put(cl_code[dist_len[s]], cl_len[dist_len[s]]);
  for (std::size_t k = 0; k < nt; ++k) {
    const Token& t = tokens[k];
    if (t.dist == 0) {
      w.put(lit_code[t.len_or_byte], lit_len[t.len_or_byte]);
      continue;
    }
    const int lc = length_code(t.len_or_byte), dc = dist_code_of(t.dist);
    w.put(lit_code[257 + lc], lit_len[257 + lc]);
    if (kLenExtra[lc]) w.put(static_cast<std::uint32_t>(t.len_or_byte - kLenBase[lc]), kLenExtra[lc]);
    w.put(dist_code[dc], dist_len[dc]);
    if (kDistExtra[dc]) w.put(static_cast<std::uint32_t>(t.dist - kDistBase[dc]), kDistExtra[dc]);
  }
  w.put(lit_code[256], lit_len[256]);  // end of block
}

// The zlib stream (RFC 1950: header, deflate blocks, Adler-32) of data, appended to out. A block
// covers about kBlockBytes of input (its own Huffman codes; the token buffer stays bounded; matches
// reach back into the previous block, as deflate allows).
void zlib_compress(const std::vector<std::uint8_t>& data, std::size_t stride, std::vector<std::uint8_t>* out) {
  constexpr std::size_t kBlockBytes = std::size_t{1} << 20;
  thread_local std::vector<Token> tokens;  // kept between frames (no fresh pages), at most one per byte
  if (tokens.size() < kBlockBytes) tokens.resize(kBlockBytes);
  out->push_back(0x78);  // CMF: deflate, 32 K window
  out->push_back(0x01);  // FLG: fastest, (0x7801 % 31 == 0)
  BitWriter w(out);
  const std::uint8_t* d = data.data();
  const std::size_t n = data.size();
  std::size_t p = 0;
  do {
    // Tokens: at each position the longer of the matches at distance 3 and at one row (stride).
    const std::size_t block_end = std::min(n, p + kBlockBytes);
    std::size_t nt = 0;
    while (p < block_end) {
      const int max = static_cast<int>(std::min<std::size_t>(258, n - p));
      int best = 0, best_dist = 0;
      if (p >= 3 && max >= 3) {
        best = match_length(d + p, d + p - 3, max);
        best_dist = 3;
      }
      if (p >= stride && stride <= 32768 && max >= 3) {
        const int l = match_length(d + p, d + p - stride, max);
        if (l > best) {
          best = l;
          best_dist = static_cast<int>(stride);
        }
      }
      if (best >= 3) {
        tokens[nt++] = {static_cast<std::uint16_t>(best), static_cast<std::uint16_t>(best_dist)};
        p += static_cast<std::size_t>(best);
      } else {
        tokens[nt++] = {d[p], 0};
        ++p;
      }
    }
    write_block(tokens.data(), nt, stride, p >= n, w);
  } while (p < n);
  w.flush();
  const std::uint32_t a = adler32_lanes(data.data(), data.size());
  for (int s = 24; s >= 0; s -= 8) out->push_back(static_cast<std::uint8_t>(a >> s));
}

void put_u32(std::vector<std::uint8_t>* out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out->push_back(static_cast<std::uint8_t>(v >> s));
}

// One chunk: length, type, data, CRC-32 of type and data.
void put_chunk(std::vector<std::uint8_t>* out, const char type[4], const std::uint8_t* data, std::size_t size) {
  put_u32(out, static_cast<std::uint32_t>(size));
  const std::size_t at = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), data, data + size);
  const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0L, out->data() + at, static_cast<uInt>(size + 4)));
  put_u32(out, crc);
}

}  // namespace

void encode_png_rgb(const RgbImage& img, std::vector<std::uint8_t>* out) {
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  out->insert(out->end(), kSignature, kSignature + 8);
  std::vector<std::uint8_t> ihdr;
  put_u32(&ihdr, static_cast<std::uint32_t>(img.width));
  put_u32(&ihdr, static_cast<std::uint32_t>(img.height));
  for (std::uint8_t b : {8, 2, 0, 0, 0}) ihdr.push_back(b);  // 8-bit RGB, deflate, adaptive filters, no interlace
  put_chunk(out, "IHDR", ihdr.data(), ihdr.size());
  // The scanlines, each after its filter byte 0 (none); the buffers are kept between frames.
  const std::size_t row = static_cast<std::size_t>(img.width) * 3, stride = row + 1;
  thread_local std::vector<std::uint8_t> raw, z;
  raw.resize(stride * static_cast<std::size_t>(img.height));
  for (int j = 0; j < img.height; ++j) {
    raw[j * stride] = 0;
    std::memcpy(raw.data() + j * stride + 1, img.at(0, j), row);
  }
  z.clear();
  zlib_compress(raw, stride, &z);
  put_chunk(out, "IDAT", z.data(), z.size());
  put_chunk(out, "IEND", nullptr, 0);
}

}  // namespace silo::render
