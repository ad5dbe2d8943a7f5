// Bit-identity of the per-pixel kernels across ISAs and thread counts, and the kernel's lane
// pow against its stated bound: the checks that differ between targets (armv7 NEON flushes
// denormals to zero), kept apart from the accuracy tests.
//
// Rule: integer rungs give identical bytes on every ISA and thread count, everywhere. Float
// rungs give identical bytes too, except on an ISA whose vector unit flushes denormals to zero
// (detected at run time below: armv7 NEON does, whatever FPSCR says; aarch64 NEON, SSE2 and
// AVX2 do not). There a float rung may differ from its scalar twin at a few pixels
// (kFtzMaxPixelFraction). Why that bound holds: a flushed value is
// below 2^-126, so as an addend or factor it changes a colour in [0, 1] by less than 2^-126,
// which never reaches an 8-bit step; a flush changes a pixel visibly only through a decision
// on it: a `x > 0` or `x <= tiny` select (the lane pow returns 0 instead of a denormal power,
// which is below 2^-126 too) or a length clamped to kMinLength2 before 1/sqrt. Those pixels
// are the ones whose interpolated vector is degenerate, i.e. almost none; a larger or wider
// difference is a bug, not flush-to-zero. Thread counts compare exactly at the same ISA.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "../../examples/demo/scene.h"
#include "perpixel_render_util.h"
#include "perpixel_test_util.h"
#include "pixlit/config.h"
#include "pixlit/lighting/render.h"
#include "pixlit/platform/cpu.h"
#if defined(__ARM_NEON) && !defined(__aarch64__)
#include <arm_neon.h>
#endif
#if PIXLIT_HAVE_THREADS
#include "pixlit/platform/threads.h"
#endif

namespace pixlit {
namespace lighting {
namespace detail {
// The kernel's lane pow (scalar build), exported for its error bound (kernel_isa.h).
void kernel_pow_scalar(const float* x, float e, float* out, int n) noexcept;
}  // namespace detail
}  // namespace lighting
}  // namespace pixlit

namespace pl = pixlit::lighting;
using namespace pixlit_test::pp;

namespace {

// Whether the kernels of `isa` flush denormal results to zero: one multiply in a vector lane
// whose exact result (2^-128) is denormal. The input is volatile so that the compiler cannot
// fold it.
bool isa_flushes_denormals(pixlit::Isa isa) {
#if defined(__ARM_NEON) && !defined(__aarch64__)
    if (isa == pixlit::Isa::neon) {
        volatile float tiny = 1.17549435e-38f;   // 2^-126, the smallest normal float
        const float32x4_t v = vmulq_f32(vdupq_n_f32(tiny), vdupq_n_f32(0.25f));
        return vgetq_lane_f32(v, 0) == 0.0f;
    }
#endif
    (void)isa;
    return false;
}

// The flush-to-zero allowance (see the top of this file). A decision flipped by a flushed
// value can switch a whole term (specular enabled by n.l > 0 with n.l denormal), so a pixel
// that differs may differ by anything: the bound is on how many do. Measured on armv7 NEON
// (qemu-arm, Cortex-A7), quad-dir at 128 x 96, all 8 float path/rung pairs: 0 pixels.
constexpr double kFtzMaxPixelFraction = 0.001;   // 12 of the 12288 pixels at 128 x 96

struct ImageDiff {
    int max_steps = 0;
    int pixels = 0;
};
ImageDiff diff(const Image& a, const Image& b) {
    ImageDiff d;
    for (std::size_t i = 0; i + 3 < a.px.size() && i + 3 < b.px.size(); i += 4) {
        int m = 0;
        for (std::size_t c = 0; c < 4; ++c) {
            const int v = std::abs(static_cast<int>(a.px[i + c]) - static_cast<int>(b.px[i + c]));
            m = v > m ? v : m;
        }
        d.max_steps = m > d.max_steps ? m : d.max_steps;
        d.pixels += m > 0 ? 1 : 0;
    }
    return d;
}

}  // namespace

