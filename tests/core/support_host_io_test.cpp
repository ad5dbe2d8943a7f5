// Host-only: failure images land in the test output directory.
#include "pixlit/config.h"

#if PIXLIT_HAVE_HOST_IO

#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "image_compare.h"

using namespace pixlit;
using namespace pixlit::test;

TEST_CASE("a failing image comparison writes actual, expected and diff images") {
    Image8 a(3, 2, Rgba8{10, 20, 30, 255}), e(3, 2, Rgba8{10, 20, 30, 255});
    a.at(1, 1) = Rgba8{200, 20, 30, 255};
    CHECK_FALSE(images_match("support_selftest", a.view(), e.view(), 0));
    const char* suffixes[] = {"actual", "expected", "diff"};
    for (const char* s : suffixes) {
        const std::string path = test_output_dir() + "/support_selftest_" + s + failure_image_extension();
        std::FILE* f = std::fopen(path.c_str(), "rb");
        REQUIRE_MESSAGE(f != nullptr, path);
        char header[16] = {};
        const std::size_t n = std::fread(header, 1, 11, f);
        std::fclose(f);
        CHECK(n == 11u);
        if (std::string(failure_image_extension()) == ".png") {
            CHECK(std::memcmp(header, "\x89PNG\r\n\x1a\n", 8) == 0);
        } else {
            CHECK(std::strncmp(header, "P6\n3 2\n255\n", 11) == 0);
        }
    }
    CHECK(images_match("support_selftest_equal", e.view(), e.view(), 0));
}

#endif
