#include "image_compare.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "pixlit/config.h"

#ifndef PIXLIT_TEST_HAVE_PNG
#define PIXLIT_TEST_HAVE_PNG 0
#endif

#if PIXLIT_HAVE_HOST_IO
#include <cerrno>
#include <sys/stat.h>
#include <sys/types.h>
#endif
#if PIXLIT_HAVE_HOST_IO && PIXLIT_TEST_HAVE_PNG
#include "pixlit/platform/image_io.h"
#endif

#ifndef PIXLIT_TEST_OUTPUT_DEFAULT
#define PIXLIT_TEST_OUTPUT_DEFAULT "test-output"
#endif

namespace pixlit::test {

Image8::Image8(std::int32_t w, std::int32_t h, Rgba8 fill)
    : width(w > 0 ? w : 0),
      height(h > 0 ? h : 0),
      pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {}

ColorView Image8::view() noexcept {
    return make_color_view(pixels.empty() ? nullptr : pixels.data(), width, height, width * 4,
                           PixelFormat::rgba8888);
}

Image8 Image8::from_view(const ColorView& v) {
    if (validate(v) != Status::ok) return Image8();
    Image8 img(v.width, v.height);
    for (std::int32_t y = 0; y < v.height; ++y) read_row(v, 0, y, &img.at(0, y), v.width);
    return img;
}

CompareReport compare_images(const Image8& actual, const Image8& expected, int tolerance,
                             bool include_alpha) {
    CompareReport r;
    r.tolerance = tolerance;
    r.include_alpha = include_alpha;
    if (actual.width != expected.width || actual.height != expected.height ||
        actual.pixels.empty()) {
        r.size_mismatch = true;
        return r;
    }
    r.width = actual.width;
    r.height = actual.height;
    double sum_sq = 0.0;
    std::int64_t channels = 0;
    const int nch = include_alpha ? 4 : 3;
    for (std::int32_t y = 0; y < r.height; ++y) {
        for (std::int32_t x = 0; x < r.width; ++x) {
            const Rgba8 a = actual.at(x, y), e = expected.at(x, y);
            const int av[4] = {a.r, a.g, a.b, a.a}, ev[4] = {e.r, e.g, e.b, e.a};
            int px_max = 0;
            for (int c = 0; c < nch; ++c) {
                const int d = std::abs(av[c] - ev[c]);
                px_max = d > px_max ? d : px_max;
                sum_sq += static_cast<double>(d * d);
            }
            channels += nch;
            if (px_max > r.max_diff) r.max_diff = px_max, r.max_diff_x = x, r.max_diff_y = y;
            if (px_max > tolerance) {
                if (r.pixels_over_tolerance == 0) r.first_bad_x = x, r.first_bad_y = y;
                ++r.pixels_over_tolerance;
            }
        }
    }
    r.rmse = std::sqrt(sum_sq / static_cast<double>(channels));
    r.psnr = r.rmse == 0.0 ? CompareReport::kPsnrIdentical : 20.0 * std::log10(255.0 / r.rmse);
    return r;
}

CompareReport compare_images(const ColorView& actual, const ColorView& expected, int tolerance,
                             bool include_alpha) {
    if (validate(actual) != Status::ok || validate(expected) != Status::ok) {
        CompareReport r;
        r.tolerance = tolerance;
        r.size_mismatch = true;
        return r;
    }
    return compare_images(Image8::from_view(actual), Image8::from_view(expected), tolerance,
                          include_alpha);
}

ImageF::ImageF(std::int32_t w, std::int32_t h, RgbaF fill)
    : width(w > 0 ? w : 0),
      height(h > 0 ? h : 0),
      pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {}

ColorView ImageF::view() noexcept {
    static_assert(sizeof(RgbaF) == 16, "RgbaF must be 4 packed floats (the rgba_f32 layout)");
    return make_color_view(pixels.empty() ? nullptr : pixels.data(), width, height, width * 16,
                           PixelFormat::rgba_f32);
}

CompareReportF compare_images_f32(const ColorView& actual, const ColorView& expected,
                                  double tolerance, bool include_alpha) {
    CompareReportF r;
    r.tolerance = tolerance;
    if (validate(actual) != Status::ok || validate(expected) != Status::ok ||
        actual.width != expected.width || actual.height != expected.height) {
        r.size_mismatch = true;
        return r;
    }
    r.width = actual.width;
    r.height = actual.height;
    const int nch = include_alpha ? 4 : 3;
    double sum_sq = 0.0;
    std::int64_t channels = 0;
    for (std::int32_t y = 0; y < r.height; ++y) {
        for (std::int32_t x = 0; x < r.width; ++x) {
            RgbaF a, e;
            read_pixel(actual, x, y, &a);
            read_pixel(expected, x, y, &e);
            const float av[4] = {a.r, a.g, a.b, a.a}, ev[4] = {e.r, e.g, e.b, e.a};
            double px_max = 0.0;
            bool finite = true;
            for (int c = 0; c < nch; ++c) {
                if (!std::isfinite(av[c]) || !std::isfinite(ev[c])) {
                    finite = false;
                    continue;
                }
                const double d = std::fabs(static_cast<double>(av[c]) - static_cast<double>(ev[c]));
                px_max = d > px_max ? d : px_max;
                sum_sq += d * d;
                ++channels;
            }
            if (!finite) ++r.non_finite_pixels;
            if (px_max > r.max_diff) r.max_diff = px_max, r.max_diff_x = x, r.max_diff_y = y;
            if (!finite || px_max > tolerance) {
                if (r.pixels_over_tolerance == 0) r.first_bad_x = x, r.first_bad_y = y;
                ++r.pixels_over_tolerance;
            }
        }
    }
    r.rmse = channels > 0 ? std::sqrt(sum_sq / static_cast<double>(channels)) : 0.0;
    return r;
}

std::string describe(const CompareReportF& r) {
    char buf[256];
    if (r.size_mismatch) {
        std::snprintf(buf, sizeof buf, "size mismatch or invalid view: nothing compared");
    } else {
        std::snprintf(buf, sizeof buf,
                      "%dx%d tol %g: max diff %g at (%d,%d), rmse %g, %lld px over (first "
                      "(%d,%d)), %lld non-finite",
                      static_cast<int>(r.width), static_cast<int>(r.height), r.tolerance,
                      r.max_diff, static_cast<int>(r.max_diff_x), static_cast<int>(r.max_diff_y),
                      r.rmse, static_cast<long long>(r.pixels_over_tolerance),
                      static_cast<int>(r.first_bad_x), static_cast<int>(r.first_bad_y),
                      static_cast<long long>(r.non_finite_pixels));
    }
    return std::string(buf);
}

std::string describe(const CompareReport& r) {
    char buf[256];
    if (r.size_mismatch) {
        std::snprintf(buf, sizeof buf, "size mismatch or invalid view: nothing compared");
    } else {
        std::snprintf(buf, sizeof buf,
                      "%dx%d tol %d: max diff %d at (%d,%d), rmse %.4f, psnr %.2f dB, "
                      "%lld px over (first (%d,%d))",
                      static_cast<int>(r.width), static_cast<int>(r.height), r.tolerance,
                      r.max_diff, static_cast<int>(r.max_diff_x), static_cast<int>(r.max_diff_y),
                      r.rmse, r.psnr, static_cast<long long>(r.pixels_over_tolerance),
                      static_cast<int>(r.first_bad_x), static_cast<int>(r.first_bad_y));
    }
    return std::string(buf);
}

const char* failure_image_extension() {
#if PIXLIT_HAVE_HOST_IO && PIXLIT_TEST_HAVE_PNG
    return ".png";
#elif PIXLIT_HAVE_HOST_IO
    return ".ppm";
#else
    return "";
#endif
}

std::string test_output_dir() {
    const char* e = std::getenv("PIXLIT_TEST_OUTPUT");
    if (e != nullptr && e[0] != '\0') return std::string(e);
    return std::string(PIXLIT_TEST_OUTPUT_DEFAULT);
}

#if PIXLIT_HAVE_HOST_IO

namespace {

bool make_dirs(const std::string& path) {
    std::string partial;
    for (std::size_t i = 0; i <= path.size(); ++i) {
        if (i == path.size() || path[i] == '/') {
            if (!partial.empty() && mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST)
                return false;
        }
        if (i < path.size()) partial.push_back(path[i]);
    }
    return true;
}

#if PIXLIT_TEST_HAVE_PNG
constexpr const char* kImageExtension = ".png";
bool write_file(const std::string& path, const Image8& img) {
    // Rgba8 is four bytes r, g, b, a: the layout write_png takes.
    static_assert(sizeof(Rgba8) == 4, "Rgba8 must be 4 packed bytes");
    return write_png(path.c_str(), reinterpret_cast<const std::uint8_t*>(img.pixels.data()),
                     img.width, img.height, img.width * 4) == Status::ok;
}
#else
constexpr const char* kImageExtension = ".ppm";
bool write_file(const std::string& path, const Image8& img) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return false;
    std::fprintf(f, "P6\n%d %d\n255\n", static_cast<int>(img.width), static_cast<int>(img.height));
    bool ok = true;
    for (const Rgba8& p : img.pixels) {
        const unsigned char rgb[3] = {p.r, p.g, p.b};
        ok = ok && std::fwrite(rgb, 1, 3, f) == 3;
    }
    return std::fclose(f) == 0 && ok;
}
#endif

std::string image_path(const char* name, const char* suffix) {
    return test_output_dir() + "/" + name + "_" + suffix + kImageExtension;
}

}  // namespace

