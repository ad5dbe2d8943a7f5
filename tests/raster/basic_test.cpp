#include <doctest/doctest.h>

#include "raster_test_util.h"

using namespace pixlit;
using namespace pixlit::test::raster;

TEST_CASE("raster: a pixel-aligned rectangle covers exactly its pixels (top-left rule)") {
    // Rectangle with edges through pixel centres: x in [2.5, 6.5], y in [1.5, 4.5]. Left and
    // top edges own their centres, right and bottom do not: columns 2..5, rows 1..3.
    Image img(16, 8);
    const Rect vp{0, 0, 16, 8};
    Mesh m;
    const auto a = m.add(ndc_x(2.5, vp), ndc_y(1.5, vp), 0.0f, 1.0f);
    const auto b = m.add(ndc_x(6.5, vp), ndc_y(1.5, vp), 0.0f, 1.0f);
    const auto c = m.add(ndc_x(6.5, vp), ndc_y(4.5, vp), 0.0f, 1.0f);
    const auto d = m.add(ndc_x(2.5, vp), ndc_y(4.5, vp), 0.0f, 1.0f);
    m.tri(a, b, c);
    m.tri(a, c, d);
    pr::RasterState st;
    st.viewport = vp;
    TestRasterizer tr;
    const pr::DrawCall call = make_call(m, img.color(), nullptr, st);
    REQUIRE(draw_flat(tr.r, call, 0xFFFFFFFFu) == Status::ok);
    for (std::int32_t y = 0; y < 8; ++y)
        for (std::int32_t x = 0; x < 16; ++x) {
            const bool inside = x >= 2 && x <= 5 && y >= 1 && y <= 3;
            CHECK_MESSAGE(img.at(x, y) == (inside ? 0xFFFFFFFFu : 0u), "pixel " << x << "," << y);
        }
}
