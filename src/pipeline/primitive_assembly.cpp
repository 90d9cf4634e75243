// The vertex orders of each primitive type.
#include "facet/pipeline/primitive_assembly.hpp"

namespace facet::pipeline {
namespace {

void assemble_run(Primitive primitive, std::span<const std::uint32_t> v, bool last,
                  QuadDiagonal diagonal, std::vector<AssembledTriangle>& out) {
  const std::size_t n = v.size();
  auto emit = [&](std::size_t a, std::size_t b, std::size_t c, std::uint8_t provoking,
                  std::uint8_t edges = 0b111) {
    out.push_back({{v[a], v[b], v[c]}, provoking, edges});
  };
  switch (primitive) {
    case Primitive::kTriangles:
      for (std::size_t i = 0; i + 2 < n; i += 3) emit(i, i + 1, i + 2, last ? 2 : 0);
      return;
    case Primitive::kTriangleStrip:
      // Triangle i is (i, i+1, i+2), with the first two swapped when i is odd; its provoking
      // vertex is i+2 (last) or i (first).
      for (std::size_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0)
          emit(i, i + 1, i + 2, last ? 2 : 0);
        else
          emit(i + 1, i, i + 2, last ? 2 : 1);
      }
      return;
    case Primitive::kTriangleFan:
      for (std::size_t i = 1; i + 1 < n; ++i) emit(0, i, i + 1, last ? 2 : 1);
      return;
    case Primitive::kQuads:
      // A quad's provoking vertex is its last under either convention (GL 1.x): split along its
      // 1–3 diagonal, both halves share that vertex. The diagonal, 3→1 in the first half and
      // 1→3 in the second, is no edge of the quad; nor is 0–2 in the other split.
      for (std::size_t i = 0; i + 3 < n; i += 4) {
        if (diagonal == QuadDiagonal::kThroughLast) {
          emit(i, i + 1, i + 3, 2, 0b101);
          emit(i + 1, i + 2, i + 3, 2, 0b011);
        } else {
          emit(i, i + 1, i + 2, 2, 0b011);
          emit(i, i + 2, i + 3, 2, 0b110);
        }
      }
      return;
    case Primitive::kQuadStrip:
      // Quad i is 2i, 2i+1, 2i+3, 2i+2; its provoking vertex is 2i+3.
      // Split along its 2i → 2i+3 diagonal, which is no edge of the quad.
      for (std::size_t i = 0; i + 3 < n; i += 2) {
        emit(i, i + 1, i + 3, last ? 2 : 0, 0b011);
        emit(i, i + 3, i + 2, last ? 1 : 0, 0b110);
      }
      return;
    case Primitive::kPoints:
    case Primitive::kLines:
    case Primitive::kLineStrip:
    case Primitive::kLineLoop:
      return;  // not triangles
    case Primitive::kPolygon:
      // A convex polygon as a fan; flat shading takes its first vertex. Of each triangle
      // (0, i, i+1), the edge i → i+1 is the polygon's, 0 → i only for the first and i+1 → 0
      // only for the last.
      for (std::size_t i = 1; i + 1 < n; ++i) {
        const auto edges =
            static_cast<std::uint8_t>(0b010 | (i == 1 ? 0b001 : 0) | (i + 2 == n ? 0b100 : 0));
        emit(0, i, i + 1, 0, edges);
      }
      return;
  }
}

}  // namespace

void assemble_lines(Primitive primitive, std::span<const std::uint32_t> indices,
                    std::optional<std::uint32_t> restart, ProvokingVertex provoking,
                    std::vector<AssembledLine>& out) {
  const std::uint8_t pv = provoking == ProvokingVertex::kLast ? 1 : 0;
  auto run = [&](std::span<const std::uint32_t> v) {
    const std::size_t n = v.size();
    if (primitive == Primitive::kLines) {
      for (std::size_t i = 0; i + 1 < n; i += 2) out.push_back({{v[i], v[i + 1]}, pv});
      return;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) out.push_back({{v[i], v[i + 1]}, pv, i == 0});
    if (primitive == Primitive::kLineLoop && n > 2) out.push_back({{v[n - 1], v[0]}, pv, false});
  };
  std::size_t start = 0;
  for (std::size_t i = 0; i <= indices.size(); ++i) {
    if (i == indices.size() || (restart && indices[i] == *restart)) {
      run(indices.subspan(start, i - start));
      start = i + 1;
    }
  }
}

void assemble_triangles(Primitive primitive, std::span<const std::uint32_t> indices,
                        std::optional<std::uint32_t> restart, ProvokingVertex provoking,
                        QuadDiagonal diagonal, std::vector<AssembledTriangle>& out) {
  const bool last = provoking == ProvokingVertex::kLast;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= indices.size(); ++i) {
    if (i == indices.size() || (restart && indices[i] == *restart)) {
      assemble_run(primitive, indices.subspan(start, i - start), last, diagonal, out);
      start = i + 1;
    }
  }
}

}  // namespace facet::pipeline
