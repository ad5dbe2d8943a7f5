// The GL lighting equation (gl_lighting.h) in integer arithmetic only, for cores without an
// FPU. Setup (prepare_fixed) converts a PreparedLighting<double> once per draw (soft float on
// such a core, a few hundred operations); the per-vertex evaluation uses int32/int64 adds,
// multiplies, shifts, one integer square root per normalised vector and one 64-bit division
// per vector component and per attenuation. Results are the same bits on every platform.
//
// Formats (core/fixed.h names, plus one local format):
//   positions, distances, attenuation coefficients   Q16_16 (|coordinate| < kMaxFixedCoordinate)
//   unit vectors, normals, dot products, powers      Q2_30  (normals with |n| <= 1: n.h is
//                                                           clamped to 1, so a longer normal,
//                                                           possible only without GL_NORMALIZE,
//                                                           gets less specular than GL's)
//   colours, products of colours, att * spot         Q8_24  (colour products in (-32, 32),
//                                                           att * spot < 128, saturated above)
//   exponents (shininess, spot)                      UQ8_24 (0..128)
// Every right shift rounds to nearest, ties toward +inf.
//
// Error against the double evaluation (measured by tests/lighting/gl_fixed_test.cpp on random
// states, vertices and normals inside the ranges above, away from the spot-cone edge and from
// n.VP = 0 where the equation itself is discontinuous):
//   |colour_8bit - 255 * colour_double| <= 0.5 (final rounding) + 0.1 (arithmetic) LSB.
// The power x^e (specular and spot) is exp2(e * log2(x)) with 257-entry log2 and exp2 tables and
// linear interpolation: absolute error <= 1e-4 (0.026 of an 8-bit step) for x in [0, 1],
// e in [0, 128], tested (measured 5.5e-5). Why: the interpolated log2(m) errs by at most
// h^2/8 * |d2 log2 m| = 2^-16/8 * 1.44/m^2; x^e is only large where x is near 1, i.e. m near 2,
// where that is 6.9e-7, times e = 128 and ln 2 gives 6e-5 relative; exp2 interpolation adds
// 1.8e-6.
#ifndef PIXLIT_LIGHTING_GL_FIXED_H
#define PIXLIT_LIGHTING_GL_FIXED_H

#include <cstdint>

#include "pixlit/core/fixed.h"
#include "pixlit/core/status.h"
#include "pixlit/lighting/gl_lighting.h"

namespace pixlit::gl {

using Q8_24 = Fixed<8, 24, std::int32_t>;     // colours and colour products, [-128, 128)
using UQ8_24 = Fixed<8, 24, std::uint32_t>;   // exponents, [0, 256)
using FxPosition = Q16_16;
using FxUnit = Q2_30;
using FxColor = Q8_24;

// Positions (vertices, lights, eye) must satisfy |x| < 4096 so that a difference of two has
// < 2^29 raw units and a squared length of it fits int64 with room for three terms.
inline constexpr double kMaxFixedCoordinate = 4096.0;
static_assert(2.0 * kMaxFixedCoordinate * 65536.0 <= 536870912.0, "a position difference fits 2^29 raw units");
inline constexpr double kMaxFixedColorProduct = 32.0;  // |a_cm a_cl|, |d_cm d_cl|, |s_cm s_cl|, |base|
static_assert(kMaxFixedColorProduct * 16777216.0 * 4.0 <= 2147483648.0,
              "ambient + 2 * diffuse in Q8_24 stays below 2^31, so att * term fits int64");

struct FixedLight {
    std::int32_t position[3] = {0, 0, 0};        // Q16_16 point, or Q2_30 unit direction
    std::int32_t spot_direction[3] = {0, 0, 0};  // Q2_30
    std::int32_t cos_cutoff = 0;                 // Q2_30
    std::uint32_t spot_exponent = 0;             // UQ8_24
    std::int32_t k0 = 0, k1 = 0, k2 = 0;         // Q16_16
    bool positional = false, spot = false, attenuated = false;
    std::int32_t ambient_product[2][3] = {};     // Q8_24, per face
    std::int32_t diffuse_product[2][3] = {};
    std::int32_t specular_product[2][3] = {};
};

struct PreparedLightingFixed {
    int count = 0;
    FixedLight light[kMaxLights];
    std::int32_t base[2][3] = {};     // Q8_24
    std::int32_t alpha[2] = {0, 0};   // Q8_24
    std::uint32_t shininess[2] = {0, 0};  // UQ8_24
    std::int32_t eye_direction[3] = {0, 0, 0};  // Q2_30
    std::int32_t eye_position[3] = {0, 0, 0};   // Q16_16
    std::int32_t distance_scale = 0;            // Q16_16
    bool local_viewer = false;
    bool separate_specular = false;
};

// From the float-free equivalent of p. Errors: null_pointer; invalid_value when p uses colour
// material (not in the fixed-point form) or a value outside the ranges above.
Status prepare_fixed(const PreparedLighting<double>& p, PreparedLightingFixed* out) noexcept;

struct LitColor8 {
    Unorm8 primary[4];
    Unorm8 secondary[4];
};

// v: vertex position in the prepared space; n: normal as lighting uses it. back: back face.
LitColor8 light_vertex_fixed(const PreparedLightingFixed& p, const FxPosition v[3], const FxUnit n[3],
                             bool back) noexcept;

// x^e for x in [0, 1] (Q2_30, clamped), e in [0, 128] (UQ8_24); 0^0 = 1. Error above.
FxUnit fixed_power(FxUnit x, UQ8_24 e) noexcept;

}  // namespace pixlit::gl

#endif
