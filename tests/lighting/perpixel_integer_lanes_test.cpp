// The integer rungs' lane code against the scalar models, on every compiled ISA: the 16-bit
// combiner program against a per-pixel evaluation through combiners.h, and the lane cube-map
// lookup against cube_map.h. Both must agree bit for bit (the golden CRCs of these rungs and
// perpixel_isa_test rely on it).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../../lighting/src/perpixel/integer_rungs.h"
#include "perpixel_test_util.h"
#include "pixlit/lighting/combiners.h"
#include "pixlit/lighting/cube_map.h"
#include "pixlit/lighting/perpixel.h"
#include "pixlit/platform/cpu.h"

namespace pl = pixlit::lighting;
namespace rc = pixlit::lighting::rc;
namespace cube = pixlit::lighting::cube;

namespace {

struct Backend {
    const char* name;
    pixlit::Isa isa;
    void (*program)(const pl::detail::RcHookCase&, std::uint32_t*) noexcept;
    void (*cube)(const std::uint8_t*, std::int32_t, bool, const float*, std::int32_t, std::uint8_t*) noexcept;
    void (*trilinear)(const pl::KernelMips&, const float*, std::int32_t, std::int32_t*, float*) noexcept;
    void (*ops)(const std::int16_t*, const std::int16_t*, const std::int16_t*, std::int32_t, std::int16_t*) noexcept;
    void (*nearest)(const pl::KernelTexture&, const float*, std::int32_t, std::uint32_t*) noexcept;
};

std::vector<Backend> backends() {
    std::vector<Backend> b;
    b.push_back({"scalar", pixlit::Isa::scalar, &pl::k_scalar::pp_kernel::rc_program_hook,
                 &pl::k_scalar::pp_kernel::cube_lookup_hook,
                 &pl::k_scalar::pp_kernel::trilinear_hook, &pl::k_scalar::pp_kernel::rc_ops_hook,
                 &pl::k_scalar::pp_kernel::nearest_hook});
#if PIXLIT_ENABLE_SSE2
    b.push_back({"sse2", pixlit::Isa::sse2, &pl::k_sse2::pp_kernel::rc_program_hook, &pl::k_sse2::pp_kernel::cube_lookup_hook,
                 &pl::k_sse2::pp_kernel::trilinear_hook, &pl::k_sse2::pp_kernel::rc_ops_hook,
                 &pl::k_sse2::pp_kernel::nearest_hook});
#endif
#if PIXLIT_ENABLE_AVX2
    b.push_back({"avx2", pixlit::Isa::avx2, &pl::k_avx2::pp_kernel::rc_program_hook, &pl::k_avx2::pp_kernel::cube_lookup_hook,
                 &pl::k_avx2::pp_kernel::trilinear_hook, &pl::k_avx2::pp_kernel::rc_ops_hook,
                 &pl::k_avx2::pp_kernel::nearest_hook});
#endif
#if PIXLIT_ENABLE_AVX512
    b.push_back({"avx512", pixlit::Isa::avx512, &pl::k_avx512::pp_kernel::rc_program_hook,
                 &pl::k_avx512::pp_kernel::cube_lookup_hook, &pl::k_avx512::pp_kernel::trilinear_hook,
                 &pl::k_avx512::pp_kernel::rc_ops_hook, &pl::k_avx512::pp_kernel::nearest_hook});
#endif
#if PIXLIT_ENABLE_NEON
    b.push_back({"neon", pixlit::Isa::neon, &pl::k_neon::pp_kernel::rc_program_hook, &pl::k_neon::pp_kernel::cube_lookup_hook,
                 &pl::k_neon::pp_kernel::trilinear_hook, &pl::k_neon::pp_kernel::rc_ops_hook,
                 &pl::k_neon::pp_kernel::nearest_hook});
#endif
    std::vector<Backend> usable;
    for (const Backend& x : b)
        if (pixlit::isa_supported(x.isa)) usable.push_back(x);
    return usable;
}

// The surface-local combiner program for one pixel, written with combiners.h only.
std::uint32_t model_pixel(const pl::detail::RcHookCase& c, std::int32_t p) {
    const auto at3 = [](const std::int32_t* base, std::size_t idx, std::int32_t out[3]) {
        for (int k = 0; k < 3; ++k) out[k] = base[idx * 3u + static_cast<std::size_t>(k)];
    };
    const std::size_t pp = static_cast<std::size_t>(p);
    std::int32_t n[3];
    at3(c.n, pp, n);
    std::int32_t pri[3] = {c.base[0], c.base[1], c.base[2]}, sec[3] = {0, 0, 0};
    for (int li = 0; li < c.light_count; ++li) {
        const std::size_t idx = static_cast<std::size_t>(li) * static_cast<std::size_t>(c.count) + pp;
        std::int32_t l[3], h[3];
        if (c.newton) {
            std::int32_t l0[3], v0[3], v[3], h0[3], h1[3];
            at3(c.l, idx, l0);
            at3(c.vh, pp, v0);
            for (int k = 0; k < 3; ++k) {
                l0[k] = rc::clamp_signed(l0[k]);
                v0[k] = rc::clamp_signed(v0[k]);
            }
            rc::newton_step(l0, l);
            rc::newton_step(v0, v);
            for (int k = 0; k < 3; ++k) h0[k] = rc::output(l[k] + v[k], rc::OutScale::half, rc::OutBias::none);
            rc::newton_step(h0, h1);
            rc::newton_step(h1, h);
        } else {
            at3(c.l, idx, l);
            at3(c.vh, idx, h);
        }
        const std::int32_t ndl = rc::dot3(n, l);
        const std::int32_t ss = c.self_shadow
            ? rc::clamp_unsigned(rc::output(rc::output(l[2], rc::OutScale::four, rc::OutBias::none), rc::OutScale::two,
                                            rc::OutBias::none))
            : rc::kOne;
        const std::int32_t att = c.attenuated[li] ? c.att[idx] : rc::kOne;
        const std::int32_t diff = rc::mul(rc::clamp_unsigned(ndl), ss);
        std::int32_t spec = 0;
        if (c.specular && ndl > 0)
            spec = rc::mul(rc::mul(rc::spec_pow(rc::dot3(n, h), c.exponent, rc::CombinerBudget::unlimited), ss), att);
        for (int k = 0; k < 3; ++k) {
            const std::int32_t lit = rc::clamp_unsigned(c.amb[li][k] + rc::mul(diff, c.dif[li][k]));
            pri[k] = rc::clamp_unsigned(pri[k] + rc::mul(att, lit));
            sec[k] = rc::clamp_unsigned(sec[k] + rc::mul(spec, c.spc[li][k]));
        }
    }
    std::int32_t rgb[3], alpha = c.alpha;
    for (int k = 0; k < 3; ++k) {
        if (!c.base_texture) rgb[k] = rc::clamp_unsigned(pri[k] + sec[k]);
        else if (c.separate_specular) rgb[k] = rc::final_combiner(pri[k], c.tex[pp * 4u + static_cast<std::size_t>(k)], 0, sec[k]);
        else rgb[k] = rc::final_combiner(rc::clamp_unsigned(pri[k] + sec[k]), c.tex[pp * 4u + static_cast<std::size_t>(k)], 0, 0);
    }
    if (c.base_texture) alpha = rc::mul(alpha, c.tex[pp * 4u + 3u]);
    return static_cast<std::uint32_t>(rgb[0]) | (static_cast<std::uint32_t>(rgb[1]) << 8) |
           (static_cast<std::uint32_t>(rgb[2]) << 16) | (static_cast<std::uint32_t>(alpha) << 24);
}

// A unit direction times a length in [lo, hi], in Rc9 units, rounded.
void rc_vector(pixlit_test::Rng& rng, double lo, double hi, std::int32_t out[3]) {
    double v[3], len2 = 0;
    do {
        len2 = 0;
        for (double& x : v) {
            x = rng.range(-1, 1);
            len2 += x * x;
        }
    } while (len2 < 1e-4 || len2 > 1);
    const double s = rng.range(lo, hi) / std::sqrt(len2);
    for (int k = 0; k < 3; ++k) out[k] = static_cast<std::int32_t>(std::lround(v[k] * s * 255.0));
}

}  // namespace

