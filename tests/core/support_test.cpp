// Tests of the shared test support code: checksums, goldens, guard bytes, image metrics, RNG.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <limits>
#include <string>
#include <vector>

#include "golden.h"
#include "guarded_buffer.h"
#include "image_compare.h"
#include "rng.h"

using namespace pixlit;
using namespace pixlit::test;

namespace {

const Golden kSupportGoldens[] = {
    {"support.check_string", 0xCBF43926u},  // crc32("123456789"), the standard check value
    {"support.deliberately_wrong", 0x00000000u},
};
const GoldenTable kSupportTable(kSupportGoldens);

}  // namespace

TEST_CASE("crc32: the standard check value, empty input, incremental updates") {
    const char* s = "123456789";
    CHECK(crc32(s, 9) == 0xCBF43926u);
    CHECK(crc32(s, 0) == 0u);
    CHECK(crc32(s + 4, 5, crc32(s, 4)) == 0xCBF43926u);
    const char* fox = "The quick brown fox jumps over the lazy dog";
    CHECK(crc32(fox, std::strlen(fox)) == 0x414FA339u);
    // A single flipped bit changes the checksum.
    char copy[10];
    std::memcpy(copy, s, 10);
    copy[3] ^= 0x10;
    CHECK(crc32(copy, 9) != 0xCBF43926u);
}

TEST_CASE("crc32_of a view ignores row padding and hashes multi-byte pixels little-endian") {
    GuardedBuffer a(5, 3, 2, 10), b(5, 3, 2, 18);
    ColorView va = a.color_view(PixelFormat::rgb565), vb = b.color_view(PixelFormat::rgb565);
    std::vector<std::uint8_t> le;
    for (std::int32_t y = 0; y < 3; ++y) {
        for (std::int32_t x = 0; x < 5; ++x) {
            const std::uint16_t p = static_cast<std::uint16_t>(0x1234 + 977 * (y * 5 + x));
            std::memcpy(pixel_address(va, x, y), &p, 2);
            std::memcpy(pixel_address(vb, x, y), &p, 2);
            le.push_back(static_cast<std::uint8_t>(p & 0xFF));
            le.push_back(static_cast<std::uint8_t>(p >> 8));
        }
    }
    // Padding of b holds sentinels, a has none: the checksums still agree.
    CHECK(crc32_of(va) == crc32_of(vb));
    CHECK(crc32_of(va) == crc32(le.data(), le.size()));
    pixel_address(vb, 4, 2)[1] ^= 1;
    CHECK(crc32_of(va) != crc32_of(vb));
    ColorView bad = va;
    bad.data = nullptr;
    CHECK(crc32_of(bad) == 0u);
    GuardedBuffer d(4, 2, 4);
    const DepthView vd = d.depth_view(DepthFormat::f32);
    REQUIRE(clear(vd, 0.5f) == Status::ok);
    const std::uint8_t half_le[4] = {0x00, 0x00, 0x00, 0x3F};  // 0.5f little-endian
    std::uint32_t want = 0;
    for (int i = 0; i < 8; ++i) want = crc32(half_le, 4, want);
    CHECK(crc32_of(vd) == want);
}

TEST_CASE("golden registry: match, mismatch, unknown name") {
    std::uint32_t crc = 0;
    REQUIRE(find_golden("support.check_string", &crc));
    CHECK(crc == 0xCBF43926u);
    CHECK_FALSE(find_golden("support.no_such_golden", &crc));
    CHECK(check_golden("support.check_string", crc32("123456789", 9)));
    if (!regenerate_goldens()) {
        // Regenerate mode accepts everything by design; otherwise these must fail.
        CHECK_FALSE(check_golden("support.deliberately_wrong", 0x12345678u));
        CHECK_FALSE(check_golden("support.no_such_golden", 0x12345678u));
    }
}

