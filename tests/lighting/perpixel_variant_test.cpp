#include <doctest/doctest.h>

#include <cstring>
#include <string>

#include "pixlit/config.h"
#include "pixlit/lighting/rungs.h"
#include "pixlit/lighting/variant.h"

namespace pl = pixlit::lighting;

TEST_CASE("variant: encode/decode round trip over every field value") {
    for (int p = 0; p < pl::kPathCount; ++p)
        for (int r = 0; r < pl::kRungCount; ++r)
            for (int n = 0; n <= pl::kMaxPerPixelLights; ++n)
                for (int m = 0; m < 8; ++m)
                    for (unsigned f = 0; f <= pl::kFeatAll; f += 7) {
                        pl::VariantKey k;
                        k.path = static_cast<pl::Path>(p);
                        k.rung = static_cast<pl::Rung>(r);
                        k.light_count = static_cast<std::uint8_t>(n);
                        k.positional_mask = static_cast<std::uint8_t>(m);
                        k.features = static_cast<std::uint16_t>(f);
                        REQUIRE(pl::decode(pl::encode(k)) == k);
                    }
}

TEST_CASE("variant: canonical form clears features that cannot matter") {
    pl::VariantKey k;
    k.path = pl::Path::surface_local;
    k.light_count = 1;
    k.positional_mask = 0x6;   // bits beyond the light count are dropped
    k.features = pl::kFeatSpot | pl::kFeatAttenuation | pl::kFeatSeparateSpecular | pl::kFeatPerPixelAttenuation;
    const pl::VariantKey c = pl::canonical(k);
    CHECK(c.positional_mask == 0);
    CHECK(c.features == 0);   // no positional light, no specular, surface-local
    pl::VariantKey r = k;
    r.path = pl::Path::reference;
    r.rung = pl::Rung::none;
    CHECK(pl::canonical(r).rung == pl::Rung::float_exact);
    CHECK(pl::canonical(pl::canonical(k)) == pl::canonical(k));   // idempotent
}

TEST_CASE("variant: format names the key and truncates safely") {
    pl::VariantKey k;
    k.path = pl::Path::texel_matrix;
    k.rung = pl::Rung::cube_map;
    k.light_count = 2;
    k.positional_mask = 0x1;
    k.features = pl::kFeatSpecular | pl::kFeatNormalMap;
    char buf[128];
    const std::size_t n = pl::format_variant_key(k, buf, sizeof buf);
    CHECK(std::string(buf) == "texel_matrix/cube_map/L2[p,d]/spec+nm");
    CHECK(n == std::strlen(buf));
    char small[8];
    std::memset(small, 'X', sizeof small);
    CHECK(pl::format_variant_key(k, small, 5) == n);   // the full length is reported
    CHECK(std::string(small) == "texe");
    CHECK(small[5] == 'X');                           // nothing written past the given size
    CHECK(pl::format_variant_key(k, nullptr, 0) == n);
}

TEST_CASE("variant: the compiled list holds only canonical, distinct keys that report compiled") {
    const std::size_t n = pl::compiled_variant_count();
    for (std::size_t i = 0; i < n; ++i) {
        const pl::VariantKey k = pl::compiled_variant(i);
        CHECK(pl::canonical(k) == k);
        CHECK(pl::variant_compiled(k));
        for (std::size_t j = 0; j < i; ++j) CHECK(!(pl::compiled_variant(j) == k));
    }
    // A key no set contains: three positional lights and no normal map on the reference path.
    pl::VariantKey odd;
    odd.path = pl::Path::texel_matrix;
    odd.light_count = 3;
    odd.positional_mask = 0x7;
    odd.features = pl::kFeatSpot;
    CHECK_FALSE(pl::variant_compiled(odd));
}

TEST_CASE("rungs: every path and rung has a distinct name") {
    namespace pl = pixlit::lighting;
    for (int a = 0; a < pl::kPathCount; ++a)
        for (int b = 0; b < a; ++b)
            CHECK(std::strcmp(pl::path_name(static_cast<pl::Path>(a)), pl::path_name(static_cast<pl::Path>(b))) != 0);
    for (int a = 0; a < pl::kRungCount; ++a) {
        CHECK(std::strcmp(pl::rung_name(static_cast<pl::Rung>(a)), "?") != 0);
        for (int b = 0; b < a; ++b)
            CHECK(std::strcmp(pl::rung_name(static_cast<pl::Rung>(a)), pl::rung_name(static_cast<pl::Rung>(b))) != 0);
    }
    CHECK(pl::is_integer_rung(pl::Rung::register_combiners));
    CHECK_FALSE(pl::is_integer_rung(pl::Rung::cube_map));
    CHECK(pl::uses_cube_map(pl::Rung::register_combiners));
}

namespace {

pl::ParsedVariantKey parse(const std::string& s) { return pl::parse_variant_key(s.c_str(), s.size()); }

std::string format(const pl::VariantKey& k) {
    char buf[96];
    const std::size_t n = pl::format_variant_key(k, buf, sizeof buf);
    REQUIRE(n < sizeof buf);
    return std::string(buf, n);
}

}  // namespace