TEST_CASE("perpixel integer: the 16-bit lane combiner program equals the combiners.h model on every ISA") {
    const std::vector<Backend> be = backends();
    REQUIRE(!be.empty());
    pixlit_test::Rng rng(0x1C0B);
    // 37 pixels: several full blocks of 4 and 8 lanes plus a tail.
    const std::int32_t kPixels = 37;
    const int cases = static_cast<int>(4000u / pixlit_test::kScaleDiv) + 64;
    const std::int32_t exponents[] = {1, 2, 3, 4, 5, 7, 8, 16, 24, 64, 127, 128};
    std::vector<std::int32_t> n(kPixels * 3), l(2 * kPixels * 3), vh(2 * kPixels * 3), att(2 * kPixels), tex(kPixels * 4);
    std::vector<std::uint32_t> want(kPixels), got(kPixels);
    long compared = 0;
    for (int ci = 0; ci < cases; ++ci) {
        pl::detail::RcHookCase c;
        const int flags = ci & 63;   // every combination of the six switches, then random ones
        c.specular = (flags & 1) != 0;
        c.self_shadow = (flags & 2) != 0;
        c.base_texture = (flags & 4) != 0;
        c.separate_specular = (flags & 8) != 0;
        c.newton = (flags & 16) != 0;
        c.light_count = (flags & 32) ? 2 : 1;
        c.attenuated[0] = rng.int_range(0, 1) != 0;
        c.attenuated[1] = rng.int_range(0, 1) != 0;
        c.exponent = exponents[rng.int_range(0, 11)];
        for (int k = 0; k < 3; ++k) c.base[k] = rng.int_range(0, 255);
        c.alpha = rng.int_range(0, 255);
        for (int li = 0; li < 2; ++li)
            for (int k = 0; k < 3; ++k) {
                c.amb[li][k] = rng.int_range(0, 255);
                c.dif[li][k] = rng.int_range(0, 255);
                c.spc[li][k] = rng.int_range(0, 255);
            }
        c.count = kPixels;
        for (std::int32_t p = 0; p < kPixels; ++p) {
            const std::size_t pp = static_cast<std::size_t>(p);
            // The map's normals: any expanded byte triple, mostly near-unit ones.
            std::int32_t nv[3];
            if (rng.int_range(0, 3) == 0) {
                for (int k = 0; k < 3; ++k) nv[k] = 2 * rng.int_range(0, 255) - 255;
            } else {
                rc_vector(rng, 0.98, 1.0, nv);
                for (int k = 0; k < 3; ++k) nv[k] = rc::clamp_signed(nv[k]) | 1;   // odd, like 2b - 255
            }
            for (int k = 0; k < 3; ++k) n[pp * 3u + static_cast<std::size_t>(k)] = nv[k];
            for (int k = 0; k < 4; ++k) tex[pp * 4u + static_cast<std::size_t>(k)] = rng.int_range(0, 255);
            for (int li = 0; li < 2; ++li) {
                const std::size_t idx = static_cast<std::size_t>(li * kPixels) + pp;
                att[idx] = rng.int_range(0, 255);
                std::int32_t a[3], b[3];
                if (c.newton) {
                    // Interpolated unit vectors (the step's range) and some out of range,
                    // including values beyond Rc9 that the conversion saturates.
                    const int kind = rng.int_range(0, 7);
                    rc_vector(rng, kind == 0 ? 0.3 : 0.8, kind == 1 ? 1.3 : 1.0, a);
                    rc_vector(rng, 0.8, 1.0, b);
                    if (kind == 2) a[rng.int_range(0, 2)] = rng.int_range(-400, 400);
                } else {
                    for (int k = 0; k < 3; ++k) {
                        a[k] = 2 * rng.int_range(0, 255) - 255;
                        b[k] = 2 * rng.int_range(0, 255) - 255;
                    }
                }
                for (int k = 0; k < 3; ++k) {
                    l[idx * 3u + static_cast<std::size_t>(k)] = a[k];
                    // Newton: V is per pixel (light 0's slot); cube: H per light.
                    vh[idx * 3u + static_cast<std::size_t>(k)] = b[k];
                }
            }
        }
        c.n = n.data();
        c.l = l.data();
        c.vh = vh.data();
        c.att = att.data();
        c.tex = tex.data();
        for (std::int32_t p = 0; p < kPixels; ++p) want[static_cast<std::size_t>(p)] = model_pixel(c, p);
        for (const Backend& b : be) {
            for (std::uint32_t& g : got) g = 0xA5A5A5A5u;
            b.program(c, got.data());
            for (std::int32_t p = 0; p < kPixels; ++p) {
                INFO(b.name << " case " << ci << " pixel " << p);
                REQUIRE(got[static_cast<std::size_t>(p)] == want[static_cast<std::size_t>(p)]);
            }
            compared += kPixels;
        }
    }
    MESSAGE("compared " << compared << " pixels on " << be.size() << " ISAs");
}

