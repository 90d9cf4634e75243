// Driving Cairo's image surface.
#include "reference/cairo_reference.hpp"

#include <cairo.h>

namespace facet::reference {

struct CairoCanvas::State {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  int width = 0, height = 0;
};

CairoCanvas::CairoCanvas(int width, int height, Rgba8 background)
    : state_(std::make_unique<State>()) {
  state_->width = width;
  state_->height = height;
  state_->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  state_->cr = cairo_create(state_->surface);
  cairo_set_source_rgba(state_->cr, background.r / 255.0, background.g / 255.0,
                        background.b / 255.0, background.a / 255.0);
  cairo_set_operator(state_->cr, CAIRO_OPERATOR_SOURCE);
  cairo_paint(state_->cr);
  cairo_set_operator(state_->cr, CAIRO_OPERATOR_OVER);
  // Facet's y axis points up.
  cairo_matrix_t flip;
  cairo_matrix_init(&flip, 1, 0, 0, -1, 0, height);
  cairo_set_matrix(state_->cr, &flip);
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(state_->cr);
  cairo_surface_destroy(state_->surface);
}

void CairoCanvas::set_antialias(bool on) {
  cairo_set_antialias(state_->cr, on ? CAIRO_ANTIALIAS_DEFAULT : CAIRO_ANTIALIAS_NONE);
}

void CairoCanvas::set_color(Rgba8 c) {
  cairo_set_source_rgba(state_->cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

void CairoCanvas::fill(const raster::Path& path, raster::FillRule rule) {
  cairo_t* cr = state_->cr;
  cairo_new_path(cr);
  for (const raster::Contour& c : path.contours()) {
    if (c.empty()) continue;
    cairo_move_to(cr, c[0].x, c[0].y);
    for (std::size_t i = 1; i < c.size(); ++i) cairo_line_to(cr, c[i].x, c[i].y);
    cairo_close_path(cr);
  }
  cairo_set_fill_rule(
      cr, rule == raster::FillRule::kEvenOdd ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING);
  cairo_fill(cr);
}

void CairoCanvas::stroke(std::span<const glm::dvec2> points, bool closed,
                         const raster::StrokeStyle& style) {
  cairo_t* cr = state_->cr;
  cairo_new_path(cr);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, points[i].x, points[i].y);
    else
      cairo_line_to(cr, points[i].x, points[i].y);
  }
  if (closed) cairo_close_path(cr);
  cairo_set_line_width(cr, style.width);
  cairo_set_miter_limit(cr, style.miter_limit);
  switch (style.cap) {
    case raster::LineCap::kButt:
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      break;
    case raster::LineCap::kRound:
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      break;
    case raster::LineCap::kSquare:
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
      break;
  }
  switch (style.join) {
    case raster::LineJoin::kMiter:
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
      break;
    case raster::LineJoin::kRound:
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      break;
    case raster::LineJoin::kBevel:
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_BEVEL);
      break;
  }
  cairo_stroke(cr);
}

void CairoCanvas::flush() {
  cairo_surface_flush(state_->surface);
}

ImageRgba8 CairoCanvas::image() {
  flush();
  const int w = state_->width, h = state_->height;
  const int stride = cairo_image_surface_get_stride(state_->surface);
  const unsigned char* data = cairo_image_surface_get_data(state_->surface);
  ImageRgba8 out(w, h);
  for (int r = 0; r < h; ++r) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(r) * stride);
    for (int x = 0; x < w; ++x) {
      // Premultiplied ARGB in native order; un-premultiply.
      const std::uint32_t p = row[x];
      const unsigned a = p >> 24;
      auto channel = [a](unsigned c) {
        return static_cast<std::uint8_t>(a == 0 ? 0 : (c * 255 + a / 2) / a);
      };
      out(x, h - 1 - r) = {channel((p >> 16) & 255), channel((p >> 8) & 255), channel(p & 255),
                           static_cast<std::uint8_t>(a)};
    }
  }
  return out;
}

}  // namespace facet::reference