TEST_CASE("perpixel: every kernel gives identical bytes on every ISA and on 1 or 2 threads") {
    const demo::QuadScene kinds[] = {demo::QuadScene::dir, demo::QuadScene::spot};
    const pixlit::Isa isas[] = {pixlit::Isa::scalar, pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::avx512, pixlit::Isa::neon};
    for (pixlit::Isa isa : isas)
        if (pixlit::isa_supported(isa))
            MESSAGE((std::string("isa ") + pixlit::isa_name(isa) +
                     (isa_flushes_denormals(isa) ? ": flushes denormals to zero" : ": IEEE denormals")));
    for (demo::QuadScene kind : kinds) {
        demo::OwnedScene s;
        demo::build_quad_scene(s, kind, kW, kH);
        for (int p = 1; p <= 2; ++p)
            for (int r = 0; r < pl::kRungCount; ++r) {
                pl::RenderOptions o;
                o.path = static_cast<pl::Path>(p);
                o.rung = static_cast<pl::Rung>(r);
                o.isa = pixlit::Isa::scalar;
                Image base;
                if (!render_checked(s.scene, o, &base)) continue;
                const bool integer = pl::is_integer_rung(o.rung);
                for (pixlit::Isa isa : isas) {
                    if (!pixlit::isa_supported(isa)) continue;
                    o.isa = isa;
                    o.pool = nullptr;
                    const Image img = render_image(s.scene, o);
                    REQUIRE(img.status == pixlit::Status::ok);
                    INFO((std::string(pl::path_name(o.path)) + " " + pl::rung_name(o.rung) + " isa " + pixlit::isa_name(isa)));
                    if (integer || !isa_flushes_denormals(isa)) {
                        CHECK(img.px == base.px);
                    } else {
                        const ImageDiff d = diff(img, base);
                        MESSAGE("flush-to-zero ISA vs scalar: " << d.pixels << " pixels differ, max " << d.max_steps << " steps");
                        CHECK(static_cast<double>(d.pixels) <= kFtzMaxPixelFraction * static_cast<double>(kW * kH));
                    }
#if PIXLIT_HAVE_THREADS
                    // Tiles are independent: the thread count never changes a byte at one ISA.
                    pixlit::ThreadPool pool(2);
                    o.pool = &pool;
                    const Image two = render_image(s.scene, o);
                    REQUIRE(two.status == pixlit::Status::ok);
                    CHECK(two.px == img.px);
#endif
                }
            }
    }
}

TEST_CASE("perpixel: the kernel's lane pow is within its stated relative error") {
    pixlit_test::Rng rng(8);
    const int n = static_cast<int>(200000u / pixlit_test::kScaleDiv);
    std::vector<float> x(static_cast<std::size_t>(n)), y(static_cast<std::size_t>(n));
    for (float& v : x) v = static_cast<float>(rng.range(1e-6, 1.0));
    x[0] = 1.0f;
    x[1] = 0.0f;
    const float exps[] = {1.0f, 6.0f, 24.0f, 128.0f};
    for (float e : exps) {
        pixlit::lighting::detail::kernel_pow_scalar(x.data(), e, y.data(), n);
        double worst = 0;
        for (int i = 0; i < n; ++i) {
            const double want = std::pow(static_cast<double>(x[static_cast<std::size_t>(i)]), static_cast<double>(e));
            const double got = static_cast<double>(y[static_cast<std::size_t>(i)]);
            if (want < 1e-30) {
                CHECK(got < 1e-29);
                continue;
            }
            worst = std::fmax(worst, std::fabs(got - want) / want);
        }
        MESSAGE("pow exponent " << e << ": max relative error " << worst);
        CHECK(worst <= 2e-6 * (1.0 + static_cast<double>(e)));
    }
}
