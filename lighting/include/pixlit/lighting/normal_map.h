// Tangent-space normal maps: the unsigned encoding n * 0.5 + 0.5 (encode_unorm8 and
// decode_unorm8 in core/texture.h state its rounding and how -1, 0 and 1 round-trip), decode
// to float and to fixed point, and generation from a height map with a bump scale.
//
// Tangent space of a map: +x along +u (texel columns), +y along +v (rows, in memory order),
// +z out of the surface; this is the frame T, B, N of tangent_frame.h.
#ifndef PIXLIT_LIGHTING_NORMAL_MAP_H
#define PIXLIT_LIGHTING_NORMAL_MAP_H

#include <cstdint>

#include <glm/vec3.hpp>

#include "pixlit/core/fixed.h"
#include "pixlit/core/status.h"
#include "pixlit/core/texture.h"
#include "pixlit/lighting/sampling.h"

namespace pixlit {

// Encode a vector (clamped per component to [-1, 1]; not renormalised) to R, G, B bytes.
Texel8 encode_normal(glm::vec3 n) noexcept;

// Decode R, G, B to floats, exact (each component k * 2/255 - 1); not renormalised: the length
// of a decoded unit normal is within 1 +- 0.0068 (three components each off by <= 1/255).
glm::vec3 decode_normal(Texel8 c) noexcept;
// Decoded and renormalised (exact 1/sqrt; a zero vector gives +z).
glm::vec3 decode_normal_unit(Texel8 c) noexcept;

// Fixed point: each component round((2 byte - 255) / 255 * 2^15), ties up, saturated to
// Q1_15's [-1, 1 - 2^-15]: error <= 2^-15 against the exact decode (byte 255 gives
// 1 - 2^-15, the largest Q1_15). Integers only.
struct NormalQ15 {
    Q1_15 x, y, z;
};
NormalQ15 decode_normal_q15(Texel8 c) noexcept;
Q1_15 decode_unorm8_q15(std::uint8_t b) noexcept;

enum class HeightFilter : std::uint8_t {
    central_difference,   // dh/dx = (h[x+1] - h[x-1]) / 2
    sobel,                // 3x3 Sobel, divided by 8 so that it measures the same slope
};

// Normal map from a height map, the way GeForce-era tools made them: h = byte / 255 of the
// height's first channel (any format: l8 typically), slopes per texel by `filter`, and
// n = normalise(-bump_scale * dh/dx, -bump_scale * dh/dy, 1), encoded. bump_scale is the
// height, in texel widths, of a full 0..255 step. Neighbours beyond the edge wrap (repeat:
// for tiling maps) or clamp. out: rgb8, rgba8 (alpha 255) or rg8, the same size as height.
// Errors: validate() failures of either view; invalid_size (sizes differ); unsupported_format
// (out l8 or rgb565); non_finite (bump_scale NaN/Inf).
Status normal_map_from_height(const TextureView& height, const MutableTextureView& out,
                              float bump_scale, TextureWrap wrap,
                              HeightFilter filter = HeightFilter::central_difference) noexcept;

}  // namespace pixlit

#endif
