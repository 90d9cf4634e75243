// Framebuffer allocation, attachments, clears, resolve, swaps and reads.
#include "facet/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cmath>

#include "facet/core/error.hpp"

namespace facet::pipeline {

Framebuffer::Framebuffer(int width, int height, int samples)
    : Framebuffer(width, height, FramebufferFormat{.samples = samples}) {}

Framebuffer::Framebuffer(int width, int height, const FramebufferFormat& format)
    : width_(width), height_(height), samples_(format.samples), depth_format_(format.depth) {
  check_image_size(width, height);
  if (samples_ != 1 && samples_ != 4 && samples_ != 8)
    throw_invalid_argument("samples", samples_, "must be 1, 4 or 8");
  if (format.colors.size() > kMaxColorAttachments) {
    throw_invalid_argument("colour attachments", format.colors.size(),
                           str_cat("at most ", kMaxColorAttachments));
  }
  if (format.double_buffered &&
      (format.colors.empty() || format.colors[0] != ColorFormat::kRgba8)) {
    throw_invalid_argument("double buffering", "on", "needs an RGBA8 colour attachment 0");
  }
  for (ColorFormat f : format.colors) {
    Attachment a;
    a.format = f;
    if (f == ColorFormat::kRgba8)
      a.rgba8 = std::make_shared<ImageRgba8>(width, height, Rgba8{0, 0, 0, 0});
    else
      a.rgba32f = std::make_shared<ImageRgbaF32>(width, height, glm::vec4(0));
    allocate_samples(a);
    colors_.push_back(std::move(a));
  }
  for (int s = 0; s < samples_; ++s) {
    depth_samples_.emplace_back(width, height, 1.0f);
    stencil_samples_.emplace_back(width, height, std::uint8_t{0});
  }
  if (format.double_buffered)
    front_ = std::make_unique<ImageRgba8>(width, height, Rgba8{0, 0, 0, 0});
  update_planes();
}

void Framebuffer::allocate_samples(Attachment& a) const {
  a.rgba8_samples.clear();
  a.rgba32f_samples.clear();
  if (samples_ == 1) return;
  for (int s = 0; s < samples_; ++s) {
    if (a.format == ColorFormat::kRgba8)
      a.rgba8_samples.emplace_back(width_, height_, Rgba8{0, 0, 0, 0});
    else
      a.rgba32f_samples.emplace_back(width_, height_, glm::vec4(0));
  }
}

void Framebuffer::update_planes() {
  FramebufferPlanes& p = planes_;
  p = {};
  p.width = width_;
  p.samples = samples_;
  p.attachments = color_attachments();
  p.single_rgba8 = colors_.size() == 1 && colors_[0].format == ColorFormat::kRgba8;
  p.d24 = depth_format_ == DepthFormat::kD24;
  for (std::size_t i = 0; i < colors_.size(); ++i) {
    Attachment& a = colors_[i];
    p.formats[i] = a.format;
    for (int s = 0; s < samples_; ++s) {
      const auto u = static_cast<std::size_t>(s);
      if (a.format == ColorFormat::kRgba8)
        p.color[i][u] = samples_ == 1 ? a.rgba8->data() : a.rgba8_samples[u].data();
      else
        p.color[i][u] = samples_ == 1 ? a.rgba32f->data() : a.rgba32f_samples[u].data();
    }
  }
  for (int s = 0; s < samples_; ++s) {
    const auto u = static_cast<std::size_t>(s);
    p.depth[u] = depth_samples_[u].data();
    p.stencil[u] = stencil_samples_[u].data();
  }
}

const Framebuffer::Attachment& Framebuffer::attachment(int index) const {
  if (index < 0 || index >= color_attachments()) {
    throw_invalid_argument("colour attachment", index,
                           str_cat("the framebuffer has ", color_attachments()));
  }
  return colors_[static_cast<std::size_t>(index)];
}

ColorFormat Framebuffer::color_format(int index) const {
  return attachment(index).format;
}

namespace {

void check_format(int index, ColorFormat actual, ColorFormat wanted) {
  if (actual != wanted) {
    throw_invalid_argument(
        "colour attachment", index,
        actual == ColorFormat::kRgba8 ? "is RGBA8, not RGBA32F" : "is RGBA32F, not RGBA8");
  }
}

}  // namespace

const ImageRgba8& Framebuffer::color(int index) const {
  const Attachment& a = attachment(index);
  check_format(index, a.format, ColorFormat::kRgba8);
  return *a.rgba8;
}
ImageRgba8& Framebuffer::color(int index) {
  return const_cast<ImageRgba8&>(std::as_const(*this).color(index));
}
const ImageRgbaF32& Framebuffer::color_f32(int index) const {
  const Attachment& a = attachment(index);
  check_format(index, a.format, ColorFormat::kRgba32F);
  return *a.rgba32f;
}
ImageRgbaF32& Framebuffer::color_f32(int index) {
  return const_cast<ImageRgbaF32&>(std::as_const(*this).color_f32(index));
}

std::shared_ptr<ImageRgba8> Framebuffer::share_color(int index) {
  check_format(index, color_format(index), ColorFormat::kRgba8);
  return attachment(index).rgba8;
}

std::shared_ptr<ImageRgbaF32> Framebuffer::share_color_f32(int index) {
  check_format(index, color_format(index), ColorFormat::kRgba32F);
  return attachment(index).rgba32f;
}

ImageRgba8& Framebuffer::color_sample(int s, int index) {
  Attachment& a = attachment(index);
  check_format(index, a.format, ColorFormat::kRgba8);
  return samples_ == 1 ? *a.rgba8 : a.rgba8_samples[static_cast<std::size_t>(s)];
}

ImageRgbaF32& Framebuffer::color_sample_f32(int s, int index) {
  Attachment& a = attachment(index);
  check_format(index, a.format, ColorFormat::kRgba32F);
  return samples_ == 1 ? *a.rgba32f : a.rgba32f_samples[static_cast<std::size_t>(s)];
}

namespace {

template <typename Image>
void check_attached(const std::shared_ptr<Image>& image, int width, int height) {
  if (!image) throw_invalid_argument("attached image", "null", "needs an image");
  if (image->width() != width || image->height() != height) {
    throw_invalid_argument("attached image size", str_cat(image->width(), "×", image->height()),
                           str_cat("must match the framebuffer's ", width, "×", height));
  }
}

}  // namespace

void Framebuffer::attach_color(int index, std::shared_ptr<ImageRgba8> image) {
  check_attached(image, width_, height_);
  Attachment& a = attachment(index);
  if (index == 0 && front_)
    throw_invalid_argument("colour attachment", 0, "of a double-buffered framebuffer is its own");
  a.format = ColorFormat::kRgba8;
  a.rgba8 = std::move(image);
  a.rgba32f.reset();
  allocate_samples(a);
  update_planes();
}

void Framebuffer::attach_color(int index, std::shared_ptr<ImageRgbaF32> image) {
  check_attached(image, width_, height_);
  Attachment& a = attachment(index);
  if (index == 0 && front_)
    throw_invalid_argument("colour attachment", 0, "of a double-buffered framebuffer is its own");
  a.format = ColorFormat::kRgba32F;
  a.rgba32f = std::move(image);
  a.rgba8.reset();
  allocate_samples(a);
  update_planes();
}

void Framebuffer::clear_color(glm::vec4 rgba) {
  const Rgba8 c = to_rgba8(rgba);
  for (Attachment& a : colors_) {
    if (a.format == ColorFormat::kRgba8) {
      a.rgba8->fill(c);
      for (ImageRgba8& image : a.rgba8_samples) image.fill(c);
    } else {
      a.rgba32f->fill(rgba);
      for (ImageRgbaF32& image : a.rgba32f_samples) image.fill(rgba);
    }
  }
}

void Framebuffer::clear_depth(float depth) {
  const float stored =
      store_depth(depth_format_ == DepthFormat::kD24, std::clamp(depth, 0.0f, 1.0f));
  for (DepthImage& image : depth_samples_) image.fill(stored);
}

void Framebuffer::clear_stencil(std::uint8_t value) {
  for (StencilImage& image : stencil_samples_) image.fill(value);
}

// A pixel's resolved value: its only sample, or the mean of its samples — for RGBA8 the
// rounded integer mean (exact for 8-bit samples). resolve() and the reads share these, so a read
// of a multisampled framebuffer equals what resolve() stores.
Rgba8 Framebuffer::resolved_rgba8(const Attachment& a, int x, int y) const {
  if (samples_ == 1) return (*a.rgba8)(x, y);
  const auto n = static_cast<unsigned>(samples_);
  unsigned r = 0, g = 0, b = 0, al = 0;
  for (const ImageRgba8& image : a.rgba8_samples) {
    const Rgba8 p = image(x, y);
    r += p.r;
    g += p.g;
    b += p.b;
    al += p.a;
  }
  auto avg = [n](unsigned v) { return static_cast<std::uint8_t>((v + n / 2) / n); };
  return {avg(r), avg(g), avg(b), avg(al)};
}

glm::vec4 Framebuffer::resolved_f32(const Attachment& a, int x, int y) const {
  if (a.format == ColorFormat::kRgba8) return to_vec4(resolved_rgba8(a, x, y));
  if (samples_ == 1) return (*a.rgba32f)(x, y);
  glm::vec4 sum(0);
  for (const ImageRgbaF32& image : a.rgba32f_samples) sum += image(x, y);
  return sum / static_cast<float>(samples_);
}

void Framebuffer::resolve() {
  if (samples_ == 1) return;
  for (Attachment& a : colors_) {
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        if (a.format == ColorFormat::kRgba8)
          (*a.rgba8)(x, y) = resolved_rgba8(a, x, y);
        else
          (*a.rgba32f)(x, y) = resolved_f32(a, x, y);
      }
    }
  }
}

