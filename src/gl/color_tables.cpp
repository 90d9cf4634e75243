// Colour tables (GL 1.5 §3.6.3, ARB_imaging): glColorTable with its proxies, glColorSubTable,
// glCopyColorTable, glCopyColorSubTable, glColorTableParameter, glGetColorTable and
// glGetColorTableParameter. A table's entries are its pixels unpacked (or read from the
// framebuffer) without the pixel transfer, scaled and biased by the table's parameters and
// clamped to [0, 1] (imaging.hpp has the lookup).
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "pixel_formats.hpp"

namespace facet::gl {

namespace {

struct TableTarget {
  std::size_t stage;
  bool proxy;
};

std::optional<TableTarget> table_target(GLenum target) {
  switch (target) {
    case GL_COLOR_TABLE:
      return TableTarget{0, false};
    case GL_POST_CONVOLUTION_COLOR_TABLE:
      return TableTarget{1, false};
    case GL_POST_COLOR_MATRIX_COLOR_TABLE:
      return TableTarget{2, false};
    case GL_PROXY_COLOR_TABLE:
      return TableTarget{0, true};
    case GL_PROXY_POST_CONVOLUTION_COLOR_TABLE:
      return TableTarget{1, true};
    case GL_PROXY_POST_COLOR_MATRIX_COLOR_TABLE:
      return TableTarget{2, true};
    default:
      return std::nullopt;
  }
}

// Entries [start, start + colors.size()) of the table from `colors`, scaled, biased, clamped.
void store_entries(const Context& c, std::size_t stage, ColorTable& table, std::size_t start,
                   const std::vector<glm::vec4>& colors) {
  const glm::vec4 scale = c.pixel_transfer.imaging.table_scale[stage];
  const glm::vec4 bias = c.pixel_transfer.imaging.table_bias[stage];
  for (std::size_t i = 0; i < colors.size(); ++i)
    table.entries[start + i] = glm::clamp(colors[i] * scale + bias, 0.0f, 1.0f);
}

// glColorTable and glCopyColorTable once their pixels are read (null: a proxy, or no pixels).
void color_table(Context& c, GLenum target, GLenum internal, GLsizei width,
                 const std::vector<glm::vec4>* colors) {
  const auto t = table_target(target);
  if (!t) return c.invalid_enum("target", target);
  const auto base = imaging_base_format(internal);
  if (!base) return c.invalid_enum("internalformat", internal);
  if (width < 0 || (width & (width - 1)) != 0)
    return c.error(GL_INVALID_VALUE, "width is not zero or a power of two");
  ColorTable& table = t->proxy ? c.imaging.proxy_tables[t->stage] : c.imaging.tables[t->stage];
  if (width > kMaxColorTableWidth) {
    // Too large: a proxy's state all zero, a table left as it was.
    if (t->proxy) {
      table = ColorTable{};
      table.internal_format = 0;
      return;
    }
    return c.error(GL_TABLE_TOO_LARGE, "the table is wider than 4096 entries");
  }
  table.internal_format = internal;
  table.base = *base;
  table.width = width;
  table.entries.assign(t->proxy ? 0 : static_cast<std::size_t>(width), glm::vec4(0));
  if (!t->proxy && colors != nullptr) store_entries(c, t->stage, table, 0, *colors);
}

void color_sub_table(Context& c, GLenum target, GLsizei start, GLsizei count,
                     const std::vector<glm::vec4>* colors) {
  const auto t = table_target(target);
  if (!t || t->proxy) return c.invalid_enum("target", target);
  ColorTable& table = c.imaging.tables[t->stage];
  if (start < 0 || count < 0 || static_cast<long long>(start) + count > table.width)
    return c.error(GL_INVALID_VALUE, "the entries lie outside the table");
  if (colors != nullptr)
    store_entries(c, t->stage, table, static_cast<std::size_t>(start), *colors);
}

// glColorTableParameter's scale or bias.
void table_parameter(Context& c, GLenum target, GLenum pname, const glm::vec4& v) {
  const auto t = table_target(target);
  if (!t || t->proxy) return c.invalid_enum("target", target);
  ImagingModes& m = c.pixel_transfer.imaging;
  if (pname == GL_COLOR_TABLE_SCALE) {
    m.table_scale[t->stage] = v;
  } else if (pname == GL_COLOR_TABLE_BIAS) {
    m.table_bias[t->stage] = v;
  } else {
    c.invalid_enum("pname", pname);
  }
}

// glGetColorTableParameter's values (four for scale and bias, else one); empty after the error.
std::vector<float> table_parameters(Context& c, GLenum target, GLenum pname) {
  const auto t = table_target(target);
  if (!t) return c.invalid_enum("target", target), std::vector<float>{};
  const ColorTable& table =
      t->proxy ? c.imaging.proxy_tables[t->stage] : c.imaging.tables[t->stage];
  const ImagingModes& m = c.pixel_transfer.imaging;
  const auto four = [](const glm::vec4& v) { return std::vector<float>{v.r, v.g, v.b, v.a}; };
  // Entries are held as floats: 32 bits of each component the format has.
  const auto size = [&](std::initializer_list<GLenum> with) {
    const bool has =
        table.width > 0 && std::find(with.begin(), with.end(), table.base) != with.end();
    return std::vector<float>{has ? 32.0f : 0.0f};
  };
  switch (pname) {
    case GL_COLOR_TABLE_SCALE:
      if (t->proxy) break;
      return four(m.table_scale[t->stage]);
    case GL_COLOR_TABLE_BIAS:
      if (t->proxy) break;
      return four(m.table_bias[t->stage]);
    case GL_COLOR_TABLE_FORMAT:
      return {static_cast<float>(table.internal_format)};
    case GL_COLOR_TABLE_WIDTH:
      return {static_cast<float>(table.width)};
    case GL_COLOR_TABLE_RED_SIZE:
    case GL_COLOR_TABLE_GREEN_SIZE:
    case GL_COLOR_TABLE_BLUE_SIZE:
      return size({GL_RGB, GL_RGBA});
    case GL_COLOR_TABLE_ALPHA_SIZE:
      return size({GL_ALPHA, GL_LUMINANCE_ALPHA, GL_RGBA});
    case GL_COLOR_TABLE_LUMINANCE_SIZE:
      return size({GL_LUMINANCE, GL_LUMINANCE_ALPHA});
    case GL_COLOR_TABLE_INTENSITY_SIZE:
      return size({GL_INTENSITY});
    default:
      break;
  }
  c.invalid_enum("pname", pname);
  return {};
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glColorTable(GLenum target, GLenum internalformat, GLsizei width, GLenum format, GLenum type,
                  const GLvoid* table) {
  const auto colors = gl::unpack_colors_now(width, 1, format, type, table);
  const auto run = [=](Context& c) {
    const auto t = gl::table_target(target);
    if (t && !t->proxy && !gl::color_pixels_ok(c, format, type)) return;
    gl::color_table(c, target, internalformat, width, colors.get());
  };
  // A proxy's is not compiled into display lists (GL 1.5 §5.4).
  const auto t = gl::table_target(target);
  if (t && t->proxy)
    entry::immediate("glColorTable", run);
  else
    entry::command("glColorTable", run);
}

void glColorSubTable(GLenum target, GLsizei start, GLsizei count, GLenum format, GLenum type,
                     const GLvoid* data) {
  const auto colors = gl::unpack_colors_now(count, 1, format, type, data);
  entry::command("glColorSubTable", [=](Context& c) {
    if (!gl::color_pixels_ok(c, format, type)) return;
    gl::color_sub_table(c, target, start, count, colors.get());
  });
}

void glCopyColorTable(GLenum target, GLenum internalformat, GLint x, GLint y, GLsizei width) {
  entry::command("glCopyColorTable", [=](Context& c) {
    const auto t = gl::table_target(target);
    if (!t || t->proxy) return c.invalid_enum("target", target);
    const std::vector<glm::vec4> colors = width > 0 && width <= facet::gl::kMaxColorTableWidth
                                              ? c.read_colors(x, y, width, 1)
                                              : std::vector<glm::vec4>{};
    gl::color_table(c, target, internalformat, width, colors.empty() ? nullptr : &colors);
  });
}

void glCopyColorSubTable(GLenum target, GLsizei start, GLint x, GLint y, GLsizei width) {
  entry::command("glCopyColorSubTable", [=](Context& c) {
    const std::vector<glm::vec4> colors = width > 0 && width <= facet::gl::kMaxColorTableWidth
                                              ? c.read_colors(x, y, width, 1)
                                              : std::vector<glm::vec4>{};
    gl::color_sub_table(c, target, start, width, colors.empty() ? nullptr : &colors);
  });
}

void glColorTableParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  const glm::vec4 v(params[0], params[1], params[2], params[3]);
  entry::command("glColorTableParameterfv",
                 [=](Context& c) { gl::table_parameter(c, target, pname, v); });
}

void glColorTableParameteriv(GLenum target, GLenum pname, const GLint* params) {
  const glm::vec4 v(static_cast<float>(params[0]), static_cast<float>(params[1]),
                    static_cast<float>(params[2]), static_cast<float>(params[3]));
  entry::command("glColorTableParameteriv",
                 [=](Context& c) { gl::table_parameter(c, target, pname, v); });
}

void glGetColorTable(GLenum target, GLenum format, GLenum type, GLvoid* table) {
  entry::immediate("glGetColorTable", [=](Context& c) {
    const auto t = gl::table_target(target);
    if (!t || t->proxy) return c.invalid_enum("target", target);
    if (!gl::color_pixels_ok(c, format, type)) return;
    const gl::ColorTable& tab = c.imaging.tables[t->stage];
    if (tab.width == 0 || table == nullptr) return;
    gl::pack_colors(c.pack, tab.width, 1, format, type, gl::returned_colors(tab.base, tab.entries),
                    static_cast<unsigned char*>(table));
  });
}

void glGetColorTableParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  entry::immediate("glGetColorTableParameterfv", [=](Context& c) {
    entry::write_values(gl::table_parameters(c, target, pname), params);
  });
}

void glGetColorTableParameteriv(GLenum target, GLenum pname, GLint* params) {
  entry::immediate("glGetColorTableParameteriv", [=](Context& c) {
    entry::write_values(gl::table_parameters(c, target, pname), params);
  });
}

}  // extern "C"
