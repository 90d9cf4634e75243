// GLUT's teapot (shapes.hpp), built as freeglut 3 builds it from the same ten patches of
// Newell's data: one quadrant of the rim, the body's two rows, the lid's two and the bottom
// (each turned about the pot's axis to the other three quadrants), and one side of the handle's
// two patches and the spout's two (each mirrored to the other side). The control points are
// turned to y up, centred (z − 1.575) and halved times the size in float; each patch is
// evaluated in float on an n × n grid (u down its rows, v along them) with the cubic Bernstein
// polynomials and their derivatives, the normal the unit cross product of the two tangents.
// The lid's and the bottom's pole rows, where the tangents vanish, get the axis as their
// normal. The triangles wind clockwise seen from outside, as the original GLUT's teapot's do
// (a program culling back faces must set glFrontFace(GL_CW) around it).
#include <GL/gl.h>

#include <cmath>

#include "facet/geom/teapot.hpp"
#include "facet/glut/shapes.hpp"

namespace facet::glut {
namespace {

// Newell's patches (geom/teapot.hpp, zero-based) that GLUT's ten are, in GLUT's order; the
// first six are turned to all four quadrants, the rest mirrored.
constexpr int kPatches[] = {0, 4, 8, 20, 24, 31, 12, 14, 16, 18};
constexpr int kTurned = 6;
constexpr int kLidTop = 3, kBottom = 5;  // the patches whose first row is a pole
constexpr float kCentre = 1.575f;        // half the pot's height above its base

using Grid = std::array<std::array<std::array<float, 3>, 4>, 4>;  // [row u][column v][xyz]

// GLUT's data is Newell's but for the lid's pole row, which it opens to
// (0, 0), (0, −0.002), (0.002, 0), (0, 0) at z = 3.15 so that no two of its points coincide.
Grid control_points(const geom::BezierPatch& patch, int which, float size) {
  Grid cp{};
  for (int i = 0; i < 16; ++i) {
    glm::dvec3 p = patch.points[static_cast<std::size_t>(i)];
    if (which == kLidTop && i == 1) p = {0.0, -0.002, 3.15};
    if (which == kLidTop && i == 2) p = {0.002, 0.0, 3.15};
    const auto x = static_cast<float>(p.x), y = static_cast<float>(p.y),
               z = static_cast<float>(p.z);
    cp[static_cast<std::size_t>(i / 4)][static_cast<std::size_t>(i % 4)] = {
        x * size / 2.0f, (z - kCentre) * size / 2.0f, -y * size / 2.0f};
  }
  return cp;
}

// The cubic Bernstein polynomials at n equal steps over [0, 1] (b0) and their derivatives (b1),
// each in freeglut's grouping of the products.
struct Bernstein {
  std::vector<std::array<float, 4>> b0, b1;
};

Bernstein bernstein(int n) {
  Bernstein b;
  for (int s = 0; s < n; ++s) {
    const float x = static_cast<float>(s) / (static_cast<float>(n) - 1.0f);
    const float ix = 1.0f - x;
    const float ix2 = ix * ix, x2 = x * x;
    b.b0.push_back({ix * ix2, 3 * x * ix2, 3 * x2 * ix, x * x2});
    b.b1.push_back({-3 * ix2, 3 * ix2 - 6 * x * ix, 6 * x * ix - 3 * x2, 3 * x2});
  }
  return b;
}

// The patch's n × n points and unit normals, row by row.
void evaluate(const Grid& cp, const Bernstein& b, int n, std::vector<float>& points,
              std::vector<float>& normals) {
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      const auto& bu0 = b.b0[static_cast<std::size_t>(u)];
      const auto& bu1 = b.b1[static_cast<std::size_t>(u)];
      const auto& bv0 = b.b0[static_cast<std::size_t>(v)];
      const auto& bv1 = b.b1[static_cast<std::size_t>(v)];
      std::array<float, 3> p{}, along_v{}, along_u{};
      for (std::size_t i = 0; i < 4; ++i) {
        std::array<float, 3> row{}, row_dv{};  // row i at v, and its derivative in v
        for (std::size_t j = 0; j < 4; ++j) {
          for (std::size_t k = 0; k < 3; ++k) {
            row[k] += bv0[j] * cp[i][j][k];
            row_dv[k] += bv1[j] * cp[i][j][k];
          }
        }
        for (std::size_t k = 0; k < 3; ++k) {
          p[k] += bu0[i] * row[k];
          along_v[k] += bu0[i] * row_dv[k];
          along_u[k] += bu1[i] * row[k];
        }
      }
      std::array<float, 3> nrm = {along_v[1] * along_u[2] - along_v[2] * along_u[1],
                                  along_v[2] * along_u[0] - along_v[0] * along_u[2],
                                  along_v[0] * along_u[1] - along_v[1] * along_u[0]};
      const auto length = static_cast<float>(
          std::sqrt(static_cast<double>(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2])));
      for (float& c : nrm) c /= length;
      points.insert(points.end(), p.begin(), p.end());
      normals.insert(normals.end(), nrm.begin(), nrm.end());
    }
  }
}