void Framebuffer::swap_buffers() {
  if (!front_)
    throw_invalid_argument("swap_buffers", "called", "the framebuffer is single-buffered");
  resolve();
  front_->swap(*colors_[0].rgba8);
  update_planes();
}

void Framebuffer::exchange_front() {
  if (!front_)
    throw_invalid_argument("exchange_front", "called", "the framebuffer is single-buffered");
  if (samples_ > 1)
    throw_invalid_argument("exchange_front", "called", "the framebuffer is multisampled");
  front_->swap(*colors_[0].rgba8);
  update_planes();
}

const ImageRgba8& Framebuffer::front() const {
  if (!front_) throw_invalid_argument("front", "image", "the framebuffer is single-buffered");
  return *front_;
}

void Framebuffer::check_rect(int x, int y, int w, int h) const {
  if (x < 0 || y < 0 || w < 0 || h < 0 || x > width_ - w || y > height_ - h) {
    throw_invalid_argument("read rectangle", str_cat(w, "×", h, " at (", x, ", ", y, ")"),
                           str_cat("must lie inside the ", width_, "×", height_, " framebuffer"));
  }
}

namespace {

// The pixels of [x, x + w) × [y, y + h) of an image.
template <typename Image>
Image copy_rect(const Image& image, int x, int y, int w, int h) {
  Image out(w, h);
  copy(image.sub(x, y, w, h), out.view());
  return out;
}

}  // namespace

