// Private: the list of compiled variant keys. Which sets are in it is build-time
// configuration: PIXLIT_VARIANTS (CMake cache, "all" or a list of set names) becomes the
// PIXLIT_PERPIXEL_SET_* macros of the generated pixlit_perpixel_variants.h.
#ifndef PIXLIT_LIGHTING_SRC_PERPIXEL_VARIANT_LIST_H
#define PIXLIT_LIGHTING_SRC_PERPIXEL_VARIANT_LIST_H

#include <cstddef>

#include "integer_rungs.h"
#include "pixlit_perpixel_variants.h"
#include "pixlit/lighting/variant.h"

namespace pixlit {
namespace lighting {
namespace detail {

// Every path at every rung it supports, for one light/feature configuration: per_vertex,
// surface_local x 6 rungs, texel_matrix x 4 float rungs (+2 integer, integer_rungs.h),
// reference = 12 or 14 keys.
struct SetBuilder {
    VariantCode codes[12 * 8] = {};
    std::size_t count = 0;

    constexpr void add(VariantKey k) {
        const VariantCode c = encode(canonical(k));
        for (std::size_t i = 0; i < count; ++i)
            if (codes[i] == c) return;
        codes[count++] = c;
    }
    constexpr void add_all_paths(std::uint8_t lights, std::uint8_t positional, std::uint16_t features) {
        VariantKey k;
        k.light_count = lights;
        k.positional_mask = positional;
        k.features = features;
        k.path = Path::per_vertex;
        add(k);
        k.path = Path::reference;
        add(k);
        k.path = Path::surface_local;
        for (int r = 0; r < kRungCount; ++r) {
            k.rung = static_cast<Rung>(r);
            add(k);
        }
        k.path = Path::texel_matrix;
        const Rung tm_rungs[] = {Rung::float_exact, Rung::float_fast, Rung::cube_map, Rung::none};
        for (Rung r : tm_rungs) {
            k.rung = r;
            add(k);
        }
#if PIXLIT_PERPIXEL_TEXEL_MATRIX_INTEGER
        k.rung = Rung::combiner_newton;
        add(k);
        k.rung = Rung::register_combiners;
        add(k);
#endif
    }
};

// The demo scene: a spot light and an attenuated positional light (per-pixel attenuation in
// the texel-matrix path) and a directional light, everything on.
inline constexpr std::uint16_t kDemoFeatures = kFeatSpot | kFeatAttenuation | kFeatSpecular |
                                               kFeatSeparateSpecular | kFeatLocalViewer |
                                               kFeatNormalMap | kFeatBaseTexture | kFeatSelfShadow |
                                               kFeatPerPixelAttenuation;
// quad-dir: one directional light, infinite viewer, diffuse and specular.
inline constexpr std::uint16_t kQuadDirFeatures = kFeatSpecular | kFeatNormalMap | kFeatSelfShadow;
// diffuse-only directional: the "unused features cost nothing" comparison.
inline constexpr std::uint16_t kDiffuseDirFeatures = kFeatNormalMap | kFeatSelfShadow;
// quad-spot: two positional lights with attenuation, one a spot, local viewer, separate specular.
inline constexpr std::uint16_t kQuadSpotFeatures = kFeatSpot | kFeatAttenuation | kFeatSpecular |
                                                   kFeatSeparateSpecular | kFeatLocalViewer |
                                                   kFeatNormalMap | kFeatSelfShadow |
                                                   kFeatPerPixelAttenuation;

constexpr SetBuilder build_compiled_set() {
    SetBuilder b;
#if PIXLIT_PERPIXEL_SET_DEMO
    b.add_all_paths(3, 0x3, kDemoFeatures);
#endif
#if PIXLIT_PERPIXEL_SET_QUAD_DIR
    b.add_all_paths(1, 0x0, kQuadDirFeatures);
#endif
#if PIXLIT_PERPIXEL_SET_DIFFUSE_DIR
    b.add_all_paths(1, 0x0, kDiffuseDirFeatures);
#endif
#if PIXLIT_PERPIXEL_SET_QUAD_SPOT
    b.add_all_paths(2, 0x3, kQuadSpotFeatures);
    {   // attenuation and spot per vertex on the texel-matrix path, to measure the difference
        VariantKey k;
        k.path = Path::texel_matrix;
        k.light_count = 2;
        k.positional_mask = 0x3;
        k.features = static_cast<std::uint16_t>(kQuadSpotFeatures & ~kFeatPerPixelAttenuation);
        b.add(k);
    }
#endif
#if PIXLIT_PERPIXEL_SET_TESTS
    // One positional light with per-vertex attenuation and a base texture; and no normal map.
    b.add_all_paths(1, 0x1, kFeatAttenuation | kFeatSpecular | kFeatLocalViewer | kFeatNormalMap | kFeatBaseTexture);
    b.add_all_paths(1, 0x0, kFeatSpecular);
#endif
    return b;
}

inline constexpr SetBuilder kCompiledSet = build_compiled_set();
inline constexpr std::size_t kCompiledVariantCount = kCompiledSet.count;
inline constexpr const VariantCode* kCompiledVariants = kCompiledSet.codes;

}  // namespace detail
}  // namespace lighting
}  // namespace pixlit

#endif
