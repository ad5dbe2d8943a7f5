#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "perpixel_test_util.h"
#include "pixlit/lighting/combiners.h"

namespace rc = pixlit::lighting::rc;

namespace {
double to_real(std::int32_t v) { return static_cast<double>(v) / 255.0; }
double clampd(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
}  // namespace

TEST_CASE("combiners: div255_round is exact round(p/255) over its whole 16-bit domain") {
    for (std::int32_t p = 0; p <= 255 * 255; ++p) {
        const auto exact = static_cast<std::int32_t>(std::floor(static_cast<double>(p) / 255.0 + 0.5));
        REQUIRE(rc::div255_round(p) == exact);
    }
}

TEST_CASE("combiners: mul is correctly rounded over the full 9-bit x 9-bit signed domain") {
    for (std::int32_t a = -255; a <= 255; ++a)
        for (std::int32_t b = -255; b <= 255; ++b) {
            const double exact = to_real(a) * to_real(b) * 255.0;
            const std::int32_t got = rc::mul(a, b);
            REQUIRE(std::fabs(static_cast<double>(got) - exact) <= 0.5);
            REQUIRE(got == -rc::mul(-a, b));   // symmetric in sign
        }
}

TEST_CASE("combiners: input mappings match the NV_register_combiners formulas") {
    for (std::int32_t x = -255; x <= 255; ++x) {
        const double r = to_real(x);
        const double u = r < 0 ? 0 : r;
        const struct { rc::InputMap m; double exact; double tol_lsb; } cases[] = {
            {rc::InputMap::unsigned_identity, u, 0.0},
            {rc::InputMap::unsigned_invert, 1.0 - clampd(r, 0, 1), 0.0},
            {rc::InputMap::expand_normal, 2 * u - 1, 0.0},
            {rc::InputMap::expand_negate, -2 * u + 1, 0.0},
            {rc::InputMap::half_bias_normal, u - 0.5, 0.5},
            {rc::InputMap::half_bias_negate, -u + 0.5, 0.5},
            {rc::InputMap::signed_identity, r, 0.0},
            {rc::InputMap::signed_negate, -r, 0.0},
        };
        for (const auto& c : cases) {
            const std::int32_t got = rc::map_input(x, c.m);
            REQUIRE(std::fabs(static_cast<double>(got) - c.exact * 255.0) <= c.tol_lsb + 1e-9);
        }
    }
}

TEST_CASE("combiners: output scale and bias then clamp, over every ab+cd sum") {
    const rc::OutScale scales[] = {rc::OutScale::one, rc::OutScale::two, rc::OutScale::four,
                                   rc::OutScale::half};
    const double factor[] = {1.0, 2.0, 4.0, 0.5};
    for (std::int32_t sum = -510; sum <= 510; ++sum)
        for (int si = 0; si < 4; ++si)
            for (int bi = 0; bi < 2; ++bi) {
                const auto bias = bi ? rc::OutBias::minus_half : rc::OutBias::none;
                const double exact =
                    clampd((to_real(sum) - (bi ? 0.5 : 0.0)) * factor[si], -1.0, 1.0) * 255.0;
                const std::int32_t got = rc::output(sum, scales[si], bias);
                // bias 0.5 = 128/255 costs 0.5 LSB before scaling; x0.5 rounds by <= 0.5 LSB.
                const double tol = (bi ? 0.5 * factor[si] : 0.0) + (si == 3 ? 0.5 : 0.0);
                REQUIRE(got >= -255);
                REQUIRE(got <= 255);
                REQUIRE(std::fabs(static_cast<double>(got) - exact) <= tol + 1e-9);
            }
}

TEST_CASE("combiners: dot3 within 1.5 LSB of exact, clamped (seeded 1e6 + axis extremes)") {
    pixlit_test::Rng rng(9);
    const int n = static_cast<int>(1000000u / pixlit_test::kScaleDiv);
    for (int i = 0; i < n + 8; ++i) {
        std::int32_t a[3], b[3];
        for (int k = 0; k < 3; ++k) {
            a[k] = rng.int_range(-255, 255);
            b[k] = rng.int_range(-255, 255);
        }
        if (i >= n) {   // extremes: all +-1
            for (int k = 0; k < 3; ++k) {
                a[k] = (i & 1) ? 255 : -255;
                b[k] = (i & 2) ? 255 : -255;
            }
        }
        double exact = 0;
        for (int k = 0; k < 3; ++k) exact += to_real(a[k]) * to_real(b[k]);
        const std::int32_t got = rc::dot3(a, b);
        REQUIRE(std::fabs(static_cast<double>(got) - clampd(exact, -1, 1) * 255.0) <= 1.5);
    }
}

TEST_CASE("combiners: final combiner A*B+(1-A)*C+D, sampled over the 8-bit^4 domain") {
    // All 2^24 (A,B,C) triples on hosted targets, with D from a seeded stream.
    pixlit_test::Rng rng(3);
    const std::int32_t step = pixlit_test::kScaleDiv > 1 ? 17 : 1;
    for (std::int32_t a = 0; a <= 255; a += step)
        for (std::int32_t b = 0; b <= 255; b += step)
            for (std::int32_t c = 0; c <= 255; c += step) {
                const std::int32_t d = (c & 7) == 0 ? rng.int_range(0, 255) : 0;
                const double ra = to_real(a);
                const double exact = ra * to_real(b) + (1 - ra) * to_real(c);
                const std::int32_t got = rc::final_combiner(a, b, c, d);
                const double want = clampd(exact + to_real(d), 0, 1) * 255.0;
                REQUIRE(std::fabs(static_cast<double>(got) - want) <= 0.5 + 1e-9);
            }
    CHECK(rc::final_combiner(300, -5, 255, 0) == 0);   // inputs are clamped like the hardware
}

TEST_CASE("combiners: specular power by repeated squaring, exhaustive x and exponent") {
    std::int32_t worst = 0;
    for (std::int32_t e = 1; e <= rc::kMaxSpecExponent; ++e) {
        CHECK(rc::reachable_exponent(e, rc::CombinerBudget::unlimited) == e);
        for (std::int32_t x = 0; x <= 255; ++x) {
            const double exact = std::pow(to_real(x), static_cast<double>(e)) * 255.0;
            const auto want = static_cast<std::int32_t>(std::floor(exact + 0.5));
            const std::int32_t got = rc::spec_pow(x, e, rc::CombinerBudget::unlimited);
            const std::int32_t err = got > want ? got - want : want - got;
            if (err > worst) worst = err;
        }
    }
    MESSAGE("spec_pow worst error over x in 0..255, e in 1..128: " << worst << " LSB");
    CHECK(worst <= rc::kSpecPowMaxErrorLsb);
    CHECK(rc::spec_pow(255, 77, rc::CombinerBudget::unlimited) == 255);
    CHECK(rc::spec_pow(0, 5, rc::CombinerBudget::unlimited) == 0);
}

TEST_CASE("combiners: GeForce2 budget evaluates only exponents 1..4") {
    const std::int32_t want[] = {1, 1, 2, 3, 4, 4, 4, 4, 4};
    for (std::int32_t s = 0; s <= 8; ++s)
        CHECK(rc::reachable_exponent(s, rc::CombinerBudget::geforce2) == want[s]);
    CHECK(rc::reachable_exponent(24, rc::CombinerBudget::geforce2) == 4);
    for (std::int32_t x = 0; x <= 255; ++x)
        CHECK(rc::spec_pow(x, 24, rc::CombinerBudget::geforce2) ==
              rc::spec_pow(x, 4, rc::CombinerBudget::unlimited));
}

TEST_CASE("combiners: Newton step renormalises interpolated unit vectors within its bound") {
    pixlit_test::Rng rng(21);
    const int n = static_cast<int>(1000000u / pixlit_test::kScaleDiv);
    double worst_len = 0, worst_angle = 0, worst_len_in = 0;
    for (int i = 0; i < n; ++i) {
        double d[3], len2 = 0;
        do {
            len2 = 0;
            for (double& c : d) {
                c = rng.range(-1, 1);
                len2 += c * c;
            }
        } while (len2 > 1.0 || len2 < 1e-6);
        const double target = rng.range(0.8, 1.0) / std::sqrt(len2);
        std::int32_t v[3], out[3];
        for (int k = 0; k < 3; ++k) {
            d[k] *= target;
            v[k] = static_cast<std::int32_t>(std::lround(d[k] * 255.0));
        }
        rc::newton_step(v, out);
        double ol = 0, il = 0, dotp = 0, dl = 0;
        for (int k = 0; k < 3; ++k) {
            ol += to_real(out[k]) * to_real(out[k]);
            il += to_real(v[k]) * to_real(v[k]);
            dotp += to_real(out[k]) * d[k];
            dl += d[k] * d[k];
        }
        ol = std::sqrt(ol);
        const double cosang = clampd(dotp / (ol * std::sqrt(dl)), -1, 1);
        const double ang = std::acos(cosang) * 180.0 / 3.14159265358979323846;
        worst_len = std::fmax(worst_len, std::fabs(ol - 1));
        worst_len_in = std::fmax(worst_len_in, std::fabs(std::sqrt(il) - 1));
        worst_angle = std::fmax(worst_angle, ang);
    }
    MESSAGE("newton: input length error up to " << worst_len_in << ", after one step "
                                                << worst_len << ", angle " << worst_angle << " deg");
    CHECK(worst_len <= rc::kNewtonMaxLengthError);
    CHECK(worst_len < worst_len_in / 3);   // the step must help
    CHECK(worst_angle <= rc::kNewtonMaxAngleDeg);
}
