// Texture images (GL 1.5 §3.8.1–3.8.3, §6.1.4): glTexImage, glTexSubImage and glCopyTex(Sub)Image
// for 1D, 2D, 3D and cube-map textures and their proxies, glGetTexImage and
// glGetTexLevelParameter.
//
// An image is unpacked from client memory when the call is made — a display list keeps the
// image as it was when the list was compiled — and converted to its internal format: its base
// format's components (luminance and intensity from red), each rounded to the bits Mesa keeps
// for the format (GL_RGB5 keeps five), as the texture stores it. A border is stripped, as Mesa
// strips it: the image inside it is the texture.
#include <algorithm>
#include <bit>
#include <cmath>
#include <memory>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "entry.hpp"
#include "pixel_formats.hpp"

namespace facet::gl {

namespace {

using pipeline::TextureFormat;

// How Facet keeps an internal format: the base format and the bits of r, g, b and a (a
// luminance or intensity in r), as Mesa's llvmpipe keeps them; a depth format's bits in `depth`
// (its texels floats, the depth in r, g and b).
struct InternalFormat {
  TextureFormat format;
  int bits[4];
  int depth = 0;
  int float_bits = 0;
};

std::optional<InternalFormat> internal_format(GLint f) {
  const auto a = [](int n) { return InternalFormat{TextureFormat::kA8, {0, 0, 0, n}}; };
  const auto l = [](int n) { return InternalFormat{TextureFormat::kL8, {n, 0, 0, 0}}; };
  const auto la = [](int n, int m) { return InternalFormat{TextureFormat::kLa8, {n, 0, 0, m}}; };
  const auto i = [](int n) { return InternalFormat{TextureFormat::kI8, {n, 0, 0, 0}}; };
  const auto rgb = [](int r, int g, int b) {
    return InternalFormat{TextureFormat::kRgb8, {r, g, b, 0}};
  };
  const auto rgba = [](int r, int g, int b, int al) {
    return InternalFormat{TextureFormat::kRgba8, {r, g, b, al}};
  };
  const auto depth = [](int n) { return InternalFormat{TextureFormat::kRgba32f, {0, 0, 0, 0}, n}; };
  // GL 3.0's floating-point formats, of 1 to 4 components, and its red and red-green ones.
  const auto floats = [](int n, int components) {
    const int c[4] = {n, components > 1 ? n : 0, components > 2 ? n : 0, components > 3 ? n : 0};
    return InternalFormat{TextureFormat::kRgba32f, {c[0], c[1], c[2], c[3]}, 0, n};
  };
  switch (f) {
    case GL_RGBA32F:
      return floats(32, 4);
    case GL_RGB32F:
      return floats(32, 3);
    case GL_RG32F:
      return floats(32, 2);
    case GL_R32F:
      return floats(32, 1);
    case GL_RGBA16F:
      return floats(16, 4);
    case GL_RGB16F:
      return floats(16, 3);
    case GL_RG16F:
      return floats(16, 2);
    case GL_R16F:
      return floats(16, 1);
    case GL_RED:
    case GL_R8:
      return rgb(8, 0, 0);
    case GL_RG:
    case GL_RG8:
      return rgb(8, 8, 0);
    case GL_R16:
      return rgb(16, 0, 0);
    case GL_RG16:
      return rgb(16, 16, 0);
    case GL_DEPTH_COMPONENT32F:
      return depth(32);
    case GL_DEPTH_COMPONENT:
    case GL_DEPTH_COMPONENT24:
      return depth(24);
    case GL_DEPTH_COMPONENT16:
      return depth(16);
    case GL_DEPTH_COMPONENT32:
      return depth(32);
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_COMPRESSED_ALPHA:
      return a(8);
    case GL_ALPHA12:
    case GL_ALPHA16:
      return a(16);
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_COMPRESSED_LUMINANCE:
      return l(8);
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
      return l(16);
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_COMPRESSED_LUMINANCE_ALPHA:
      return la(8, 8);
    case GL_LUMINANCE4_ALPHA4:
      return la(4, 4);
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
      return la(16, 16);
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_COMPRESSED_INTENSITY:
      return i(8);
    case GL_INTENSITY12:
    case GL_INTENSITY16:
      return i(16);
    case 3:
    case GL_RGB:
    case GL_RGB8:
    case GL_COMPRESSED_RGB:
      return rgb(8, 8, 8);
    case GL_R3_G3_B2:
      return rgb(3, 3, 2);
    case GL_RGB4:
      return rgb(4, 4, 4);
    case GL_RGB5:
      return rgb(5, 5, 5);
    case GL_RGB10:
      return rgb(10, 10, 10);
    case GL_RGB12:
    case GL_RGB16:
      return rgb(16, 16, 16);
    case 4:
    case GL_RGBA:
    case GL_RGBA8:
    case GL_COMPRESSED_RGBA:
      return rgba(8, 8, 8, 8);
    case GL_RGBA2:
    case GL_RGBA4:
      return rgba(4, 4, 4, 4);
    case GL_RGB5_A1:
      return rgba(5, 5, 5, 1);
    case GL_RGB10_A2:
      return rgba(10, 10, 10, 2);
    case GL_RGBA12:
    case GL_RGBA16:
      return rgba(16, 16, 16, 16);
    default:
      return std::nullopt;
  }
}

// v rounded to the nearest of n bits' 2^n values in [0, 1].
float quantize(float v, int n) {
  const float max = static_cast<float>((1u << n) - 1);
  return std::nearbyint(std::clamp(v, 0.0f, 1.0f) * max) / max;
}

// A depth as an n-bit depth texture keeps it: truncated, as Mesa packs depths (0.1 in 16 bits
// is 6553/65535), but for values on the grid already (depths copied from a depth buffer).
float truncate_depth(float v, int n) {
  const double max = static_cast<double>((1u << n) - 1);
  const double x = static_cast<double>(std::clamp(v, 0.0f, 1.0f)) * max;
  const double nearest = std::nearbyint(x);
  return static_cast<float>((std::abs(x - nearest) < 1e-3 ? nearest : std::floor(x)) / max);
}

// v as a 16-bit float keeps it (rounded to 11 significant bits, to nearest even; beyond the
// largest half, infinity).
float to_half_precision(float v) {
  if (!std::isfinite(v) || v == 0) return v;
  if (std::abs(v) >= 65520.0f) return std::copysign(INFINITY, v);
  int e = 0;
  std::frexp(v, &e);
  const int step = std::max(e - 11, -24);  // subnormal halves: steps of 2^-24
  return std::ldexp(std::nearbyint(std::ldexp(v, -step)), step);
}

}  // namespace

glm::vec4 texel_of(const TextureImage& image, const glm::vec4& c) {
  if (image.depth_bits != 0) {
    const float d =
        image.depth_bits < 32 ? truncate_depth(c.r, image.depth_bits) : std::clamp(c.r, 0.0f, 1.0f);
    return {d, d, d, 1};
  }
  const int* b = image.bits;
  // Component k of a colour format: absent colour 0, absent alpha 1.
  const auto component = [&](int k) {
    if (b[k] == 0) return k == 3 ? 1.0f : 0.0f;
    if (image.float_bits == 16) return to_half_precision(c[k]);
    if (image.float_bits == 32) return c[k];
    return quantize(c[k], b[k]);
  };
  switch (image.format) {
    case TextureFormat::kA8:
      return {0, 0, 0, quantize(c.a, b[3])};
    case TextureFormat::kL8: {
      const float l = quantize(c.r, b[0]);
      return {l, l, l, 1};
    }
    case TextureFormat::kLa8: {
      const float l = quantize(c.r, b[0]);
      return {l, l, l, quantize(c.a, b[3])};
    }
    case TextureFormat::kI8:
      return glm::vec4(quantize(c.r, b[0]));
    default:
      return {component(0), component(1), component(2), component(3)};
  }
}

namespace {

// A texel as the RGBA colour glGetTexImage returns (GL 1.5 table 6.1's reverse: luminance and
// intensity in red, missing colour 0, missing alpha 1).
glm::vec4 color_of(TextureFormat format, const glm::vec4& t) {
  switch (format) {
    case TextureFormat::kL8:
    case TextureFormat::kI8:
      return {t.r, 0, 0, 1};
    case TextureFormat::kLa8:
      return {t.r, 0, 0, t.a};
    case TextureFormat::kA8:
      return {0, 0, 0, t.a};
    case TextureFormat::kRgb8:
      return {t.r, t.g, t.b, 1};
    default:
      return t;
  }
}

// Which images a glTexImage/glTexSubImage target names: the target's index, the cube face,
// and whether it is a proxy.
struct ImageTarget {
  TextureTargetIndex target;
  int face = 0;
  bool proxy = false;
};

std::optional<ImageTarget> image_target(GLenum target, int dims) {
  using T = TextureTargetIndex;
  switch (dims) {
    case 1:
      if (target == GL_TEXTURE_1D) return ImageTarget{T::k1d};
      if (target == GL_PROXY_TEXTURE_1D) return ImageTarget{T::k1d, 0, true};
      break;
    case 2:
      if (target == GL_TEXTURE_2D) return ImageTarget{T::k2d};
      if (target == GL_PROXY_TEXTURE_2D) return ImageTarget{T::k2d, 0, true};
      if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
        return ImageTarget{T::kCubeMap, static_cast<int>(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X)};
      if (target == GL_PROXY_TEXTURE_CUBE_MAP) return ImageTarget{T::kCubeMap, 0, true};
      break;
    default:
      if (target == GL_TEXTURE_3D) return ImageTarget{T::k3d};
      if (target == GL_PROXY_TEXTURE_3D) return ImageTarget{T::k3d, 0, true};
      break;
  }
  return std::nullopt;
}

int max_size(TextureTargetIndex t) {
  if (t == TextureTargetIndex::k3d) return kMax3dTextureSize;
  if (t == TextureTargetIndex::kCubeMap) return kMaxCubeMapTextureSize;
  return kMaxTextureSize;
}

int max_levels(TextureTargetIndex t) {
  return std::bit_width(static_cast<unsigned>(max_size(t)));
}

// The object an image call changes: the unit's bound object for the target, or the proxy.
TextureObject* object_for(Context& c, const ImageTarget& t) {
  if (t.proxy) return &c.textures.proxy(t.target);
  // What a framebuffer object drew reaches its textures before they are read or changed.
  c.store_written_target();
  return c.bound_texture(t.target);
}

// Whether an image of `format` and `type` can be a texture of `internal` format on `target`:
// depth images make depth textures, 1D and 2D only, and colour images the rest; false after
// the error.
bool check_texture_pixels(Context& c, const ImageTarget& t, bool depth_internal, GLenum format,
                          GLenum type) {
  const bool depth = format == GL_DEPTH_COMPONENT;
  if (depth) {
    const auto pt = pixel_type(type);
    if (!pt) return c.invalid_enum("type", type), false;
    if (pt->packed) return c.error(GL_INVALID_OPERATION, "depth takes no packed type"), false;
  } else if (const auto e = check_color_pixels(format, type)) {
    return c.error(e->code, e->why), false;
  }
  if (depth != depth_internal)
    return c.error(GL_INVALID_OPERATION,
                   "a depth texture takes depth images, and only a depth texture does"),
           false;
  if (depth && t.target != TextureTargetIndex::k1d && t.target != TextureTargetIndex::k2d)
    return c.error(GL_INVALID_OPERATION, "depth textures are 1D or 2D"), false;
  return true;
}

bool is_depth_format(GLint internal) {
  const auto f = internal_format(internal);
  return f && f->depth != 0;
}

// The size and level checks glTexImage and glCopyTexImage share; false after the error.
bool check_image(Context& c, const ImageTarget& t, GLint level, GLint internal, int dims, GLsizei w,
                 GLsizei h, GLsizei d, GLint border) {
  if (level < 0 || level >= max_levels(t.target))
    return c.error(GL_INVALID_VALUE, "the level is outside the mipmap chain"), false;
  if (!internal_format(internal))
    return c.error(GL_INVALID_VALUE, "the internal format is not one Facet has"), false;
  if (border != 0 && border != 1)
    return c.error(GL_INVALID_VALUE, "the border is not 0 or 1"), false;
  const int limit = (max_size(t.target) >> level) + 2 * border;
  const bool bad = w < 2 * border || w > limit || (dims >= 2 && (h < 2 * border || h > limit)) ||
                   (dims == 3 && (d < 2 * border || d > limit));
  if (bad) return c.error(GL_INVALID_VALUE, "a size is negative or past the largest"), false;
  if (t.target == TextureTargetIndex::kCubeMap && w != h)
    return c.error(GL_INVALID_VALUE, "a cube map face is square"), false;
  return true;
}

// An empty image of `internal` format, w × h × d texels.
TextureImage empty_image(GLint internal, int w, int h, int d) {
  const InternalFormat f = *internal_format(internal);
  TextureImage image;
  image.internal_format = internal;
  image.format = f.format;
  std::copy(f.bits, f.bits + 4, image.bits);
  image.depth_bits = f.depth;
  image.float_bits = f.float_bits;
  image.texels.width = w;
  image.texels.height = h;
  image.texels.depth = d;
  return image;
}

// An image of `internal` format from RGBA colours (null: zeros) of a w × h × d block whose
// outermost `border` texels are dropped.
TextureImage make_image(GLint internal, int dims, int w, int h, int d, int border,
                        const std::vector<glm::vec4>* colors) {
  const int bx = border, by = dims >= 2 ? border : 0, bz = dims == 3 ? border : 0;
  TextureImage image = empty_image(internal, w - 2 * bx, h - 2 * by, d - 2 * bz);
  pipeline::TextureLevel& level = image.texels;
  level.texels.assign(static_cast<std::size_t>(level.width) * level.height * level.depth,
                      texel_of(image, {0, 0, 0, 0}));
  if (colors == nullptr) return image;
  std::size_t n = 0;
  for (int z = 0; z < level.depth; ++z)
    for (int y = 0; y < level.height; ++y)
      for (int x = 0; x < level.width; ++x) {
        const std::size_t from =
            (static_cast<std::size_t>(z + bz) * h + static_cast<std::size_t>(y + by)) * w +
            static_cast<std::size_t>(x + bx);
        level.texels[n++] = texel_of(image, (*colors)[from]);
      }
  return image;
}

// After the base level changed under GL_GENERATE_MIPMAP.
void regenerate(TextureObject& object, int level) {
  if (object.parameters.generate_mipmap && level == object.parameters.base_level)
    object.generate_mipmaps();
}

using Pixels = std::shared_ptr<const std::vector<glm::vec4>>;

// Which convolution a texture image of `dims` dimensions takes.
ImageShape shape_of(int dims) {
  return dims == 1 ? ImageShape::k1D : dims == 2 ? ImageShape::k2D : ImageShape::k3D;
}

// A texture image's client pixels, unpacked and through the pixel transfer when the call is
// made (a display list keeps them), with the size the transfer leaves (a convolution may
// reduce it, also for a call without pixels): colors null without pixels, or when the call is
// going to fail its checks anyway.
struct TexPixels {
  Pixels colors;
  GLsizei width = 0, height = 0;
};

TexPixels unpack_now(int dims, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                     const void* pixels) {
  TexPixels out{nullptr, w, h};
  Context* c = current_context();
  if (c == nullptr) return out;
  const ImageShape shape = shape_of(dims);
  if (format != GL_DEPTH_COMPONENT && w > 0 && h > 0) {
    int cw = w, ch = h;
    convolved_size(c->pixel_transfer.imaging, c->imaging, shape, cw, ch);
    out.width = cw;
    out.height = ch;
  }
  if (pixels == nullptr || w <= 0 || h <= 0 || d <= 0) return out;
  if (static_cast<long long>(w) * h * d > 1LL << 28) return out;
  if (format == GL_DEPTH_COMPONENT) {
    // One component, unpacked as the red of a GL_RED image, through the depth scale and bias.
    const auto t = pixel_type(type);
    if (!t || t->packed) return out;
    try {
      std::vector<glm::vec4> v = unpack_color(c->unpack, w, h, d, GL_RED, type, pixels);
      const PixelTransferGroup& pt = c->pixel_transfer;
      for (glm::vec4& p : v)
        p = glm::vec4(std::clamp(p.r * pt.depth_scale + pt.depth_bias, 0.0f, 1.0f));
      out.colors = std::make_shared<const std::vector<glm::vec4>>(std::move(v));
    } catch (const std::bad_alloc&) {
    }
    return out;
  }
  if (check_color_pixels(format, type)) return out;
  try {
    std::vector<glm::vec4> colors = unpack_color(c->unpack, w, h, d, format, type, pixels);
    if (!c->colors_transfer_unchanged()) {
      // (A sinking histogram or minmax leaves the texture its pixels: the spec has nothing
      // else for it to hold.)
      int tw = w, th = h;
      c->transfer_colors(shape, colors, tw, th);
    }
    out.colors = std::make_shared<const std::vector<glm::vec4>>(std::move(colors));
  } catch (const std::bad_alloc&) {
  }
  return out;
}

void tex_image(Context& c, int dims, GLenum target, GLint level, GLint internal, GLsizei w,
               GLsizei h, GLsizei d, GLint border, GLenum format, GLenum type, const void* pixels,
               const Pixels& colors) {
  const auto t = image_target(target, dims);
  if (!t) return c.invalid_enum("target", target);
  if (!check_image(c, *t, level, internal, dims, w, h, d, border)) return;
  if (!check_texture_pixels(c, *t, is_depth_format(internal), format, type)) return;
  if (pixels != nullptr && colors == nullptr && w > 0 && h > 0 && d > 0)
    return c.error(GL_OUT_OF_MEMORY, "the image is too large");
  TextureObject* object = object_for(c, *t);
  if (object == nullptr) return;
  if (t->proxy) {
    // A proxy keeps the image's size and format, no texels.
    const int b = 2 * border;
    object->set_image(level, 0,
                      empty_image(internal, w - b, dims >= 2 ? h - b : 1, dims == 3 ? d - b : 1));
    return;
  }
  object->set_image(level, t->face, make_image(internal, dims, w, h, d, border, colors.get()));
  regenerate(*object, level);
}

void tex_sub_image(Context& c, int dims, GLenum target, GLint level, GLint x, GLint y, GLint z,
                   GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                   const Pixels& colors, bool had_pixels) {
  const auto t = image_target(target, dims);
  if (!t || t->proxy) return c.invalid_enum("target", target);
  if (level < 0 || level >= max_levels(t->target))
    return c.error(GL_INVALID_VALUE, "the level is outside the mipmap chain");
  TextureObject* object = object_for(c, *t);
  if (object == nullptr) return;
  TextureImage* image = object->image_for_update(level, t->face);
  if (image == nullptr) return c.error(GL_INVALID_OPERATION, "the level has no image");
  if (!check_texture_pixels(c, *t, image->depth_bits != 0, format, type)) return;
  const pipeline::TextureLevel& l = image->texels;
  const auto outside = [](long long o, long long n, long long size) {
    return n < 0 || o < 0 || o + n > size;
  };
  if (outside(x, w, l.width) || outside(y, h, l.height) || outside(z, d, l.depth))
    return c.error(GL_INVALID_VALUE, "the region is outside the image");
  if (w == 0 || h == 0 || d == 0 || !had_pixels) return;
  if (colors == nullptr) return c.error(GL_OUT_OF_MEMORY, "the image is too large");
  std::size_t n = 0;
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        image->texels.at(x + i, y + j, z + k) = texel_of(*image, (*colors)[n++]);
  regenerate(*object, level);
}

void copy_tex_image(Context& c, int dims, GLenum target, GLint level, GLint internal, GLint x,
                    GLint y, GLsizei w, GLsizei h, GLint border) {
  const auto t = image_target(target, dims);
  if (!t || t->proxy) return c.invalid_enum("target", target);
  const bool depth = is_depth_format(internal);
  // The size checked is the one the pixel transfer's convolution leaves.
  int cw = w, ch = h;
  if (!depth && w > 0 && h > 0)
    convolved_size(c.pixel_transfer.imaging, c.imaging, shape_of(dims), cw, ch);
  if (!check_image(c, *t, level, internal, dims, cw, ch, 1, border)) return;
  if (depth && !check_texture_pixels(c, *t, true, GL_DEPTH_COMPONENT, GL_FLOAT)) return;
  if (depth && c.read_bits().depth == 0)
    return c.error(GL_INVALID_OPERATION, "the framebuffer has no depth buffer");
  TextureObject* object = object_for(c, *t);
  if (object == nullptr) return;
  std::vector<glm::vec4> colors = c.read_colors(x, y, w, h, depth);
  if (!depth) c.transfer_colors(shape_of(dims), colors, w, h);
  object->set_image(level, t->face, make_image(internal, dims, w, h, 1, border, &colors));
  regenerate(*object, level);
}

void copy_tex_sub_image(Context& c, int dims, GLenum target, GLint level, GLint xo, GLint yo,
                        GLint zo, GLint x, GLint y, GLsizei w, GLsizei h) {
  const auto t = image_target(target, dims);
  if (!t || t->proxy) return c.invalid_enum("target", target);
  if (level < 0 || level >= max_levels(t->target))
    return c.error(GL_INVALID_VALUE, "the level is outside the mipmap chain");
  if (w < 0 || h < 0) return c.error(GL_INVALID_VALUE, "a size is negative");
  TextureObject* object = object_for(c, *t);
  if (object == nullptr) return;
  const TextureImage* image = object->image(level, t->face);
  if (image == nullptr) return c.error(GL_INVALID_OPERATION, "the level has no image");
  const bool depth = image->depth_bits != 0;
  if (depth && c.read_bits().depth == 0)
    return c.error(GL_INVALID_OPERATION, "the framebuffer has no depth buffer");
  std::vector<glm::vec4> read = c.read_colors(x, y, w, h, depth);
  // A 3D texture's slice takes the two-dimensional convolution, as CopyPixels would.
  if (!depth) c.transfer_colors(shape_of(std::min(dims, 2)), read, w, h);
  const auto colors = std::make_shared<const std::vector<glm::vec4>>(std::move(read));
  tex_sub_image(c, dims, target, level, xo, yo, zo, w, h, 1, depth ? GL_DEPTH_COMPONENT : GL_RGBA,
                GL_FLOAT, colors, true);
}

void get_tex_image(Context& c, GLenum target, GLint level, GLenum format, GLenum type,
                   unsigned char* pixels) {
  const int dims = target == GL_TEXTURE_1D ? 1 : target == GL_TEXTURE_3D ? 3 : 2;
  const auto t = image_target(target, dims);
  if (!t || t->proxy) return c.invalid_enum("target", target);
  if (level < 0 || level >= max_levels(t->target))
    return c.error(GL_INVALID_VALUE, "the level is outside the mipmap chain");
  const TextureObject* object = object_for(c, *t);
  const TextureImage* image = object ? object->image(level, t->face) : nullptr;
  if (!check_texture_pixels(
          c, *t, image != nullptr ? image->depth_bits != 0 : format == GL_DEPTH_COMPONENT, format,
          type))
    return;
  if (image == nullptr || pixels == nullptr) return;
  const pipeline::TextureLevel& l = image->texels;
  if (format == GL_DEPTH_COMPONENT) {
    const PixelType pt = *pixel_type(type);
    const PixelLayout pack(c.pack, l.width, l.height, pixel_bytes(pt, 1));
    for (int j = 0; j < l.height; ++j)
      for (int i = 0; i < l.width; ++i) {
        unsigned char* out = pixels + pack.at(i, j, 0);
        store_component(type, l.at(i, j, 0).r, false, out);
        if (c.pack.swap_bytes) std::reverse(out, out + pt.bytes);
      }
    return;
  }
  const FormatLayout layout = *color_format(format);
  const PixelType pt = *pixel_type(type);
  const PixelLayout pack(c.pack, l.width, l.height, pixel_bytes(pt, layout.count));
  for (int k = 0; k < l.depth; ++k)
    for (int j = 0; j < l.height; ++j)
      for (int i = 0; i < l.width; ++i)
        pack_color(pt, layout, color_of(image->format, l.at(i, j, k)), c.pack.swap_bytes,
                   pixels + pack.at(i, j, k));
}

// glGetTexLevelParameter's value, or nullopt after the error.
std::optional<GLint> level_parameter(Context& c, GLenum target, GLint level, GLenum pname) {
  const int dims = target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D   ? 1
                   : target == GL_TEXTURE_3D || target == GL_PROXY_TEXTURE_3D ? 3
                                                                              : 2;
  const auto t = image_target(target, dims);
  if (!t) return c.invalid_enum("target", target), std::nullopt;
  if (level < 0 || level >= max_levels(t->target))
    return c.error(GL_INVALID_VALUE, "the level is outside the mipmap chain"), std::nullopt;
  const TextureObject* object = object_for(c, *t);
  const TextureImage* image = object ? object->image(level, t->face) : nullptr;
  const auto bits = [&](int k) { return image ? image->bits[k] : 0; };
  const TextureFormat f = image ? image->format : TextureFormat::kRgba8;
  const bool luminance = f == TextureFormat::kL8 || f == TextureFormat::kLa8;
  const bool has_rgb = f == TextureFormat::kRgb8 || f == TextureFormat::kRgba8;
  switch (pname) {
    case GL_TEXTURE_WIDTH:
      return image ? image->texels.width : 0;
    case GL_TEXTURE_HEIGHT:
      return image ? image->texels.height : 0;
    case GL_TEXTURE_DEPTH:
      return image ? image->texels.depth : 0;
    case GL_TEXTURE_BORDER:
      return 0;
    case GL_TEXTURE_INTERNAL_FORMAT:
      return image ? image->internal_format : 1;
    case GL_TEXTURE_RED_SIZE:
      return has_rgb ? bits(0) : 0;
    case GL_TEXTURE_GREEN_SIZE:
      return has_rgb ? bits(1) : 0;
    case GL_TEXTURE_BLUE_SIZE:
      return has_rgb ? bits(2) : 0;
    case GL_TEXTURE_ALPHA_SIZE:
      return pipeline::has_alpha(f) && f != TextureFormat::kI8 ? bits(3) : 0;
    case GL_TEXTURE_LUMINANCE_SIZE:
      return luminance ? bits(0) : 0;
    case GL_TEXTURE_INTENSITY_SIZE:
      return f == TextureFormat::kI8 ? bits(0) : 0;
    case GL_TEXTURE_DEPTH_SIZE:
      return image ? image->depth_bits : 0;
    case GL_TEXTURE_COMPRESSED:
      return GL_FALSE;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
      return c.error(GL_INVALID_OPERATION, "the image is not compressed"), std::nullopt;
    default:
      return c.invalid_enum("pname", pname), std::nullopt;
  }
}

}  // namespace

}  // namespace facet::gl

