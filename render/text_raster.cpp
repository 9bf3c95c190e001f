#include "render/text_raster.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace silo::render {
namespace {

// The fonts (DejaVu Sans regular and bold, Debian's fonts-dejavu-core).
const char* const kFontFiles[2] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                   "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"};

// One rendered glyph: coverage rows top to bottom, the bitmap's offset from the pen on the baseline
// (left, top: up from the baseline), and the advance in whole pixels.
struct Glyph {
  int width = 0, rows = 0, left = 0, top = 0, advance = 0;
  std::vector<std::uint8_t> coverage;
};

struct Ink {
  int u0, v0, u1, v1;  // px: left, bottom (below the baseline < 0), right, top
};

struct FaceMetrics {
  int ascender = 0, descender = 0;  // px, descender <= 0
};

std::uint64_t glyph_key(bool bold, int size, char32_t cp) {
  return (static_cast<std::uint64_t>(bold) << 63) | (static_cast<std::uint64_t>(size) << 32) | cp;
}

// Canvas pixel of the local pixel cell (u, v) (u along the text, v up from it) turned by quarter turns q.
inline void to_canvas(int q, int X, int Y, int u, int v, int* i, int* j) {
  switch (q) {
    case 0: *i = X + u; *j = Y + v; break;
    case 1: *i = X - v - 1; *j = Y + u; break;
    case 2: *i = X - u - 1; *j = Y - v - 1; break;
    default: *i = X + v; *j = Y - u - 1; break;
  }
}

inline void blend(Canvas* c, int i, int j, Rgb8 ink, unsigned a) {
  std::uint8_t* p = c->rgb.data() + (static_cast<std::size_t>(j) * c->width + i) * 3;
  const int k[3] = {ink.r, ink.g, ink.b};
  for (int ch = 0; ch < 3; ++ch) {
    const int bg = p[ch];
    p[ch] = static_cast<std::uint8_t>(bg + ((k[ch] - bg) * static_cast<int>(a) + (k[ch] >= bg ? 127 : -127)) / 255);
  }
}

}  // namespace

std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    // Continuation bytes after the lead: 0 (ASCII), 1 (110xxxxx), 2 (1110xxxx), 3 (11110xxx).
    const int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    bool ok = n >= 0 && i + static_cast<std::size_t>(n) < s.size();
    char32_t cp = ok ? (n == 0 ? c : (c & (0x3F >> n))) : 0;
    for (int k = 1; ok && k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) ok = false;
      else cp = (cp << 6) | (d & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? n + 1 : 1;
  }
  return out;
}

struct TextRasterizer::Impl {
  FT_Library lib = nullptr;
  FT_Face face[2] = {nullptr, nullptr};  // regular, bold
  int face_size[2] = {0, 0};              // pixel size the face is set to now
  std::unordered_map<std::uint64_t, Glyph> glyphs;
  std::map<std::pair<bool, int>, FaceMetrics> metrics;

  FT_Face sized(bool bold, int size) {
    FT_Face f = face[bold];
    if (face_size[bold] != size) {
      if (FT_Set_Pixel_Sizes(f, 0, static_cast<FT_UInt>(size)) != 0)
        throw std::runtime_error("FreeType: cannot set a " + std::to_string(size) + " px font size");
      face_size[bold] = size;
    }
    return f;
  }

  const FaceMetrics& line_metrics(bool bold, int size) {
    auto it = metrics.find({bold, size});
    if (it != metrics.end()) return it->second;
    FT_Face f = sized(bold, size);
    FaceMetrics m;
    m.ascender = static_cast<int>(std::lround(f->size->metrics.ascender / 64.0));
    m.descender = static_cast<int>(std::lround(f->size->metrics.descender / 64.0));
    return metrics.emplace(std::make_pair(bold, size), m).first->second;
  }

  const Glyph& glyph(bool bold, int size, char32_t cp) {
    const std::uint64_t key = glyph_key(bold, size, cp);
    auto it = glyphs.find(key);
    if (it != glyphs.end()) return it->second;
    FT_Face f = sized(bold, size);
    Glyph g;
    if (FT_Load_Char(f, cp, FT_LOAD_RENDER) == 0) {
      const FT_GlyphSlot s = f->glyph;
      g.width = static_cast<int>(s->bitmap.width);
      g.rows = static_cast<int>(s->bitmap.rows);
      g.left = s->bitmap_left;
      g.top = s->bitmap_top;
      g.advance = static_cast<int>(std::lround(s->advance.x / 64.0));
      g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
      for (int r = 0; r < g.rows; ++r)
        std::copy_n(s->bitmap.buffer + static_cast<std::ptrdiff_t>(r) * s->bitmap.pitch, g.width,
                    g.coverage.data() + static_cast<std::size_t>(r) * g.width);
    }
    return glyphs.emplace(key, std::move(g)).first->second;
  }

