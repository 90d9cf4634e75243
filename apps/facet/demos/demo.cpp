// The demos: the colour-model plate and its three panels on their own.
#include "demos/demo.hpp"

#include <array>

#include "demos/color_panels.hpp"
#include "demos/painter.hpp"

namespace facet::demos {
namespace {

const glm::dvec3 kBackground(0.1);

ImageRgba8 render_panels(int width, int height, std::vector<PanelFunction> functions,
                         ThreadPool& pool) {
  const std::vector<Panel> panels = layout_row(width, height, std::move(functions));
  return paint(width, height, kBackground, panels, pool);
}

ImageRgba8 color_plate(int width, int height, ThreadPool& pool) {
  return render_panels(width, height, {hsv_wheel, rgb_cube, chromaticity_diagram}, pool);
}
ImageRgba8 hsv_wheel_demo(int width, int height, ThreadPool& pool) {
  return render_panels(width, height, {hsv_wheel}, pool);
}
ImageRgba8 rgb_cube_demo(int width, int height, ThreadPool& pool) {
  return render_panels(width, height, {rgb_cube}, pool);
}
ImageRgba8 chromaticity_demo(int width, int height, ThreadPool& pool) {
  return render_panels(width, height, {chromaticity_diagram}, pool);
}

constexpr std::array kDemos{
    Demo{"color-plate",
         "the colour models: HSV hexcone as a wheel, RGB cube, CIE xy chromaticity diagram", 960,
         360, color_plate},
    Demo{"hsv-wheel", "the HSV hexcone seen from above: hue by angle, saturation by radius", 512,
         512, hsv_wheel_demo},
    Demo{"rgb-cube", "the RGB cube in isometric view down the grey diagonal", 512, 512,
         rgb_cube_demo},
    Demo{"chromaticity", "the CIE 1931 xy chromaticity diagram with the sRGB gamut and D65", 512,
         512, chromaticity_demo},
};

}  // namespace

std::span<const Demo> all_demos() noexcept {
  return kDemos;
}

const Demo* find_demo(std::string_view name) noexcept {
  for (const Demo& d : kDemos) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

const Demo& default_demo() noexcept {
  return kDemos[0];
}

}  // namespace facet::demos