using facet::gl::Context;
namespace entry = facet::gl::entry;
namespace gl = facet::gl;

extern "C" {

void glTexImage1D(GLenum target, GLint level, GLint internal, GLsizei width, GLint border,
                  GLenum format, GLenum type, const GLvoid* pixels) {
  const auto u = gl::unpack_now(1, width, 1, 1, format, type, pixels);
  entry::command("glTexImage1D", [=](Context& c) {
    gl::tex_image(c, 1, target, level, internal, u.width, 1, 1, border, format, type, pixels,
                  u.colors);
  });
}

void glTexImage2D(GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height,
                  GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  const auto u = gl::unpack_now(2, width, height, 1, format, type, pixels);
  entry::command("glTexImage2D", [=](Context& c) {
    gl::tex_image(c, 2, target, level, internal, u.width, u.height, 1, border, format, type, pixels,
                  u.colors);
  });
}

void glTexImage3D(GLenum target, GLint level, GLint internal, GLsizei width, GLsizei height,
                  GLsizei depth, GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  const auto u = gl::unpack_now(3, width, height, depth, format, type, pixels);
  entry::command("glTexImage3D", [=](Context& c) {
    gl::tex_image(c, 3, target, level, internal, width, height, depth, border, format, type, pixels,
                  u.colors);
  });
}

void glTexSubImage1D(GLenum target, GLint level, GLint x, GLsizei width, GLenum format, GLenum type,
                     const GLvoid* pixels) {
  const auto u = gl::unpack_now(1, width, 1, 1, format, type, pixels);
  const bool had = pixels != nullptr;
  entry::command("glTexSubImage1D", [=](Context& c) {
    gl::tex_sub_image(c, 1, target, level, x, 0, 0, u.width, 1, 1, format, type, u.colors, had);
  });
}

void glTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei width, GLsizei height,
                     GLenum format, GLenum type, const GLvoid* pixels) {
  const auto u = gl::unpack_now(2, width, height, 1, format, type, pixels);
  const bool had = pixels != nullptr;
  entry::command("glTexSubImage2D", [=](Context& c) {
    gl::tex_sub_image(c, 2, target, level, x, y, 0, u.width, u.height, 1, format, type, u.colors,
                      had);
  });
}

