// Bit-identity of the per-pixel kernels across ISAs and thread counts, and the kernel's lane
// pow against its stated bound: the checks that differ between targets (armv7 NEON flushes
// denormals to zero), kept apart from the accuracy tests.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../../examples/demo/scene.h"
#include "perpixel_render_util.h"
#include "perpixel_test_util.h"
#include "pixlit/config.h"
#include "pixlit/lighting/render.h"
#include "pixlit/platform/cpu.h"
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

TEST_CASE("perpixel: every kernel gives identical bytes on every ISA and on 1 or 2 threads") {
    const demo::QuadScene kinds[] = {demo::QuadScene::dir, demo::QuadScene::spot};
    const pixlit::Isa isas[] = {pixlit::Isa::scalar, pixlit::Isa::sse2, pixlit::Isa::avx2, pixlit::Isa::neon};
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
                for (pixlit::Isa isa : isas) {
                    if (!pixlit::isa_supported(isa)) continue;
                    o.isa = isa;
                    const Image img = render_image(s.scene, o);
                    REQUIRE(img.status == pixlit::Status::ok);
                    INFO((std::string(pl::path_name(o.path)) + " " + pl::rung_name(o.rung)) << " isa " << static_cast<int>(isa));
                    CHECK(img.px == base.px);
                }
#if PIXLIT_HAVE_THREADS
                pixlit::ThreadPool pool(2);
                o.isa = pixlit::best_isa();
                o.pool = &pool;
                const Image two = render_image(s.scene, o);
                REQUIRE(two.status == pixlit::Status::ok);
                CHECK(two.px == base.px);
#endif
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
