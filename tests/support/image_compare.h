// Image comparison shared by every test suite: metrics over two images of any pixel format
// (compared as RGBA8 after unpacking), and, on host builds, actual/expected/diff images
// written to $PIXLIT_TEST_OUTPUT (default: <build dir>/test-output) when a comparison fails.
#ifndef PIXLIT_TESTS_IMAGE_COMPARE_H
#define PIXLIT_TESTS_IMAGE_COMPARE_H

#include <cstdint>
#include <string>
#include <vector>

#include "pixlit/core/color.h"
#include "pixlit/core/view.h"

namespace pixlit::test {

// An owned RGBA8 image (tight rows) for expected results and conversions.
struct Image8 {
    std::int32_t width = 0, height = 0;
    std::vector<Rgba8> pixels;

    Image8() = default;
    Image8(std::int32_t w, std::int32_t h, Rgba8 fill = Rgba8{});
    Rgba8& at(std::int32_t x, std::int32_t y) {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
    const Rgba8& at(std::int32_t x, std::int32_t y) const {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
    ColorView view() noexcept;  // rgba8888 over pixels
    // Any valid view, unpacked to RGBA8 (an invalid view gives an empty image).
    static Image8 from_view(const ColorView& v);
};

// An owned float RGBA image (tight rows): a reference for float or 8-bit results.
struct ImageF {
    std::int32_t width = 0, height = 0;
    std::vector<RgbaF> pixels;

    ImageF() = default;
    ImageF(std::int32_t w, std::int32_t h, RgbaF fill = RgbaF{});
    RgbaF& at(std::int32_t x, std::int32_t y) {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
    const RgbaF& at(std::int32_t x, std::int32_t y) const {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
    ColorView view() noexcept;  // rgba_f32 over pixels
};

struct CompareReport {
    bool size_mismatch = false;      // different sizes or an invalid view: nothing compared
    std::int32_t width = 0, height = 0;
    int tolerance = 0;               // per-channel difference allowed
    bool include_alpha = true;
    int max_diff = 0;                // max over pixels and channels of |actual - expected|
    std::int32_t max_diff_x = -1, max_diff_y = -1;
    double rmse = 0.0;               // over all compared channels, in 8-bit units
    double psnr = 0.0;               // 20 log10(255 / rmse) dB; kPsnrIdentical when rmse = 0
    std::int64_t pixels_over_tolerance = 0;
    std::int32_t first_bad_x = -1, first_bad_y = -1;

    static constexpr double kPsnrIdentical = 999.0;
    bool within(std::int64_t max_bad_pixels = 0) const noexcept {
        return !size_mismatch && pixels_over_tolerance <= max_bad_pixels;
    }
};

CompareReport compare_images(const ColorView& actual, const ColorView& expected,
                             int tolerance = 0, bool include_alpha = true);
CompareReport compare_images(const Image8& actual, const Image8& expected, int tolerance = 0,
                             bool include_alpha = true);

// Float comparison (any formats, unpacked to RgbaF: 8-bit channels become v / 255).
// A non-finite channel in either image counts as a pixel over the tolerance.
struct CompareReportF {
    bool size_mismatch = false;
    std::int32_t width = 0, height = 0;
    double tolerance = 0.0;
    double max_diff = 0.0;           // max |actual - expected| over compared channels
    std::int32_t max_diff_x = -1, max_diff_y = -1;
    double rmse = 0.0;               // over finite compared channels
    std::int64_t pixels_over_tolerance = 0;
    std::int64_t non_finite_pixels = 0;
    std::int32_t first_bad_x = -1, first_bad_y = -1;

    bool within(std::int64_t max_bad_pixels = 0) const noexcept {
        return !size_mismatch && pixels_over_tolerance <= max_bad_pixels;
    }
};

CompareReportF compare_images_f32(const ColorView& actual, const ColorView& expected,
                                  double tolerance, bool include_alpha = true);
std::string describe(const CompareReportF& r);

// One line: "64x64 tol 2: max diff 7 at (3,9), rmse 0.41, psnr 55.9 dB, 3 px over (first (3,9))".
std::string describe(const CompareReport& r);

// The directory failure images go to: $PIXLIT_TEST_OUTPUT, else the build's test-output/.
std::string test_output_dir();
// ".png", ".ppm", or "" without host I/O.
const char* failure_image_extension();

// Host builds: write <dir>/<name>_<suffix>.png (through pixlit::platform_io when the build
// has it) or else .ppm (binary PPM written here), opaque (alpha is not shown), creating the
// directory if needed, and return true. Without host I/O, return false.
bool write_image(const char* name, const char* suffix, const ColorView& v);
// <name>_actual, <name>_expected and <name>_diff (|a - e| per channel, scaled by 8 and
// clamped; pixels over the tolerance are drawn magenta if their scaled difference is dark).
bool write_failure_images(const char* name, const ColorView& actual, const ColorView& expected,
                          int tolerance);

// For doctest: compare, and on failure print the report and write the three images.
// Usage: CHECK(pixlit::test::images_match("strip_vs_whole", strip, whole, 1));
bool images_match(const char* name, const ColorView& actual, const ColorView& expected,
                  int tolerance = 0, std::int64_t max_bad_pixels = 0, bool include_alpha = true);

// Float flavour: compare_images_f32, and on failure print the report and write the images
// (converted to 8 bits for viewing).
bool images_match_f32(const char* name, const ColorView& actual, const ColorView& expected,
                      double tolerance, std::int64_t max_bad_pixels = 0,
                      bool include_alpha = true);

}  // namespace pixlit::test

#endif