// The patch's grid (the last n·n points of `values`) turned about y by 90°, 180° and 270°.
void add_turned(std::vector<float>& values, int n) {
  const std::size_t count = static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * 3;
  const std::size_t start = values.size() - count;
  for (int quarter = 1; quarter <= 3; ++quarter) {
    for (std::size_t o = 0; o < count; o += 3) {
      const float x = values[start + o], y = values[start + o + 1], z = values[start + o + 2];
      if (quarter == 1) values.insert(values.end(), {z, y, -x});
      if (quarter == 2) values.insert(values.end(), {-x, y, -z});
      if (quarter == 3) values.insert(values.end(), {-z, y, x});
    }
  }
}

// The patch's grid mirrored in z = 0, its rows in reverse order (so that it winds as the
// original does).
void add_mirrored(std::vector<float>& values, int n) {
  const std::size_t row = static_cast<std::size_t>(n) * 3;
  const std::size_t start = values.size() - row * static_cast<std::size_t>(n);
  for (int u = 0; u < n; ++u) {
    const std::size_t from = start + static_cast<std::size_t>(n - 1 - u) * row;
    for (std::size_t i = 0; i < row; i += 3)
      values.insert(values.end(), {values[from + i], values[from + i + 1], -values[from + i + 2]});
  }
}

}  // namespace

Shape teapot(float size, Style style) {
  const int n = style == Style::kSolid ? 8 : 10;
  const Bernstein b = bernstein(n);
  const std::vector<geom::BezierPatch> newell = geom::newell_patches();
  Shape s;
  int patches = 0;
  for (int k = 0; k < static_cast<int>(std::size(kPatches)); ++k) {
    evaluate(control_points(newell[static_cast<std::size_t>(kPatches[k])], k, size), b, n,
             s.vertices, s.normals);
    if (k == kLidTop || k == kBottom) {
      const std::size_t first_row = s.normals.size() - static_cast<std::size_t>(n * n * 3);
      for (int v = 0; v < n; ++v) {
        float* normal = &s.normals[first_row + static_cast<std::size_t>(v) * 3];
        normal[0] = 0.0f;
        normal[1] = k == kLidTop ? 1.0f : -1.0f;
        normal[2] = 0.0f;
      }
    }
    if (k < kTurned) {
      add_turned(s.vertices, n);
      add_turned(s.normals, n);
      patches += 4;
    } else {
      add_mirrored(s.vertices, n);
      add_mirrored(s.normals, n);
      patches += 2;
    }
  }

  const int per_patch = n * n;
  if (style == Style::kWire) {
    // A strip down each column of every patch, then one along each row.
    ShapeDraw d{GL_LINE_STRIP, patches * n * 2, n, {}};
    for (int p = 0; p < patches; ++p) {
      for (int c = 0; c < n; ++c) {
        for (int r = 0; r < n; ++r)
          d.indices.push_back(static_cast<std::uint16_t>(p * per_patch + r * n + c));
      }
    }
    for (int p = 0; p < patches; ++p) {
      for (int i = 0; i < per_patch; ++i)
        d.indices.push_back(static_cast<std::uint16_t>(p * per_patch + i));
    }
    s.draws.push_back(std::move(d));
    return s;
  }
  // Texture coordinates (u, v) over each patch; two triangles a grid square, ABC ACD with B and
  // C on the row below.
  for (int p = 0; p < patches; ++p) {
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        s.texcoords.push_back(static_cast<float>(r) / (static_cast<float>(n) - 1.0f));
        s.texcoords.push_back(static_cast<float>(c) / (static_cast<float>(n) - 1.0f));
      }
    }
  }
  ShapeDraw d{GL_TRIANGLES, 1, patches * (n - 1) * (n - 1) * 6, {}};
  for (int p = 0; p < patches; ++p) {
    for (int r = 0; r < n - 1; ++r) {
      for (int c = 0; c < n - 1; ++c) {
        const int a = p * per_patch + r * n + c, below = a + n;
        for (int i : {a, below, below + 1, a, below + 1, a + 1})
          d.indices.push_back(static_cast<std::uint16_t>(i));
      }
    }
  }
  s.draws.push_back(std::move(d));
  return s;
}

}  // namespace facet::glut
