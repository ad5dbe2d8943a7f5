// Private: the integer (register-combiner) rungs' switches and test hooks.
//
// PIXLIT_PERPIXEL_TEXEL_MATRIX_INTEGER: whether the texel-matrix path is compiled at the
// integer rungs. variant_list.h adds those keys to every set when this is 1; kernel_combiners.inl
// implements them (shade_combiners dispatches on the path).
//
// The hooks run the lane code of one ISA on plain arrays so that
// tests/lighting/perpixel_integer_lanes_test.cpp can compare it, pixel for pixel, with the
// scalar models in combiners.h and cube_map.h on every compiled ISA. trilinear_hook runs
// fetch_bytes_mip and fetch_float_mip of one ISA on pixels given as uvd[pixel][6] = (u, v,
// du/dx, dv/dx, du/dy, dv/dy): bytes[pixel][4] and floats[pixel][4] (0..255). nearest_hook runs
// the nearest fetch (every rung's; texel_gather_near on AVX2 and AVX-512) on pixels given as
// uv[pixel][2], in blocks of the ISA's lanes from pixel 0: the texel words. They are defined in
// kernel_combiners.inl, i.e. once in each kernel_<isa>.cpp, in that ISA's namespace.
#ifndef PIXLIT_LIGHTING_SRC_PERPIXEL_INTEGER_RUNGS_H
#define PIXLIT_LIGHTING_SRC_PERPIXEL_INTEGER_RUNGS_H

#include <cstdint>

#include "pixlit/config.h"

#define PIXLIT_PERPIXEL_TEXEL_MATRIX_INTEGER 1

namespace pixlit {
namespace lighting {
struct KernelMips;
struct KernelTexture;
namespace detail {

inline constexpr int kRcHookMaxLights = 2;

// fetch_bytes_mip (kernel_combiners.inl, the integer rungs' trilinear) against
// fetch_float_mip (the float rungs'): max per-channel difference in 8-bit units, exclusive
// (derivation next to fetch_bytes_mip; perpixel_integer_lanes_test measures it).
inline constexpr float kTrilinearBytesMaxError = 4.0f;

// One batch of pixels through the surface-local combiner program (all values Rc9 ints).
struct RcHookCase {
    bool specular = false, self_shadow = false, base_texture = false, separate_specular = false;
    bool newton = true;                // l = L, vh = V before the Newton steps; else l = L, vh = H (cube bytes expanded)
    std::int32_t light_count = 1;      // 1..kRcHookMaxLights
    bool attenuated[kRcHookMaxLights] = {false, false};
    std::int32_t exponent = 1;         // reachable exponent (1..128)
    std::int32_t base[3] = {0, 0, 0}, alpha = 255;
    std::int32_t amb[kRcHookMaxLights][3] = {}, dif[kRcHookMaxLights][3] = {}, spc[kRcHookMaxLights][3] = {};
    std::int32_t count = 0;            // pixels
    const std::int32_t* n = nullptr;   // [pixel][3]
    const std::int32_t* l = nullptr;   // [light][pixel][3]
    const std::int32_t* vh = nullptr;  // newton: [pixel][3] (V); cube: [light][pixel][3] (H)
    const std::int32_t* att = nullptr; // [light][pixel], 0..255
    const std::int32_t* tex = nullptr; // [pixel][4], 0..255
};

// rc_ops_hook's outputs per element i (a, b, c Rc9, i.e. -255..255): mul(a, b),
// mul(|a|, |b|) by the unsigned product, output(a + b, half), dot3(v, v) and
// newton_step(v) (3 values) of v = (a, b, c).
inline constexpr int kRcOpsOutputs = 7;

}  // namespace detail

#define PIXLIT_PP_INT_HOOKS                                                                    \
    namespace pp_kernel {                                                                      \
    void rc_program_hook(const ::pixlit::lighting::detail::RcHookCase& c, std::uint32_t* rgba) noexcept; \
    void rc_ops_hook(const std::int16_t* a, const std::int16_t* b, const std::int16_t* c, std::int32_t count, \
                     std::int16_t* out) noexcept;                                              \
    void cube_lookup_hook(const std::uint8_t* texels, std::int32_t face_size, bool bilinear,  \
                          const float* xyz, std::int32_t count, std::uint8_t* rgb) noexcept;   \
    void trilinear_hook(const ::pixlit::lighting::KernelMips& m, const float* uvd, std::int32_t count, \
                        std::int32_t* bytes, float* floats) noexcept;                          \
    void nearest_hook(const ::pixlit::lighting::KernelTexture& t, const float* uv, std::int32_t count, \
                      std::uint32_t* texels) noexcept;                                         \
    }
namespace k_scalar {
PIXLIT_PP_INT_HOOKS
}
#if PIXLIT_ENABLE_SSE2
namespace k_sse2 {
PIXLIT_PP_INT_HOOKS
}
#endif
#if PIXLIT_ENABLE_AVX2
namespace k_avx2 {
PIXLIT_PP_INT_HOOKS
}
#endif
#if PIXLIT_ENABLE_AVX512
namespace k_avx512 {
PIXLIT_PP_INT_HOOKS
}
#endif
#if PIXLIT_ENABLE_NEON
namespace k_neon {
PIXLIT_PP_INT_HOOKS
}
#endif
#undef PIXLIT_PP_INT_HOOKS

}  // namespace lighting
}  // namespace pixlit

#endif