  // The string's ink box relative to the pen start on the baseline.
  Ink ink_box(const std::vector<char32_t>& cps, bool bold, int size) {
    Ink b{0, 0, 0, 0};
    bool any = false;
    int pen = 0;
    for (char32_t cp : cps) {
      const Glyph& g = glyph(bold, size, cp);
      if (g.width > 0 && g.rows > 0) {
        const int u0 = pen + g.left, u1 = u0 + g.width, v1 = g.top, v0 = g.top - g.rows;
        if (!any) b = {u0, v0, u1, v1};
        b = {std::min(b.u0, u0), std::min(b.v0, v0), std::max(b.u1, u1), std::max(b.v1, v1)};
        any = true;
      }
      pen += g.advance;
    }
    if (!any) b = {0, 0, pen, 0};
    return b;
  }
};

TextRasterizer::TextRasterizer() : impl_(std::make_unique<Impl>()) {
  const std::string paths[2] = {kFontFiles[0], kFontFiles[1]};
  if (!std::filesystem::exists(paths[0]) || !std::filesystem::exists(paths[1]))
    throw std::runtime_error("no font for frame labels: DejaVu Sans not found under /usr/share/fonts/truetype/dejavu "
                             "(apt-get install fonts-dejavu-core)");
  if (FT_Init_FreeType(&impl_->lib) != 0) throw std::runtime_error("FreeType: cannot initialise the library");
  for (int b = 0; b < 2; ++b)
    if (FT_New_Face(impl_->lib, paths[b].c_str(), 0, &impl_->face[b]) != 0) {
      FT_Done_FreeType(impl_->lib);
      throw std::runtime_error("FreeType: cannot open the font " + paths[b]);
    }
}

TextRasterizer::~TextRasterizer() {
  for (FT_Face f : impl_->face)
    if (f) FT_Done_Face(f);
  if (impl_->lib) FT_Done_FreeType(impl_->lib);
}

std::size_t TextRasterizer::cached_glyphs() const { return impl_->glyphs.size(); }

namespace {
int font_size_px(double size_px) { return std::max(6, static_cast<int>(std::lround(size_px))); }
}  // namespace

void TextRasterizer::draw(const TextItem& t, Canvas* canvas) {
  if (t.text.empty() || canvas->width <= 0 || canvas->height <= 0) return;
  const int size = font_size_px(t.size_px);
  const std::vector<char32_t> cps = decode_utf8(t.text);
  const FaceMetrics& m = impl_->line_metrics(t.bold, size);
  const Ink ink = impl_->ink_box(cps, t.bold, size);
  const int width = ink.u1 - ink.u0;
  // Local frame: u along the text from its pen start, v up from its baseline; the anchor is (0, 0).
  const int u_start = -ink.u0 + (t.halign == HAlign::Left ? 0 : (t.halign == HAlign::Center ? -width / 2 : -width));
  const int v_base = t.valign == VAlign::Bottom ? -ink.v0
                     : t.valign == VAlign::Top  ? -ink.v1
                                                : -static_cast<int>(std::floor(0.5 * (ink.v0 + ink.v1)));
  const int q = ((static_cast<int>(std::lround(t.angle_deg / 90.0)) % 4) + 4) % 4;
  const int X = static_cast<int>(std::lround(t.x)), Y = static_cast<int>(std::lround(t.y));
  auto in_canvas = [&](int i, int j) { return i >= 0 && j >= 0 && i < canvas->width && j < canvas->height; };
  if (t.background) {
    // A white box at 70 % opacity: out = bg + (255 - bg) * 0.7.
    const int pad = static_cast<int>(std::lround(0.15 * size));
    for (int v = v_base + m.descender - pad; v < v_base + m.ascender + pad; ++v)
      for (int u = u_start - pad; u < u_start + width + pad; ++u) {
        int i, j;
        to_canvas(q, X, Y, u, v, &i, &j);
        if (in_canvas(i, j)) blend(canvas, i, j, {255, 255, 255}, 179);
      }
  }
  int pen = u_start;
  for (char32_t cp : cps) {
    const Glyph& g = impl_->glyph(t.bold, size, cp);
    for (int r = 0; r < g.rows; ++r) {
      const int v = v_base + g.top - r - 1;  // the bitmap's row r covers [v, v + 1) above the baseline
      const std::uint8_t* row = g.coverage.data() + static_cast<std::size_t>(r) * g.width;
      for (int c = 0; c < g.width; ++c) {
        if (row[c] == 0) continue;
        int i, j;
        to_canvas(q, X, Y, pen + g.left + c, v, &i, &j);
        if (in_canvas(i, j)) blend(canvas, i, j, t.color, row[c]);
      }
    }
    pen += g.advance;
  }
}

void TextRasterizer::draw(const std::vector<TextItem>& items, Canvas* canvas) {
  for (const TextItem& t : items) draw(t, canvas);
}

}  // namespace silo::render
