#include <doctest/doctest.h>

#include <cstring>
#include <string>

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