TEST_CASE("perpixel integer: lane products, half, dot3 and Newton step equal combiners.h over the Rc9 domain") {
    // Every (a, b) pair of Rc9 values (511^2) for mul, the unsigned product and the half of
    // a + b; dot3(v, v) and newton_step(v) of v = (a, b, c) with c cycling through the domain
    // (every component value in every position, 261121 vectors). The lane forms use pmulhuw /
    // psignw / shift-accumulate where the ISA has them (kernel_combiners.inl): same bits.
    // One row of b values per call (a fixed), so that the buffers stay small on bare metal.
    constexpr std::int32_t kLo = -rc::kOne, kHi = rc::kOne, kSpan = kHi - kLo + 1;
    const std::int32_t step = PIXLIT_BARE_METAL ? 7 : 1;   // bare metal: every 7th b
    constexpr std::size_t kOuts = static_cast<std::size_t>(pl::detail::kRcOpsOutputs);
    std::vector<std::int16_t> a, b, c, out;
    for (const Backend& be : backends()) {
        CAPTURE(be.name);
        std::int64_t wrong = 0, checked = 0;
        for (std::int32_t x = kLo; x <= kHi; ++x) {
            a.clear();
            b.clear();
            c.clear();
            for (std::int32_t y = kLo; y <= kHi; y += step) {
                a.push_back(static_cast<std::int16_t>(x));
                b.push_back(static_cast<std::int16_t>(y));
                c.push_back(static_cast<std::int16_t>(kLo + (x * 37 + y * 11 + 1000 * kSpan) % kSpan));
            }
            out.assign(a.size() * kOuts, 0);
            be.ops(a.data(), b.data(), c.data(), static_cast<std::int32_t>(a.size()), out.data());
            for (std::size_t i = 0; i < a.size(); ++i) {
                const std::int32_t v[3] = {a[i], b[i], c[i]};
                std::int32_t nt[3];
                rc::newton_step(v, nt);
                const std::int32_t ua = v[0] < 0 ? -v[0] : v[0], ub = v[1] < 0 ? -v[1] : v[1];
                const std::int32_t want[kOuts] = {rc::mul(v[0], v[1]), rc::mul(ua, ub),
                                                  rc::output(v[0] + v[1], rc::OutScale::half, rc::OutBias::none),
                                                  rc::dot3(v, v), nt[0], nt[1], nt[2]};
                for (std::size_t k = 0; k < kOuts; ++k) {
                    ++checked;
                    if (out[i * kOuts + k] == want[k]) continue;
                    if (wrong < 5) MESSAGE("op " << k << " a=" << v[0] << " b=" << v[1] << " c=" << v[2] << ": lane "
                                                 << out[i * kOuts + k] << " model " << want[k]);
                    ++wrong;
                }
            }
        }
        CHECK(checked == static_cast<std::int64_t>(kSpan) * ((kSpan + step - 1) / step) * static_cast<std::int64_t>(kOuts));
        CHECK(wrong == 0);
    }
}

