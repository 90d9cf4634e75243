// The implementation-dependent limits Facet's GL reports through glGet (GL 1.5 table 6.32 on).
// Where the spec gives a minimum, Facet's value is at least that; where programs are known to
// depend on Mesa's value, Facet uses Mesa's.
#pragma once

namespace facet::gl {

inline constexpr int kMaxTextureUnits = 4;
inline constexpr int kMaxLights = 8;
inline constexpr int kMaxVertexAttribs = 16;  // GL 3.3's minimum, and Mesa's
inline constexpr int kMaxClipPlanes = 8;      // the spec's minimum is 6; Mesa has 8
inline constexpr int kMaxModelviewStackDepth = 32;
inline constexpr int kMaxProjectionStackDepth = 32;  // the spec's minimum is 2; Mesa has 32
inline constexpr int kMaxTextureStackDepth = 10;
inline constexpr int kMaxAttribStackDepth = 16;
inline constexpr int kMaxClientAttribStackDepth = 16;
inline constexpr int kMaxNameStackDepth = 64;
inline constexpr int kMaxListNesting = 64;
inline constexpr int kMaxEvalOrder = 30;
inline constexpr int kMaxTextureSize = 8192;
inline constexpr int kMax3dTextureSize = 2048;
inline constexpr int kMaxCubeMapTextureSize = 8192;
inline constexpr int kMaxPixelMapTable = 256;
inline constexpr int kMaxViewportDims = 16384;
inline constexpr int kSubpixelBits = 8;
inline constexpr float kMaxPointSize = 255;
inline constexpr float kMaxLineWidth = 255;

}  // namespace facet::gl