TEST_CASE("GuardedBuffer detects a stray write before, after and in the row padding") {
    GuardedBuffer buf(6, 4, 4, 6 * 4 + 8);
    CHECK(buf.check_guards().ok());
    CHECK(buf.span_bytes() == 3u * 32u + 24u);
    // Writes to every pixel byte are not guard hits.
    buf.fill_pixels(0x00);
    CHECK(buf.check_guards().ok());
    CHECK(buf.count_pixel_bytes_equal(0x00) == 6u * 4u * 4u);

    buf.data()[-1] ^= 0xFF;
    GuardReport r = buf.check_guards();
    CHECK(r.bad_bytes == 1u);
    CHECK(r.first_bad_offset == -1);
    CHECK(std::string(r.first_bad_region) == "before");
    buf.reset_guards();

    buf.data()[24] ^= 0x01;  // first padding byte of row 0
    r = buf.check_guards();
    CHECK(r.bad_bytes == 1u);
    CHECK(r.first_bad_offset == 24);
    CHECK(std::string(r.first_bad_region) == "row padding");
    buf.reset_guards();

    buf.data()[buf.span_bytes()] = GuardedBuffer::sentinel(0) ^ 0x5A;
    buf.data()[buf.span_bytes() + 10] ^= 0x80;
    r = buf.check_guards();
    CHECK(r.bad_bytes == 2u);
    CHECK(r.first_bad_offset == static_cast<std::ptrdiff_t>(buf.span_bytes()));
    CHECK(std::string(r.first_bad_region) == "after");
    buf.reset_guards();
    CHECK(buf.check_guards().ok());

    // A memset over a whole padded row (the classic stride bug) is caught.
    std::memset(buf.data(), 0x11, 32);
    CHECK(buf.check_guards().bad_bytes == 8u);
}

TEST_CASE("GuardedBuffer::for_color/for_depth size rows for the format") {
    GuardedBuffer c = GuardedBuffer::for_color(PixelFormat::rgba_f32, 3, 2, 16);
    CHECK(c.stride_bytes() == 3 * 16 + 16);
    CHECK(reinterpret_cast<std::uintptr_t>(c.data()) % 16 == 0);
    const ColorView cv = c.color_view(PixelFormat::rgba_f32);
    CHECK(validate(cv) == Status::ok);
    REQUIRE(clear(cv, RgbaF{1.0f, 2.0f, 3.0f, 4.0f}) == Status::ok);
    CHECK(c.check_guards().ok());
    GuardedBuffer d = GuardedBuffer::for_depth(DepthFormat::d16, 5, 7);
    CHECK(d.stride_bytes() == 10);
    CHECK(validate(d.depth_view(DepthFormat::d16)) == Status::ok);
    // Move keeps the guards consistent (the data pointer moves with the storage).
    GuardedBuffer moved = std::move(d);
    CHECK(moved.check_guards().ok());
    CHECK(validate(moved.depth_view(DepthFormat::d16)) == Status::ok);
}

TEST_CASE("image metrics on known images") {
    Image8 a(4, 4, Rgba8{100, 100, 100, 255}), e(4, 4, Rgba8{100, 100, 100, 255});
    CompareReport r = compare_images(a, e, 0);
    CHECK(r.max_diff == 0);
    CHECK(r.rmse == 0.0);
    CHECK(r.psnr == CompareReport::kPsnrIdentical);
    CHECK(r.pixels_over_tolerance == 0);
    CHECK(r.within());

    a.at(2, 3).g = 110;  // one channel of one pixel off by 10
    r = compare_images(a.view(), e.view(), 9);
    CHECK(r.max_diff == 10);
    CHECK(r.max_diff_x == 2);
    CHECK(r.max_diff_y == 3);
    CHECK(r.rmse == doctest::Approx(std::sqrt(100.0 / 64.0)));
    CHECK(r.psnr == doctest::Approx(20.0 * std::log10(255.0 / 1.25)));
    CHECK(r.pixels_over_tolerance == 1);
    CHECK(r.first_bad_x == 2);
    CHECK(r.first_bad_y == 3);
    CHECK_FALSE(r.within());
    CHECK(r.within(1));
    CHECK(compare_images(a, e, 10).pixels_over_tolerance == 0);
    CHECK(describe(r).find("max diff 10 at (2,3)") != std::string::npos);

    // Alpha can be excluded; the rmse is then over 3 channels.
    Image8 b(4, 4, Rgba8{100, 100, 100, 0});
    CHECK(compare_images(b, e, 0, false).max_diff == 0);
    CHECK(compare_images(b, e, 0, true).max_diff == 255);
    a.at(2, 3).g = 100;
    a.at(0, 0).r = 90;
    CHECK(compare_images(a, e, 0, false).rmse == doctest::Approx(std::sqrt(100.0 / 48.0)));

    // Different sizes or invalid views compare as a mismatch, never as equal.
    Image8 c(4, 3);
    CHECK(compare_images(a, c).size_mismatch);
    CHECK_FALSE(compare_images(a, c).within());
    ColorView bad = a.view();
    bad.data = nullptr;
    CHECK(compare_images(bad, e.view()).size_mismatch);

    // Views of other formats are compared after unpacking: rgb565 of a 565-exact colour
    // matches the RGBA8 image exactly (alpha ignored: 565 has none).
    GuardedBuffer g(4, 4, 2);
    const ColorView v565 = g.color_view(PixelFormat::rgb565);
    const Rgba8 exact = unpack_rgb565(pack_rgb565(Rgba8{100, 150, 200, 255}));
    REQUIRE(clear(v565, exact) == Status::ok);
    Image8 ref(4, 4, exact);
    CHECK(compare_images(v565, ref.view(), 0).max_diff == 0);
}