void glTexSubImage3D(GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei width,
                     GLsizei height, GLsizei depth, GLenum format, GLenum type,
                     const GLvoid* pixels) {
  const auto u = gl::unpack_now(3, width, height, depth, format, type, pixels);
  const bool had = pixels != nullptr;
  entry::command("glTexSubImage3D", [=](Context& c) {
    gl::tex_sub_image(c, 3, target, level, x, y, z, width, height, depth, format, type, u.colors,
                      had);
  });
}

void glCopyTexImage1D(GLenum target, GLint level, GLenum internal, GLint x, GLint y, GLsizei width,
                      GLint border) {
  entry::command("glCopyTexImage1D", [=](Context& c) {
    gl::copy_tex_image(c, 1, target, level, static_cast<GLint>(internal), x, y, width, 1, border);
  });
}

void glCopyTexImage2D(GLenum target, GLint level, GLenum internal, GLint x, GLint y, GLsizei width,
                      GLsizei height, GLint border) {
  entry::command("glCopyTexImage2D", [=](Context& c) {
    gl::copy_tex_image(c, 2, target, level, static_cast<GLint>(internal), x, y, width, height,
                       border);
  });
}

void glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                         GLsizei width) {
  entry::command("glCopyTexSubImage1D", [=](Context& c) {
    gl::copy_tex_sub_image(c, 1, target, level, xoffset, 0, 0, x, y, width, 1);
  });
}

void glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                         GLsizei width, GLsizei height) {
  entry::command("glCopyTexSubImage2D", [=](Context& c) {
    gl::copy_tex_sub_image(c, 2, target, level, xoffset, yoffset, 0, x, y, width, height);
  });
}

void glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                         GLint x, GLint y, GLsizei width, GLsizei height) {
  entry::command("glCopyTexSubImage3D", [=](Context& c) {
    gl::copy_tex_sub_image(c, 3, target, level, xoffset, yoffset, zoffset, x, y, width, height);
  });
}

// Compressed images (GL 1.3): Facet's GL has no specific compressed formats
// (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0) — the generic ones, which glTexImage takes, are
// stored uncompressed — so every compressed upload names a format it does not have
// (GL_INVALID_ENUM), and no image is compressed to be read back (GL_INVALID_OPERATION).
namespace {

void no_compressed_format(const char* name, GLenum format) {
  entry::command(name, [=](Context& c) {
    c.invalid_enum("compressed internal format (Facet's GL has none)", format);
  });
}

}  // namespace

void glCompressedTexImage1D(GLenum, GLint, GLenum internal, GLsizei, GLint, GLsizei,
                            const GLvoid*) {
  no_compressed_format("glCompressedTexImage1D", internal);
}
void glCompressedTexImage2D(GLenum, GLint, GLenum internal, GLsizei, GLsizei, GLint, GLsizei,
                            const GLvoid*) {
  no_compressed_format("glCompressedTexImage2D", internal);
}
void glCompressedTexImage3D(GLenum, GLint, GLenum internal, GLsizei, GLsizei, GLsizei, GLint,
                            GLsizei, const GLvoid*) {
  no_compressed_format("glCompressedTexImage3D", internal);
}
void glCompressedTexSubImage1D(GLenum, GLint, GLint, GLsizei, GLenum format, GLsizei,
                               const GLvoid*) {
  no_compressed_format("glCompressedTexSubImage1D", format);
}
void glCompressedTexSubImage2D(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum format,
                               GLsizei, const GLvoid*) {
  no_compressed_format("glCompressedTexSubImage2D", format);
}
void glCompressedTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLsizei, GLsizei, GLsizei,
                               GLenum format, GLsizei, const GLvoid*) {
  no_compressed_format("glCompressedTexSubImage3D", format);
}
void glGetCompressedTexImage(GLenum, GLint, GLvoid*) {
  entry::immediate("glGetCompressedTexImage", [](Context& c) {
    c.error(GL_INVALID_OPERATION, "the image is not compressed");
  });
}

void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  entry::immediate("glGetTexImage", [=](Context& c) {
    gl::get_tex_image(c, target, level, format, type, static_cast<unsigned char*>(pixels));
  });
}

void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  entry::immediate("glGetTexLevelParameteriv", [=](Context& c) {
    if (const auto v = gl::level_parameter(c, target, level, pname)) *params = *v;
  });
}

void glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  entry::immediate("glGetTexLevelParameterfv", [=](Context& c) {
    if (const auto v = gl::level_parameter(c, target, level, pname))
      *params = static_cast<GLfloat>(*v);
  });
}

}  // extern "C"