ImageRgba8 Framebuffer::read_pixels(int x, int y, int w, int h, int index) const {
  check_rect(x, y, w, h);
  const Attachment& a = attachment(index);
  if (w == 0 || h == 0) return {};
  if (samples_ == 1 && a.format == ColorFormat::kRgba8) return copy_rect(*a.rgba8, x, y, w, h);
  ImageRgba8 out(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      out(i, j) = a.format == ColorFormat::kRgba8 ? resolved_rgba8(a, x + i, y + j)
                                                  : to_rgba8(resolved_f32(a, x + i, y + j));
    }
  }
  return out;
}

ImageRgbaF32 Framebuffer::read_pixels_f32(int x, int y, int w, int h, int index) const {
  check_rect(x, y, w, h);
  const Attachment& a = attachment(index);
  if (w == 0 || h == 0) return {};
  ImageRgbaF32 out(w, h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) out(i, j) = resolved_f32(a, x + i, y + j);
  }
  return out;
}

DepthImage Framebuffer::read_depth(int x, int y, int w, int h) const {
  check_rect(x, y, w, h);
  return w == 0 || h == 0 ? DepthImage{} : copy_rect(depth(), x, y, w, h);
}

StencilImage Framebuffer::read_stencil(int x, int y, int w, int h) const {
  check_rect(x, y, w, h);
  return w == 0 || h == 0 ? StencilImage{} : copy_rect(stencil(), x, y, w, h);
}

}  // namespace facet::pipeline
