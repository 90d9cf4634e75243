// Builds GLUT's bitmap fonts' glyphs (bitmap_fonts.cpp) at build time: each character of each
// of the seven fonts drawn from a DejaVu outline (Sans for Helvetica, Serif for Times Roman, Sans
// Mono for the fixed fonts) by Facet's area-coverage rasterizer into the cell GLUT gives it —
// its advance wide and the font's height tall, the baseline `descent` rows up — and made
// one-bit.
//
// The outline is scaled so that its capitals are the font's cap height; across, to the
// character's advance, within a quarter of that scale either way (a wider change would distort
// it: the rest is left as margin), and narrower where its ink would not fit the cell; ink past
// the cell's top or bottom (an underscore below a small font's descent) is moved in by whole
// rows. Small bitmaps of an unhinted outline lose or double their
// thin stems where those fall across pixel boundaries, so each glyph is drawn at eight
// sub-pixel shifts across and the one whose coverage is most nearly all 0 or all 1 is kept; a
// pixel is lit where it is at least half covered.
//
//   facet_glut_bitmap_font_generator FONT_DIR OUT.cpp
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include "bitmap_font_metrics.hpp"
#include "facet/core/error.hpp"
#include "facet/raster/area_coverage.hpp"
#include "facet/raster/outline_font.hpp"

namespace {

using facet::glut::BitmapFontMetrics;
using facet::raster::OutlineFont;

// Characters GLUT's fonts leave blank (their advance is the space's): the C0 and C1 controls
// and DEL.
bool blank(int c) {
  return c < 32 || (c >= 127 && c < 160);
}

struct Coverage {
  int width = 0, height = 0;
  std::vector<float> values;  // row 0 at the bottom

  float at(int x, int y) const { return values[static_cast<std::size_t>(y * width + x)]; }
  double crispness() const {
    double sum = 0;
    for (float v : values) sum += (v - 0.5) * (v - 0.5);
    return sum;
  }
};

Coverage draw(const facet::raster::Path& outline, const glm::dmat3& to_cell, int width,
              int height) {
  Coverage c{width, height, std::vector<float>(static_cast<std::size_t>(width * height), 0.0f)};
  facet::raster::fill_area_coverage(outline.transformed(to_cell), facet::raster::FillRule::kNonZero,
                                    width, height, [&](const facet::raster::CoverageRun& run) {
                                      for (int x = run.x0; x < run.x1; ++x)
                                        c.values[static_cast<std::size_t>(run.y * width + x)] =
                                            run.value(x - run.x0);
                                    });
  return c;
}

// A pixel at least half covered, or a thin stroke's: at least a quarter covered and no less
// than both its neighbours across (a stem's ridge) or both above and below (a bar's).
bool lit(const Coverage& c, int x, int y) {
  const float v = c.at(x, y);
  if (v >= 0.5f) return true;
  if (v < 0.25f) return false;
  auto value = [&](int i, int j) {
    return i < 0 || j < 0 || i >= c.width || j >= c.height ? 0.0f : c.at(i, j);
  };
  return (v >= value(x - 1, y) && v >= value(x + 1, y)) ||
         (v >= value(x, y - 1) && v >= value(x, y + 1));
}

// The glyph's rows, bottom to top, each (width + 7)/8 bytes, the leftmost pixel the high bit:
// glBitmap's layout with GL_UNPACK_ALIGNMENT 1.
std::vector<unsigned char> glyph_rows(const OutlineFont& font, const BitmapFontMetrics& m, int c) {
  const int width = m.widths[static_cast<std::size_t>(c)];
  const int stride = (width + 7) / 8;
  std::vector<unsigned char> rows(static_cast<std::size_t>(stride * m.height), 0);
  if (blank(c) || width == 0) return rows;
  const facet::raster::Glyph& g = font.glyph(static_cast<char32_t>(c));  // Latin-1 is Unicode
  const double sy = m.cap_height / font.metrics().cap_height;
  double sx = g.advance > 0 ? std::clamp(width / g.advance, 0.75 * sy, 1.25 * sy) : sy;
  const facet::raster::Bounds ink = g.outline.bounds();
  if (ink.empty()) return rows;
  // Ink wider than the cell is narrowed to it; ink past a side is moved in, and ink above or
  // below the cell (an underscore beneath a small font's descent) moved in by whole rows.
  sx = std::min(sx, width / (ink.max.x - ink.min.x));
  double left = (width - g.advance * sx) / 2;
  left += std::max(0.0, -(left + ink.min.x * sx));
  left -= std::max(0.0, left + ink.max.x * sx - width);
  double base = m.descent;
  base += std::max(0.0, std::ceil(-(base + ink.min.y * sy)));
  base -= std::max(0.0, std::ceil(base + ink.max.y * sy - m.height));
  Coverage best;
  for (int shift = -4; shift < 4; ++shift) {
    // Column-major: x' = sx·x + left + shift/8, y' = sy·y + base.
    const glm::dmat3 to_cell(sx, 0, 0, 0, sy, 0, left + shift / 8.0, base, 1);
    Coverage cov = draw(g.outline, to_cell, width, m.height);
    if (best.values.empty() || cov.crispness() > best.crispness()) best = std::move(cov);
  }
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (lit(best, x, y))
        rows[static_cast<std::size_t>(y * stride + x / 8)] |=
            static_cast<unsigned char>(0x80 >> (x % 8));
    }
  }
  return rows;
}

