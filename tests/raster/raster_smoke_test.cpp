#include <doctest/doctest.h>

#include <cstdint>

#include "pixlit/core/view.h"

TEST_CASE("raster placeholder: view validation reachable") {
    std::uint8_t buf[4 * 4 * 4] = {};
    pixlit::ColorView v = pixlit::make_color_view(buf, 4, 4, 16, pixlit::PixelFormat::rgba8888);
    CHECK(pixlit::validate(v) == pixlit::Status::ok);
    v.data = nullptr;
    CHECK(pixlit::validate(v) == pixlit::Status::null_pointer);
}