TEST_CASE("variant: parse_variant_key inverts format_variant_key over every key") {
    // Every path, rung, light count and kind, and feature set: 4 * 6 * 15 * 512 = 184320 keys
    // (every 7th feature set on bare metal, where the loop is slow under emulation).
#if PIXLIT_BARE_METAL
    const unsigned step = 7;
#else
    const unsigned step = 1;
#endif
    std::size_t checked = 0;
    for (int p = 0; p < pl::kPathCount; ++p)
        for (int r = 0; r < pl::kRungCount; ++r)
            for (int n = 0; n <= pl::kMaxPerPixelLights; ++n)
                for (unsigned m = 0; m < (1u << n); ++m)
                    for (unsigned f = 0; f <= pl::kFeatAll; f += step) {
                        pl::VariantKey k;
                        k.path = static_cast<pl::Path>(p);
                        k.rung = static_cast<pl::Rung>(r);
                        k.light_count = static_cast<std::uint8_t>(n);
                        k.positional_mask = static_cast<std::uint8_t>(m);
                        k.features = static_cast<std::uint16_t>(f);
                        const std::string text = format(k);
                        const pl::ParsedVariantKey back = parse(text);
                        if (!back.ok || !(back.key == k)) FAIL("round trip failed for " << text);
                        ++checked;
                    }
    CHECK(checked >= 184320u / step);
}

TEST_CASE("variant: parse_variant_key is usable at compile time") {
    constexpr const char text[] = "texel_matrix/float_exact/L2[p,d]/spec+nm+ss";
    constexpr pl::ParsedVariantKey k = pl::parse_variant_key(text, sizeof text - 1);
    static_assert(k.ok, "parses");
    static_assert(k.key.path == pl::Path::texel_matrix && k.key.light_count == 2 && k.key.positional_mask == 1,
                  "fields");
    static_assert(k.key.features == (pl::kFeatSpecular | pl::kFeatNormalMap | pl::kFeatSelfShadow), "features");
    CHECK(k.ok);
}

TEST_CASE("variant: parse_variant_key accepts features in any order and rejects malformed keys") {
    const pl::ParsedVariantKey a = parse("surface_local/cube_map/L1[p]/ss+nm+att");
    REQUIRE(a.ok);
    CHECK(a.key.path == pl::Path::surface_local);
    CHECK(a.key.rung == pl::Rung::cube_map);
    CHECK(a.key.light_count == 1);
    CHECK(a.key.positional_mask == 1);
    CHECK(a.key.features == (pl::kFeatSelfShadow | pl::kFeatNormalMap | pl::kFeatAttenuation));
    const pl::ParsedVariantKey none = parse("per_vertex/float_exact/L0[]/-");
    REQUIRE(none.ok);
    CHECK(none.key.light_count == 0);
    CHECK(none.key.features == 0);
    // The names the parser knows are the ones path_name() and rung_name() print.
    for (int p = 0; p < pl::kPathCount; ++p)
        CHECK(std::string(pl::kPathKeyNames[p]) == pl::path_name(static_cast<pl::Path>(p)));
    for (int r = 0; r < pl::kRungCount; ++r)
        CHECK(std::string(pl::kRungKeyNames[r]) == pl::rung_name(static_cast<pl::Rung>(r)));
    const char* const bad[] = {
        "",
        "texel_matrix",
        "texel_matrix/float_exact",
        "texel_matrix/float_exact/L1[d]",
        "texel_matrix/float_exact/L1[d]/",
        "texel/float_exact/L1[d]/nm",            // unknown path
        "texel_matrix/float/L1[d]/nm",           // unknown rung
        "texel_matrix/float_exact/L4[d,d,d,d]/nm",  // more than kMaxPerPixelLights
        "texel_matrix/float_exact/L2[d]/nm",     // fewer kinds than lights
        "texel_matrix/float_exact/L1[d,d]/nm",   // more kinds than lights
        "texel_matrix/float_exact/L1[x]/nm",     // unknown kind
        "texel_matrix/float_exact/L1[dd]/nm",
        "texel_matrix/float_exact/L1d/nm",
        "texel_matrix/float_exact/l1[d]/nm",
        "texel_matrix/float_exact/L1[d]/nm+",    // empty feature
        "texel_matrix/float_exact/L1[d]/+nm",
        "texel_matrix/float_exact/L1[d]/nm++ss",
        "texel_matrix/float_exact/L1[d]/nm+nm",  // twice
        "texel_matrix/float_exact/L1[d]/bump",   // unknown feature
        "texel_matrix/float_exact/L1[d]/-+nm",
        "texel_matrix/float_exact/L1[d]/nm/ss",  // extra field
        "texel_matrix//L1[d]/nm",
        "Texel_matrix/float_exact/L1[d]/nm",
        "texel_matrix/float_exact/L1[d]/nm ",
    };
    for (const char* b : bad) CHECK_MESSAGE(!parse(b).ok, b);
    CHECK_FALSE(pl::parse_variant_key(nullptr, 0).ok);
    // A prefix of a valid key given by length is not the whole key.
    const std::string full = "texel_matrix/float_exact/L1[d]/nm+ss";
    for (std::size_t n = 0; n < full.size(); ++n)
        if (n != full.size() - 3) CHECK_FALSE(pl::parse_variant_key(full.c_str(), n).ok);   // "...nm" is a key
}

TEST_CASE("variant: a key parsed from its text is compiled exactly when the listed key is") {
    const std::size_t n = pl::compiled_variant_count();
    REQUIRE(n > 0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::string text = format(pl::compiled_variant(i));
        const pl::ParsedVariantKey k = parse(text);
        REQUIRE(k.ok);
        CHECK(pl::variant_compiled(k.key));
    }
}