bool write_image(const char* name, const char* suffix, const ColorView& v) {
    Image8 img = Image8::from_view(v);
    for (Rgba8& p : img.pixels) p.a = 255;  // opaque, so a viewer shows the colour channels
    if (img.pixels.empty() || !make_dirs(test_output_dir())) return false;
    const std::string path = image_path(name, suffix);
    const bool ok = write_file(path, img);
    if (ok) std::printf("wrote %s\n", path.c_str());
    return ok;
}

bool write_failure_images(const char* name, const ColorView& actual, const ColorView& expected,
                          int tolerance) {
    const Image8 a = Image8::from_view(actual), e = Image8::from_view(expected);
    bool ok = write_image(name, "actual", actual);
    ok = write_image(name, "expected", expected) && ok;
    if (a.width != e.width || a.height != e.height || a.pixels.empty()) return false;
    Image8 d(a.width, a.height);
    for (std::size_t i = 0; i < d.pixels.size(); ++i) {
        const Rgba8 p = a.pixels[i], q = e.pixels[i];
        const int diff[4] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b),
                             std::abs(p.a - q.a)};
        int m = 0;
        Rgba8 out;
        std::uint8_t* o[3] = {&out.r, &out.g, &out.b};
        for (int c = 0; c < 4; ++c) m = diff[c] > m ? diff[c] : m;
        for (int c = 0; c < 3; ++c) {
            const int s = diff[c] * 8 > 255 ? 255 : diff[c] * 8;
            *o[c] = static_cast<std::uint8_t>(s);
        }
        out.a = 255;
        if (m > tolerance && m * 8 < 128) out = Rgba8{255, 0, 255, 255};
        d.pixels[i] = out;
    }
    return ok && write_image(name, "diff", d.view());
}

#else

bool write_image(const char*, const char*, const ColorView&) { return false; }
bool write_failure_images(const char*, const ColorView&, const ColorView&, int) { return false; }

#endif

bool images_match(const char* name, const ColorView& actual, const ColorView& expected,
                  int tolerance, std::int64_t max_bad_pixels, bool include_alpha) {
    const CompareReport r = compare_images(actual, expected, tolerance, include_alpha);
    if (r.within(max_bad_pixels)) return true;
    std::printf("image '%s' differs: %s\n", name, describe(r).c_str());
    write_failure_images(name, actual, expected, tolerance);
    return false;
}

bool images_match_f32(const char* name, const ColorView& actual, const ColorView& expected,
                      double tolerance, std::int64_t max_bad_pixels, bool include_alpha) {
    const CompareReportF r = compare_images_f32(actual, expected, tolerance, include_alpha);
    if (r.within(max_bad_pixels)) return true;
    std::printf("image '%s' differs: %s\n", name, describe(r).c_str());
    write_failure_images(name, actual, expected, 0);
    return false;
}

}  // namespace pixlit::test
