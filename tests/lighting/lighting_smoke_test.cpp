#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>

#include "pixlit/core/view.h"
#include "pixlit/lighting/rungs.h"

TEST_CASE("lighting smoke: view validation reachable") {
    std::uint8_t buf[4 * 4 * 4] = {};
    pixlit::ColorView v = pixlit::make_color_view(buf, 4, 4, 16, pixlit::PixelFormat::rgba8888);
    CHECK(pixlit::validate(v) == pixlit::Status::ok);
    v.data = nullptr;
    CHECK(pixlit::validate(v) == pixlit::Status::null_pointer);
}

TEST_CASE("lighting smoke: every path and rung has a distinct name") {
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