TEST_CASE("perpixel integer: the lane cube-map lookup equals cube_map.h (nearest, bilinear, edges, corners)") {
    const std::vector<Backend> be = backends();
    const std::int32_t sizes[] = {8, 13, 64, 256};
    pixlit_test::Rng rng(0xC0BE);
    for (std::int32_t size : sizes) {
        if (pixlit_test::kScaleDiv > 1 && size == 256) continue;   // 1.2 MB map: not on Cortex-M RAM
        std::vector<std::uint8_t> map(cube::cube_map_bytes(size));
        cube::CubeMapView view;
        REQUIRE(cube::generate_normalization_cube_map(map.data(), map.size(), size, &view) == pixlit::Status::ok);
        std::vector<float> xyz;
        const auto push = [&](double x, double y, double z) {
            xyz.push_back(static_cast<float>(x));
            xyz.push_back(static_cast<float>(y));
            xyz.push_back(static_cast<float>(z));
        };
        // Axes, edges and corners with every sign, ties between major axes, +-0, zero, tiny
        // and huge vectors, then random directions and points just off face boundaries.
        for (int sx = -1; sx <= 1; ++sx)
            for (int sy = -1; sy <= 1; ++sy)
                for (int sz = -1; sz <= 1; ++sz) {
                    push(sx, sy, sz);
                    push(sx * 1e-30, sy * 1e-30, sz * 1e-30);
                    push(sx * 1e30, sy * 1e30, sz);
                }
        push(-0.0, 1.0, -0.0);
        push(-0.0, -0.0, -0.0);
        const int random = static_cast<int>(20000u / pixlit_test::kScaleDiv);
        for (int i = 0; i < random; ++i) {
            const double x = rng.range(-1, 1), y = rng.range(-1, 1), z = rng.range(-1, 1);
            switch (i % 4) {
                case 0: push(x, y, z); break;
                case 1: push(x, x * (1.0 + rng.range(-1e-6, 1e-6)), z * 0.5); break;   // x/y edge
                case 2: push(x, std::fabs(x) * (rng.int_range(0, 1) ? 1 : -1), x); break;   // corners
                default: {   // texel boundaries across a face: s = k / size exactly
                    const double s = static_cast<double>(rng.int_range(0, size)) / size * 2.0 - 1.0;
                    push(1.0, s, y);
                }
            }
        }
        const std::int32_t count = static_cast<std::int32_t>(xyz.size() / 3u);
        std::vector<std::uint8_t> want(xyz.size()), got(xyz.size());
        for (int bil = 0; bil <= 1; ++bil) {
            for (std::int32_t i = 0; i < count; ++i) {
                const std::size_t o = static_cast<std::size_t>(i) * 3u;
                if (bil) cube::lookup_bilinear(view, xyz[o], xyz[o + 1], xyz[o + 2], &want[o]);
                else cube::lookup_nearest(view, xyz[o], xyz[o + 1], xyz[o + 2], &want[o]);
            }
            for (const Backend& b : be) {
                b.cube(map.data(), size, bil != 0, xyz.data(), count, got.data());
                long bad = 0;
                std::size_t first_bad = 0;
                for (std::size_t k = 0; k < got.size(); ++k)
                    if (got[k] != want[k] && bad++ == 0) first_bad = k / 3u;
                INFO(b.name << " size " << size << (bil ? " bilinear" : " nearest") << " first mismatch at "
                            << xyz[first_bad * 3u] << " " << xyz[first_bad * 3u + 1] << " " << xyz[first_bad * 3u + 2]);
                CHECK(bad == 0);
            }
        }
    }
}