void write(std::ostream& out, const std::string& font_dir) {
  out << "// Generated by facet_glut_bitmap_font_generator (bitmap_font_generator.cpp) from the\n"
         "// DejaVu fonts: GLUT's bitmap fonts' glyphs, rows bottom to top.\n"
         "#include <cstdint>\n\n"
         "namespace facet::glut::detail {\n\n"
         "extern const std::uint8_t kBitmapGlyphBytes[];\n"
         "extern const std::uint32_t kBitmapGlyphOffsets[7][256];\n\n"
         "const std::uint8_t kBitmapGlyphBytes[] = {\n";
  // Blank glyphs share a block of zeros, as large as any glyph's rows.
  constexpr std::uint32_t kBlank = 128;
  out << "    // blank\n   ";
  for (std::uint32_t i = 0; i < kBlank; ++i) out << " 0,";
  out << "\n";
  std::vector<std::vector<std::uint32_t>> offsets;
  std::uint32_t offset = kBlank;
  for (const BitmapFontMetrics& m : facet::glut::kBitmapFontMetrics) {
    const auto font = OutlineFont::load(font_dir + "/" + m.outline_font);
    std::vector<std::uint32_t>& font_offsets = offsets.emplace_back();
    out << "    // " << m.name << "\n";
    for (int c = 0; c < 256; ++c) {
      const std::vector<unsigned char> rows = glyph_rows(*font, m, c);
      if (std::all_of(rows.begin(), rows.end(), [](unsigned char b) { return b == 0; })) {
        if (rows.size() > kBlank)
          throw facet::Error(facet::ErrorKind::kInvalidArgument,
                             std::string(m.name) + ": a glyph larger than the blank block");
        font_offsets.push_back(0);
        continue;
      }
      font_offsets.push_back(offset);
      out << "    ";
      for (unsigned char b : rows) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x,", b);
        out << hex;
      }
      out << "  // " << c << "\n";
      offset += static_cast<std::uint32_t>(rows.size());
    }
  }
  out << "    0};\n\nconst std::uint32_t kBitmapGlyphOffsets[7][256] = {\n";
  for (const std::vector<std::uint32_t>& font_offsets : offsets) {
    out << "    {";
    for (std::uint32_t o : font_offsets) out << o << ",";
    out << "},\n";
  }
  out << "};\n\n}  // namespace facet::glut::detail\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: facet_glut_bitmap_font_generator FONT_DIR OUT.cpp\n";
    return 2;
  }
  try {
    const std::string path = argv[2];
    const std::string partial = path + ".partial";
    {
      std::ofstream out(partial);
      write(out, argv[1]);
      if (!out) throw facet::Error(facet::ErrorKind::kIo, partial + ": cannot write");
    }
    if (std::rename(partial.c_str(), path.c_str()) != 0)
      throw facet::Error(facet::ErrorKind::kIo, path + ": cannot write");
  } catch (const facet::Error& e) {
    std::cerr << "facet_glut_bitmap_font_generator: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
