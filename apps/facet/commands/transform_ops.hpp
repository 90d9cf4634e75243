// The transformation operations `facet trace transform --op` accepts, parsed into matrices:
//   translate TX TY [TZ]            scale SX SY [SZ] [about X,Y[,Z]]
//   rotate DEG [about X,Y]  (2D)    rotate DEG axis x|y|z  or  rotate DEG axis X1,Y1,Z1 X2,Y2,Z2
//   shear x|y A [REF]  (2D: REF is the fixed line)     shear x|y|z A B  (3D)
//   reflect x|y|origin|y=x|y=-x|line M B  (2D)         reflect xy|yz|zx|origin|plane NX,NY,NZ D
//   matrix a,b,c,…  (9 or 16 values, row by row, in the printed convention)
#pragma once

#include <string>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "facet/core/trace.hpp"

namespace facet::cli {

struct TransformOp {
  std::string text;    // as given
  glm::dmat3 m2{1.0};  // the column-vector matrix, for dim 2
  glm::dmat4 m3{1.0};  // for dim 3
  Trace derivation;    // how the matrix was built, where that takes steps (arbitrary axes)
};

// `row_convention`: a `matrix` op is given in row-vector form (p' = p·M) and is transposed.
// Throws kInvalidArgument naming the operation and what is wrong with it.
TransformOp parse_transform_op(const std::string& text, int dim, bool row_convention);

}  // namespace facet::cli
