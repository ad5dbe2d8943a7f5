// Variant keys: the features a draw needs, which select a kernel compiled for exactly those
// features. Everything else (colours, positions, exponents, texture sizes) is a uniform.
//
// Which keys are compiled is build-time configuration: the CMake cache variable
// PIXLIT_VARIANTS (all, or a list of the sets demo, quad_dir, diffuse_dir, quad_spot,
// tests, and of single keys in the text form of format_variant_key()) selects the keys in
// lighting/src/perpixel/variant_list.h; a draw whose key is not in the build returns
// Status::variant_not_compiled, and format_variant_key() names it.
#ifndef PIXLIT_LIGHTING_VARIANT_H
#define PIXLIT_LIGHTING_VARIANT_H

#include <cstddef>
#include <cstdint>

#include "pixlit/core/status.h"
#include "pixlit/lighting/rungs.h"

namespace pixlit {
namespace lighting {

// The per-pixel light count limit follows from the raster's 16 float varyings: the
// surface-local path needs uv (2) + V (3) + 3 per light + 1 per local light with per-vertex
// attenuation; three lights, two of them local, use all 16.
inline constexpr int kMaxPerPixelLights = 3;

enum Feature : std::uint16_t {
    kFeatSpot = 1u << 0,                 // some light has a cutoff below 180
    kFeatAttenuation = 1u << 1,          // some positional light attenuates (k1, k2 or k0 != 1)
    kFeatSpecular = 1u << 2,             // material specular is not black
    kFeatSeparateSpecular = 1u << 3,     // GL_SEPARATE_SPECULAR_COLOR
    kFeatLocalViewer = 1u << 4,          // GL_LIGHT_MODEL_LOCAL_VIEWER
    kFeatNormalMap = 1u << 5,            // else the interpolated geometric normal
    kFeatBaseTexture = 1u << 6,          // decal (GL_MODULATE) base texture
    kFeatSelfShadow = 1u << 7,           // clamp(8 L.n_geometric) factor on diffuse+specular
    kFeatPerPixelAttenuation = 1u << 8,  // attenuation and spot per pixel (texel matrix only)
};
inline constexpr std::uint16_t kFeatAll = 0x1FF;

struct VariantKey {
    Path path = Path::texel_matrix;
    Rung rung = Rung::float_exact;
    std::uint8_t light_count = 1;       // 0..kMaxPerPixelLights
    std::uint8_t positional_mask = 0;   // bit i: light i positional (else directional)
    std::uint16_t features = 0;

