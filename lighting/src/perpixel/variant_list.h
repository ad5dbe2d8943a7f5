// Private: the list of compiled variant keys. Which keys are in it is build-time
// configuration: PIXLIT_VARIANTS (CMake cache, "all" or a list of set names and single keys)
// becomes the PIXLIT_PERPIXEL_SET_* macros and the PIXLIT_PERPIXEL_KEYS list of the generated
// pixlit_perpixel_variants.h (lighting/src/perpixel/sources.cmake). The facts at the end
// (kCompiledPathMask, ...) let setup code drop what no compiled key can reach.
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

// The single keys of PIXLIT_VARIANTS: the code sources.cmake computed and the text it came
// from (a null entry ends the list).
struct ConfiguredKey {
    VariantCode code;
    const char* text;
};
#define PIXLIT_PP_CONFIGURED_KEY(code, text) ConfiguredKey{code, text},
inline constexpr ConfiguredKey kConfiguredKeys[] = {PIXLIT_PERPIXEL_KEYS(PIXLIT_PP_CONFIGURED_KEY) ConfiguredKey{0, nullptr}};
// Not compiled: keys with every path, rung and feature name, so that each build checks
// sources.cmake's parser against parse_variant_key() whatever PIXLIT_VARIANTS holds.
inline constexpr ConfiguredKey kSelfTestKeys[] = {PIXLIT_PERPIXEL_SELFTEST_KEYS(PIXLIT_PP_CONFIGURED_KEY) ConfiguredKey{0, nullptr}};
#undef PIXLIT_PP_CONFIGURED_KEY

constexpr std::size_t text_length(const char* s) {
    std::size_t n = 0;
    while (s[n] != '\0') ++n;
    return n;
}

// sources.cmake's parser and canonical form against variant.h's: each key's text parses to
// its code, is canonical, and names a kernel the build can compile.
template <std::size_t N>
constexpr bool keys_valid(const ConfiguredKey (&keys)[N]) {
    for (const ConfiguredKey& c : keys) {
        if (c.text == nullptr) break;
        const ParsedVariantKey p = parse_variant_key(c.text, text_length(c.text));
        if (!p.ok || encode(p.key) != c.code || !(canonical(p.key) == p.key)) return false;
#if !PIXLIT_PERPIXEL_TEXEL_MATRIX_INTEGER
        if (p.key.path == Path::texel_matrix && is_integer_rung(p.key.rung)) return false;
#endif
    }
    return true;
}
static_assert(keys_valid(kSelfTestKeys), "sources.cmake and parse_variant_key() disagree (self-test keys)");
static_assert(keys_valid(kConfiguredKeys),
              "PIXLIT_VARIANTS: sources.cmake and parse_variant_key() disagree on a key (see the generated "
              "pixlit_perpixel_variants.h)");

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
    {   // quad-dir's features with two directional lights: rung none keeps the frame rows
        // there (texel_dots), for the test that compares them with quad-dir's dots
        VariantKey k;
        k.path = Path::texel_matrix;
        k.rung = Rung::none;
        k.light_count = 2;
        k.features = kQuadDirFeatures;
        b.add(k);
    }
#endif
    for (const ConfiguredKey& c : kConfiguredKeys)
        if (c.text != nullptr) b.add(decode(c.code));
    return b;
}

inline constexpr SetBuilder kCompiledSet = build_compiled_set();
inline constexpr std::size_t kCompiledVariantCount = kCompiledSet.count;
inline constexpr const VariantCode* kCompiledVariants = kCompiledSet.codes;

// ---- compile-time facts about the compiled keys ------------------------------------------
// For setup code (render.cpp) to drop, with `if constexpr`, the paths, rungs and features no
// compiled key uses: a draw that would need them returns variant_not_compiled before reaching
// that code anyway.

struct CompiledFacts {
    unsigned path_mask = 0;       // bit static_cast<int>(Path)
    unsigned rung_mask = 0;       // bit static_cast<int>(Rung), surface_local/texel_matrix keys
    unsigned feature_mask = 0;    // union of the keys' features
    unsigned positional_any = 0;  // union of the positional masks
    int max_lights = 0;
};

constexpr CompiledFacts compiled_facts() {
    CompiledFacts f;
    for (std::size_t i = 0; i < kCompiledSet.count; ++i) {
        const VariantKey k = decode(kCompiledSet.codes[i]);
        f.path_mask |= 1u << static_cast<unsigned>(k.path);
        if (k.path == Path::surface_local || k.path == Path::texel_matrix)
            f.rung_mask |= 1u << static_cast<unsigned>(k.rung);
        f.feature_mask |= k.features;
        f.positional_any |= k.positional_mask;
        if (k.light_count > f.max_lights) f.max_lights = k.light_count;
    }
    return f;
}
inline constexpr CompiledFacts kCompiledFacts = compiled_facts();

inline constexpr unsigned kCompiledPathMask = kCompiledFacts.path_mask;
inline constexpr unsigned kCompiledRungMask = kCompiledFacts.rung_mask;
inline constexpr unsigned kCompiledFeatureMask = kCompiledFacts.feature_mask;
inline constexpr int kMaxCompiledLights = kCompiledFacts.max_lights;

constexpr bool path_compiled(Path p) { return (kCompiledPathMask >> static_cast<unsigned>(p)) & 1u; }
constexpr bool rung_compiled(Rung r) { return (kCompiledRungMask >> static_cast<unsigned>(r)) & 1u; }
constexpr bool feature_compiled(std::uint16_t f) { return (kCompiledFeatureMask & f) != 0; }

// Some compiled key renormalises through the cube map (the workspace holds a generated one
// unless the caller passes its own): cube_map or register_combiners on a per-pixel path.
inline constexpr bool kAnyCubeMapRung = rung_compiled(Rung::cube_map) || rung_compiled(Rung::register_combiners);
// Some compiled key has a positional light (attenuation and spot set-up, att_spot()).
inline constexpr bool kAnyPositionalLight = kCompiledFacts.positional_any != 0;
// Some compiled key needs tangents (a normal map on a per-pixel path).
inline constexpr bool kAnyTangentFrame =
    feature_compiled(kFeatNormalMap) &&
    (path_compiled(Path::surface_local) || path_compiled(Path::texel_matrix) || path_compiled(Path::reference));

}  // namespace detail
}  // namespace lighting
}  // namespace pixlit

#endif