TEST_CASE("float image metrics: known differences, NaN, mixed formats") {
    ImageF a(5, 2, RgbaF{0.5f, 0.25f, 0.0f, 1.0f}), e(5, 2, RgbaF{0.5f, 0.25f, 0.0f, 1.0f});
    CompareReportF r = compare_images_f32(a.view(), e.view(), 0.0);
    CHECK(r.max_diff == 0.0);
    CHECK(r.within());
    a.at(4, 1).b = 0.125f;
    r = compare_images_f32(a.view(), e.view(), 0.1);
    CHECK(r.max_diff == 0.125);
    CHECK(r.max_diff_x == 4);
    CHECK(r.max_diff_y == 1);
    CHECK(r.pixels_over_tolerance == 1);
    CHECK(r.rmse == doctest::Approx(std::sqrt(0.125 * 0.125 / 40.0)));
    CHECK(compare_images_f32(a.view(), e.view(), 0.125).within());
    a.at(0, 0).g = std::numeric_limits<float>::quiet_NaN();
    r = compare_images_f32(a.view(), e.view(), 1.0);
    CHECK(r.non_finite_pixels == 1);
    CHECK(r.pixels_over_tolerance == 1);
    CHECK(r.first_bad_x == 0);
    CHECK(describe(r).find("1 non-finite") != std::string::npos);
    // An 8-bit image against a float reference: 128/255 vs 0.5 differs by 0.5/255.
    Image8 b(5, 2, Rgba8{128, 64, 0, 255});
    ImageF ref(5, 2, RgbaF{0.5f, 0.25f, 0.0f, 1.0f});
    r = compare_images_f32(b.view(), ref.view(), 1.0 / 255.0);
    CHECK(r.within());
    CHECK(r.max_diff == doctest::Approx(0.5 / 255.0).epsilon(1e-3));
    CHECK(compare_images_f32(b.view(), ImageF(4, 2).view(), 1.0).size_mismatch);
    CHECK(images_match_f32("support_f32_equal", b.view(), ref.view(), 1.0 / 255.0));
    CHECK_FALSE(images_match_f32("support_f32_differs", b.view(), ref.view(), 1e-4));
}

TEST_CASE("Rng: deterministic across platforms, bounded, roughly uniform") {
    Rng r1(42), r2(42), r3(43);
    // These values are the same on every platform (pure 64-bit integer arithmetic); the same
    // check runs on x86-64, aarch64 and Cortex-M.
    const std::uint64_t first = r1.next_u64();
    CHECK(first == r2.next_u64());
    CHECK(first != r3.next_u64());
    Rng fixed_seed(0);
    CHECK(fixed_seed.next_u64() == 0x99EC5F36CB75F2B4u);
    Rng rng(7);
    double sum = 0.0;
    const int n = 20000;
    int hist[5] = {};
    for (int i = 0; i < n; ++i) {
        const double u = rng.uniform01();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        sum += u;
        const float f = rng.uniform01f();
        REQUIRE(f >= 0.0f);
        REQUIRE(f < 1.0f);
        const std::int64_t k = rng.uniform_int(-2, 2);
        REQUIRE(k >= -2);
        REQUIRE(k <= 2);
        ++hist[k + 2];
        const float g = rng.uniformf(-3.0f, 5.0f);
        REQUIRE(g >= -3.0f);
        REQUIRE(g <= 5.0f);
    }
    CHECK(sum / n == doctest::Approx(0.5).epsilon(0.02));
    for (int h : hist) CHECK(h == doctest::Approx(n / 5.0).epsilon(0.08));
    CHECK(rng.uniform_int(5, 5) == 5);
    CHECK(rng.uniform_int(6, 5) == 6);
    const std::int64_t big = rng.uniform_int(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
    (void)big;  // full range: any value is valid, it must just not hang or divide by zero
}