TEST_CASE("perpixel integer: trilinear bytes are within kTrilinearBytesMaxError of the float trilinear") {
    // A 64x32 chain down to 1x1 with independent random texels on every level: the largest
    // contrast between neighbours and between levels that 8-bit texels allow.
    const std::vector<Backend> be = backends();
    pixlit_test::Rng rng(0x7E1F);
    std::vector<std::vector<std::uint32_t>> texels;
    pl::KernelMips m;
    std::int32_t w = 64, h = 32;
    for (m.count = 0; m.count < pl::kKernelMaxMipLevels; ++m.count) {
        texels.emplace_back(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
        for (std::uint32_t& t : texels.back()) t = static_cast<std::uint32_t>(rng.next());
        pl::KernelTexture& lt = m.level[m.count];
        lt.texels = texels.back().data();
        lt.width = w;
        lt.height = h;
        lt.stride_texels = w;
        if (w == 1 && h == 1) {
            ++m.count;
            break;
        }
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
    REQUIRE(m.count == 7);
    // Pixels: uv anywhere (wrapping), lod from -2 (magnified) to 8 (past the last level) in
    // random directions, plus zero, infinite and NaN derivatives.
    const std::int32_t n = static_cast<std::int32_t>(40000u / pixlit_test::kScaleDiv) + 4;
    std::vector<float> uvd;
    for (std::int32_t i = 0; i < n - 4; ++i) {
        const double lod = rng.range(-2.0, 8.0), a = rng.range(0.0, 6.283185307179586);
        const double rho = std::exp2(lod), ry = rho * rng.range(0.0, 1.0), b = rng.range(0.0, 6.283185307179586);
        const double v[6] = {rng.range(-2.0, 3.0), rng.range(-2.0, 3.0), rho * std::cos(a) / 64.0,
                             rho * std::sin(a) / 32.0, ry * std::cos(b) / 64.0, ry * std::sin(b) / 32.0};
        for (double x : v) uvd.push_back(static_cast<float>(x));
    }
    const float inf = INFINITY, nan = NAN;
    const float extremes[4][6] = {{0.3f, 0.6f, 0, 0, 0, 0}, {0.3f, 0.6f, inf, 0, 0, 0},
                                  {0.3f, 0.6f, nan, nan, 0, 0}, {0.3f, 0.6f, 1e30f, 1e30f, 1e30f, 1e30f}};
    for (const auto& e : extremes)
        for (float x : e) uvd.push_back(x);
    std::vector<std::int32_t> first_bytes;
    for (const Backend& b : be) {
        CAPTURE(b.name);
        std::vector<std::int32_t> bytes(static_cast<std::size_t>(n) * 4u);
        std::vector<float> floats(bytes.size());
        b.trilinear(m, uvd.data(), n, bytes.data(), floats.data());
        double max_err = 0, sum = 0;
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            REQUIRE(bytes[i] >= 0);
            REQUIRE(bytes[i] <= 255);
            const double d = std::fabs(static_cast<double>(bytes[i]) - static_cast<double>(floats[i]));
            max_err = d > max_err ? d : max_err;
            sum += d;
        }
        MESSAGE(std::string(b.name) << ": trilinear bytes vs float: max " << max_err << ", mean " << sum / static_cast<double>(bytes.size()));
        CHECK(max_err < static_cast<double>(pl::detail::kTrilinearBytesMaxError));
        // The fixed-point result is the same on every ISA.
        if (first_bytes.empty()) first_bytes = bytes;
        else CHECK(bytes == first_bytes);
    }
}

namespace {

// Textures for the fetches' run paths (texel_gather_near, and the AVX2 and AVX-512 bilinear
// taps' runs): each has exactly the texels a view's buffer must hold, (height - 1) stride + width,
// so a run that read past them fails a sanitizer build, and the padding between rows holds
// texels of its own, so a run that read a wrong texel fails a comparison.
struct RunTexture {
    std::int32_t w, h, stride;
};
const RunTexture kRunTextures[] = {{256, 256, 256}, {37, 19, 40}, {64, 8, 64}, {8, 8, 8}, {5, 3, 9}, {1, 1, 1}};

pl::KernelTexture run_texture(const RunTexture& tx, pixlit_test::Rng& rng, std::vector<std::uint32_t>& storage) {
    storage.assign(static_cast<std::size_t>((tx.h - 1) * tx.stride + tx.w), 0u);
    for (std::uint32_t& t : storage) t = static_cast<std::uint32_t>(rng.next());
    pl::KernelTexture t;
    t.texels = storage.data();
    t.width = tx.w;
    t.height = tx.h;
    t.stride_texels = tx.stride;
    return t;
}

// (u, v) pairs: rows of 64 pixels along u (blocks of 16 and 8 lanes start on a row),
// magnified to minified, forwards and backwards, on the first, a middle and the last row,
// starting at the left, near the right end (runs that would end past the buffer, and those
// that end at it) and anywhere (across the wrap); then pixels anywhere. offset: added to
// each row's texel coordinates (0.5: nearest at texel centres; bilinear anywhere between).
std::vector<float> run_uv(const RunTexture& tx, pixlit_test::Rng& rng, double offset) {
    const double steps[] = {0.1, 0.38, 1.0, 1.9, 2.5, 4.0, -0.38, -1.0, -2.5};
    std::vector<float> uv;
    const std::int32_t rows[3] = {0, tx.h / 2, tx.h - 1};
    for (double step : steps)
        for (std::int32_t y : rows) {
            const std::int32_t starts[8] = {0, tx.w - 40, tx.w - 32, tx.w - 20, tx.w - 8, tx.w - 7, tx.w - 3,
                                            rng.int_range(0, tx.w - 1)};
            for (std::int32_t x0 : starts)
                for (int i = 0; i < 64; ++i) {
                    const double x = (x0 > 0 ? x0 : 0) + offset + step * i;
                    uv.push_back(static_cast<float>(x / tx.w));
                    uv.push_back(static_cast<float>((y + offset) / tx.h));
                }
        }
    for (int i = 0; i < 512; ++i) {
        uv.push_back(static_cast<float>(rng.range(-2.0, 3.0)));
        uv.push_back(static_cast<float>(rng.range(-2.0, 3.0)));
    }
    return uv;
}

}  // namespace

TEST_CASE("perpixel: the nearest fetch reads the texels the wrap names, by runs or gathers, inside the buffer") {
    pixlit_test::Rng rng(0x4EA5);
    const std::vector<Backend> be = backends();
    for (const RunTexture& tx : kRunTextures) {
        CAPTURE(tx.w);
        CAPTURE(tx.h);
        std::vector<std::uint32_t> storage;
        const pl::KernelTexture t = run_texture(tx, rng, storage);
        const std::vector<float> uv = run_uv(tx, rng, 0.5);
        const std::int32_t n = static_cast<std::int32_t>(uv.size() / 2u);
        // The model: texel (min(trunc(frac(u) w), w - 1), the same in v), as the bytes R, G, B, A
        // in bits 0-7, 8-15, 16-23, 24-31 (the kernels' word on every host).
        std::vector<std::uint32_t> want(static_cast<std::size_t>(n));
        const auto* mem = reinterpret_cast<const std::uint8_t*>(storage.data());
        for (std::int32_t p = 0; p < n; ++p) {
            const auto wrap = [](float c, std::int32_t size) {
                const float f = c - std::floor(c);
                const auto i = static_cast<std::int32_t>(f * static_cast<float>(size));
                return i < size - 1 ? i : size - 1;
            };
            const std::size_t px = static_cast<std::size_t>(p) * 2u;
            const std::size_t at = static_cast<std::size_t>(wrap(uv[px + 1], tx.h) * tx.stride + wrap(uv[px], tx.w)) * 4u;
            want[static_cast<std::size_t>(p)] = static_cast<std::uint32_t>(mem[at]) | static_cast<std::uint32_t>(mem[at + 1]) << 8 |
                                                static_cast<std::uint32_t>(mem[at + 2]) << 16 |
                                                static_cast<std::uint32_t>(mem[at + 3]) << 24;
        }
        for (const Backend& b : be) {
            CAPTURE(b.name);
            std::vector<std::uint32_t> got(static_cast<std::size_t>(n), 0u);
            b.nearest(t, uv.data(), n, got.data());
            std::int32_t bad = 0, first_bad = -1;
            for (std::int32_t p = 0; p < n; ++p)
                if (got[static_cast<std::size_t>(p)] != want[static_cast<std::size_t>(p)]) {
                    if (first_bad < 0) first_bad = p;
                    ++bad;
                }
            INFO("first mismatch at pixel " << first_bad << " of " << n);
            CHECK(bad == 0);
        }
    }
}

TEST_CASE("perpixel: the bilinear fetches are the same on every ISA, by runs or gathers, inside the buffer") {
    // One level and zero derivatives: the byte and float bilinear fetches of level 0, whose
    // taps the AVX2 and AVX-512 kernels load as runs where a row's pairs lie in one. Scalar
    // reads each tap by itself; every ISA's bytes and floats must be the scalar's, bit for bit.
    pixlit_test::Rng rng(0xB11E);
    const std::vector<Backend> be = backends();
    REQUIRE(std::string(be.front().name) == "scalar");
    for (const RunTexture& tx : kRunTextures) {
        CAPTURE(tx.w);
        CAPTURE(tx.h);
        std::vector<std::uint32_t> storage;
        pl::KernelMips m;
        m.level[0] = run_texture(tx, rng, storage);
        m.count = 1;
        const std::vector<float> uv = run_uv(tx, rng, 0.3);
        const std::int32_t n = static_cast<std::int32_t>(uv.size() / 2u);
        std::vector<float> uvd(static_cast<std::size_t>(n) * 6u, 0.0f);
        for (std::size_t p = 0; p < static_cast<std::size_t>(n); ++p) {
            uvd[p * 6u] = uv[p * 2u];
            uvd[p * 6u + 1u] = uv[p * 2u + 1u];
        }
        std::vector<std::int32_t> want_bytes;
        std::vector<float> want_floats;
        for (const Backend& b : be) {
            CAPTURE(b.name);
            std::vector<std::int32_t> bytes(static_cast<std::size_t>(n) * 4u);
            std::vector<float> floats(bytes.size());
            b.trilinear(m, uvd.data(), n, bytes.data(), floats.data());
            if (want_bytes.empty()) {
                want_bytes = bytes;
                want_floats = floats;
                continue;
            }
            std::int32_t bad = 0;
            for (std::size_t i = 0; i < bytes.size(); ++i)
                bad += bytes[i] != want_bytes[i] || floats[i] != want_floats[i] ? 1 : 0;
            CHECK(bad == 0);
        }
    }
}

TEST_CASE("perpixel: every ISA's texture fetch reads rgba8 texels as the bytes R, G, B, A") {
    // TextureFormat::rgba8 is bytes in memory order on every host (core/texture.h). The kernels
    // gather texels as 32-bit words, which a big-endian host loads in reverse order: they once
    // read A, B, G, R there (s390x; the demo scene, which packed its texels as words, hid it,
    // and its mip chains, built byte by byte, came out wrong). At texel centres with zero
    // derivatives the byte (integer rungs) and float (float rungs) fetches return the texel.
    const std::int32_t w = 4, h = 2;
    std::vector<std::uint32_t> storage(static_cast<std::size_t>(w * h));
    auto* mem = reinterpret_cast<std::uint8_t*>(storage.data());
    for (std::size_t i = 0; i < storage.size() * 4u; ++i) mem[i] = static_cast<std::uint8_t>(3 + 7 * i);
    pl::KernelMips m;
    m.count = 1;
    m.level[0].texels = storage.data();
    m.level[0].width = w;
    m.level[0].height = h;
    m.level[0].stride_texels = w;
    std::vector<float> uvd;
    for (std::int32_t y = 0; y < h; ++y)
        for (std::int32_t x = 0; x < w; ++x) {
            const float v[6] = {(static_cast<float>(x) + 0.5f) / static_cast<float>(w),
                                (static_cast<float>(y) + 0.5f) / static_cast<float>(h), 0, 0, 0, 0};
            uvd.insert(uvd.end(), v, v + 6);
        }
    for (const Backend& b : backends()) {
        CAPTURE(b.name);
        std::vector<std::int32_t> bytes(storage.size() * 4u);
        std::vector<float> floats(bytes.size());
        b.trilinear(m, uvd.data(), w * h, bytes.data(), floats.data());
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            CAPTURE(i);
            CHECK(bytes[i] == mem[i]);
            CHECK(floats[i] == static_cast<float>(mem[i]));
        }
    }
}
