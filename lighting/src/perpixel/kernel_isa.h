// Private: the per-ISA tables of compiled per-pixel variants.
#ifndef PIXLIT_LIGHTING_SRC_PERPIXEL_KERNEL_ISA_H
#define PIXLIT_LIGHTING_SRC_PERPIXEL_KERNEL_ISA_H

#include <cstddef>

#include "pixlit/core/status.h"
#include "pixlit/lighting/perpixel.h"
#include "pixlit/raster/raster.h"

namespace pixlit {
namespace lighting {
namespace detail {

using DrawFn = Status (*)(raster::Rasterizer& r, const raster::DrawCall& call, const KernelUniforms& u);

// Texel matrix, rung none, directional lights and an infinite viewer: n is never normalised,
// so n . l = (M t) . l = t . (M^T l) for the interpolated frame M (rows T, B, N) and the
// texel's decoded normal t, with l a per-draw constant. M^T l is affine in M, so it is
// interpolated like M's rows: the vertex stage writes the rows' dots with L and with H
// (3 varyings each) instead of the 9 rows, and the shader forms each dot product from the
// texel in 5 operations instead of moving the texel to eye space first. The same real
// number; the roundings differ (a few ulp of each dot; the self-shadow term's N . L is the
// interpolated third dot instead of the dot of the interpolated N row). Taken only where it
// needs no more varyings than the rows (one light with specular; up to three without).
constexpr bool texel_dots(const VariantKey& k) {
    const bool spec = (k.features & kFeatSpecular) != 0;
    return k.path == Path::texel_matrix && k.rung == Rung::none && (k.features & kFeatNormalMap) != 0 &&
           (k.features & kFeatLocalViewer) == 0 && k.positional_mask == 0 && k.light_count >= 1 &&
           k.light_count * (spec ? 6 : 3) <= 9;
}

// The varying slots of a variant: a function of its key only, so the kernel of a variant
// knows them at compile time (PerPixelShader::kLay) and render.cpp writes the same layout.
constexpr VaryingLayout layout_for(const VariantKey& k) {
    VaryingLayout l;
    std::int32_t n = 0;
    const bool textured = (k.features & (kFeatNormalMap | kFeatBaseTexture)) != 0;
    switch (k.path) {
        case Path::per_vertex:
            l.primary = n;
            n += 3;
            l.secondary = n;
            n += 3;
            if (textured) {
                l.uv = uv_slot(k.path);
                n = l.uv + 2;
            }
            break;
        case Path::surface_local:
            l.uv = uv_slot(k.path);
            n = l.uv + 2;
            l.view = n;
            n += 3;
            for (int i = 0; i < k.light_count; ++i) {
                l.light[i] = n;
                n += 3;
            }
            for (int i = 0; i < k.light_count; ++i)
                if ((k.positional_mask >> i) & 1) l.atten[i] = n++;
            break;
        case Path::texel_matrix:
        case Path::reference:
            l.uv = uv_slot(k.path);
            if (texel_dots(k)) {
                n = l.uv + 2;
                for (int i = 0; i < k.light_count; ++i) {
                    l.light[i] = n;
                    n += 3;
                    if (k.features & kFeatSpecular) {
                        l.half[i] = n;
                        n += 3;
                    }
                }
                break;
            }
            n = l.uv + 2;
            // p_eye only feeds light and view vectors of positional lights / a local viewer
            // (the float kernel's kNeedsPosition; the integer texel-matrix kernel of
            // kernel_combiners.inl reads it unconditionally, so it keeps the slot).
            if (k.positional_mask != 0 || (k.features & kFeatLocalViewer) != 0 || is_integer_rung(k.rung)) {
                l.position = n;
                n += 3;
            }
            l.frame = n;
            n += 9;
            if (!(k.features & kFeatPerPixelAttenuation))
                for (int i = 0; i < k.light_count; ++i)
                    if ((k.positional_mask >> i) & 1) l.atten[i] = n++;
            break;
    }
    l.count = n;
    return l;
}

struct VariantEntry {
    VariantCode code;
    DrawFn draw;
};

struct VariantTable {
    const VariantEntry* entries;
    std::size_t count;
};

// One table per part of each ISA's kernels (kernel_part.h): variants_<isa>() is part 0,
// variants_<isa>_p<N>() part N.
#define PIXLIT_PP_DECLARE_TABLES(isa)                      \
    VariantTable variants_##isa() noexcept;                \
    VariantTable variants_##isa##_p1() noexcept;           \
    VariantTable variants_##isa##_p2() noexcept;           \
    VariantTable variants_##isa##_p3() noexcept;
PIXLIT_PP_DECLARE_TABLES(scalar)
#if PIXLIT_ENABLE_SSE2
PIXLIT_PP_DECLARE_TABLES(sse2)
#endif
#if PIXLIT_ENABLE_AVX2
PIXLIT_PP_DECLARE_TABLES(avx2)
#endif
#if PIXLIT_ENABLE_AVX512
PIXLIT_PP_DECLARE_TABLES(avx512)
#endif
#if PIXLIT_ENABLE_NEON
PIXLIT_PP_DECLARE_TABLES(neon)
#endif
#undef PIXLIT_PP_DECLARE_TABLES

// The parts of one ISA's kernels (count = PIXLIT_KERNEL_PARTS).
struct KernelTables {
    VariantTable part[4];
    int count;
};

// The kernel of `code`, from whichever part holds it; null if it was not compiled.
inline DrawFn find_draw(const KernelTables& t, VariantCode code) noexcept {
    for (int p = 0; p < t.count; ++p)
        for (std::size_t e = 0; e < t.part[p].count; ++e)
            if (t.part[p].entries[e].code == code && t.part[p].entries[e].draw != nullptr) return t.part[p].entries[e].draw;
    return nullptr;
}

// Test hook: the lane pow of the kernel (scalar build), for its error bound.
void kernel_pow_scalar(const float* x, float e, float* out, int n) noexcept;
// Test hook: the integer-exponent lane pow (repeated squaring), n in 1..128.
void kernel_pow_int_scalar(const float* x, std::int32_t n, float* out, int count) noexcept;

}  // namespace detail
}  // namespace lighting
}  // namespace pixlit

#endif