    friend constexpr bool operator==(const VariantKey& a, const VariantKey& b) noexcept {
        return a.path == b.path && a.rung == b.rung && a.light_count == b.light_count &&
               a.positional_mask == b.positional_mask && a.features == b.features;
    }
};

// A 32-bit code: bits 0-1 path, 2-4 rung, 5-6 light count, 7-9 positional mask, 10-18 features.
using VariantCode = std::uint32_t;

constexpr VariantCode encode(const VariantKey& k) noexcept {
    return static_cast<VariantCode>(static_cast<std::uint32_t>(k.path) |
                                    (static_cast<std::uint32_t>(k.rung) << 2) |
                                    (static_cast<std::uint32_t>(k.light_count & 3u) << 5) |
                                    (static_cast<std::uint32_t>(k.positional_mask & 7u) << 7) |
                                    (static_cast<std::uint32_t>(k.features & kFeatAll) << 10));
}

constexpr VariantKey decode(VariantCode c) noexcept {
    VariantKey k;
    k.path = static_cast<Path>(c & 3u);
    k.rung = static_cast<Rung>((c >> 2) & 7u);
    k.light_count = static_cast<std::uint8_t>((c >> 5) & 3u);
    k.positional_mask = static_cast<std::uint8_t>((c >> 7) & 7u);
    k.features = static_cast<std::uint16_t>((c >> 10) & kFeatAll);
    return k;
}

// Canonical form: features that cannot matter are cleared (per-pixel attenuation outside the
// texel-matrix and reference paths, spot/attenuation without positional lights, separate
// specular without specular, the rung of per-vertex and reference draws), so two draws that
// need the same kernel get the same key.
constexpr VariantKey canonical(VariantKey k) noexcept {
    k.positional_mask = static_cast<std::uint8_t>(k.positional_mask & ((1u << k.light_count) - 1u));
    if (k.path == Path::per_vertex || k.path == Path::reference) k.rung = Rung::float_exact;
    if (k.path == Path::per_vertex) k.features &= static_cast<std::uint16_t>(kFeatBaseTexture | kFeatSeparateSpecular | kFeatSpecular);
    if (k.path == Path::reference) k.features |= kFeatPerPixelAttenuation;
    if (k.path == Path::surface_local) k.features &= static_cast<std::uint16_t>(~kFeatPerPixelAttenuation);
    if (k.positional_mask == 0)
        k.features &= static_cast<std::uint16_t>(~(kFeatSpot | kFeatAttenuation | kFeatPerPixelAttenuation));
    if (!(k.features & kFeatSpecular)) k.features &= static_cast<std::uint16_t>(~kFeatSeparateSpecular);
    return k;
}

// "texel_matrix/float_exact/L2[p,d]/spec+sep+lv+nm+tex+ss" into buf (always NUL-terminated
// when size > 0). Returns the length the full text needs (like snprintf).
std::size_t format_variant_key(const VariantKey& k, char* buf, std::size_t size) noexcept;

// The names format_variant_key() writes, by enumerator value / feature bit.
inline constexpr const char* kPathKeyNames[kPathCount] = {"per_vertex", "surface_local", "texel_matrix",
                                                          "reference"};
inline constexpr const char* kRungKeyNames[kRungCount] = {"float_exact",     "float_fast",
                                                          "cube_map",        "combiner_newton",
                                                          "register_combiners", "none"};
inline constexpr int kFeatureCount = 9;
static_assert(kFeatAll == (1u << kFeatureCount) - 1u, "one name per feature bit");
inline constexpr const char* kFeatureKeyNames[kFeatureCount] = {"spot", "att", "spec", "sep", "lv",
                                                                "nm",   "tex", "ss",   "ppatt"};

struct ParsedVariantKey {
    bool ok = false;
    VariantKey key;
};

namespace detail {
constexpr bool key_text_equal(const char* a, std::size_t n, const char* b) noexcept {
    std::size_t i = 0;
    for (; i < n; ++i)
        if (b[i] == '\0' || a[i] != b[i]) return false;
    return b[i] == '\0';
}
}  // namespace detail

// The inverse of format_variant_key(): "path/rung/L<n>[p|d,...]/feat+feat..." ("-" for no
// feature; features in any order, each at most once; exactly n light kinds, n <= 3). The text
// is taken as it is, not canonicalised: canonical(key) may differ. ok = false for any other
// text. constexpr, so that the build checks the keys of PIXLIT_VARIANTS (variant_list.h).
constexpr ParsedVariantKey parse_variant_key(const char* text, std::size_t len) noexcept {
    ParsedVariantKey r;
    if (text == nullptr) return r;
    std::size_t pos = 0;
    // One '/'-terminated field: [start, end).
    const auto field = [&](std::size_t& start, std::size_t& end, bool last) {
        start = pos;
        while (pos < len && text[pos] != '/') ++pos;
        end = pos;
        if (last) return pos == len && end > start;
        if (pos == len) return false;
        ++pos;
        return end > start;
    };
    std::size_t s = 0, e = 0;
    if (!field(s, e, false)) return r;
    int path = -1;
    for (int i = 0; i < kPathCount; ++i)
        if (detail::key_text_equal(text + s, e - s, kPathKeyNames[i])) path = i;
    if (path < 0 || !field(s, e, false)) return r;
    int rung = -1;
    for (int i = 0; i < kRungCount; ++i)
        if (detail::key_text_equal(text + s, e - s, kRungKeyNames[i])) rung = i;
    if (rung < 0 || !field(s, e, false)) return r;
    // L<n>[k,k,...]
    if (e - s < 4 || text[s] != 'L' || text[s + 1] < '0' || text[s + 1] > '0' + kMaxPerPixelLights ||
        text[s + 2] != '[' || text[e - 1] != ']')
        return r;
    const int n = text[s + 1] - '0';
    std::size_t q = s + 3;
    unsigned mask = 0;
    for (int i = 0; i < n; ++i) {
        if (i > 0) {
            if (q >= e - 1 || text[q] != ',') return r;
            ++q;
        }
        if (q >= e - 1 || (text[q] != 'p' && text[q] != 'd')) return r;
        if (text[q] == 'p') mask |= 1u << i;
        ++q;
    }
    if (q != e - 1) return r;
    if (!field(s, e, true)) return r;
    unsigned features = 0;
    if (!(e - s == 1 && text[s] == '-')) {
        std::size_t a = s;
        while (a <= e) {
            std::size_t b = a;
            while (b < e && text[b] != '+') ++b;
            int bit = -1;
            for (int i = 0; i < kFeatureCount; ++i)
                if (detail::key_text_equal(text + a, b - a, kFeatureKeyNames[i])) bit = i;
            if (bit < 0 || (features & (1u << bit)) != 0) return r;
            features |= 1u << bit;
            if (b == e) break;
            a = b + 1;
            if (a == e) return r;   // trailing '+'
        }
    }
    r.key.path = static_cast<Path>(path);
    r.key.rung = static_cast<Rung>(rung);
    r.key.light_count = static_cast<std::uint8_t>(n);
    r.key.positional_mask = static_cast<std::uint8_t>(mask);
    r.key.features = static_cast<std::uint16_t>(features);
    r.ok = true;
    return r;
}

// Whether this build contains a kernel for k (after canonical()).
bool variant_compiled(const VariantKey& k) noexcept;

// The compiled keys, for tools and tests: count, and the i-th.
std::size_t compiled_variant_count() noexcept;
VariantKey compiled_variant(std::size_t i) noexcept;

}  // namespace lighting
}  // namespace pixlit

#endif
