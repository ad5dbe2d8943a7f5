#include <doctest/doctest.h>

#include <cmath>

#include "gl_reference.h"
#include "pixlit/config.h"
#include "pixlit/lighting/gl_fixed.h"
#include "pixlit/lighting/spaces.h"

using namespace pixlit;
using namespace pixlit::gl;
using pixlit::test::reference_light;
using pixlit::test::Rng;

namespace {

#if PIXLIT_BARE_METAL
constexpr int kStates = 40;
#else
constexpr int kStates = 500;
#endif

}  // namespace

TEST_CASE("gl fixed: x^e by log2/exp2 tables is within 1e-4 of pow on [0,1] x [0,128]") {
    Rng rng(21);
    double worst = 0.0;
    const int n = PIXLIT_BARE_METAL ? 5000 : 200000;
    for (int k = 0; k < n; ++k) {
        const double pick = rng.uniform();
        double x = pick < 0.05 ? 0.0 : pick < 0.1 ? 1.0 : pick < 0.5 ? 1.0 - std::pow(rng.uniform(), 3.0) : rng.uniform();
        double e = rng.uniform() < 0.1 ? std::floor(rng.uniform(0, 129)) : rng.uniform(0, 128);
        if (e > 128.0) e = 128.0;
        const FxUnit xf = FxUnit::from_double(x);
        const UQ8_24 ef = UQ8_24::from_double(e);
        const double xq = xf.to_double(), eq = ef.to_double();
        const double ref = eq == 0.0 ? 1.0 : std::pow(xq, eq);
        const double got = fixed_power(xf, ef).to_double();
        worst = std::fmax(worst, std::fabs(got - ref));
    }
    MESSAGE("fixed_power max abs error " << worst);
    CHECK(worst <= 1e-4);
    CHECK(fixed_power(FxUnit::from_raw(0), UQ8_24::from_raw(0)).raw == (1 << 30));  // 0^0 = 1
    CHECK(fixed_power(FxUnit::from_raw(0), UQ8_24::from_double(0.5)).raw == 0);
    CHECK(fixed_power(FxUnit::from_double(1.0), UQ8_24::from_double(128.0)).raw == (1 << 30));
    CHECK(fixed_power(FxUnit::from_double(0.5), UQ8_24::from_double(1.0)).raw == (1 << 29));
}

TEST_CASE("gl fixed: 8-bit colours within 0.5 + 0.1 LSB of 255 * double on random scenes") {
    Rng rng(22);
    double worst = 0.0;
    int compared = 0;
    for (int k = 0; k < kStates; ++k) {
        LightingState s = test::random_state(rng, 1 + static_cast<int>(rng.next() % kMaxLights));
        s.model.two_side = true;
        PreparedLighting<double> pd;
        REQUIRE(prepare_eye(s, &pd) == Status::ok);
        PreparedLightingFixed pf;
        REQUIRE(prepare_fixed(pd, &pf) == Status::ok);
        for (int j = 0; j < 16; ++j) {
            const glm::dvec3 v = rng.unit() * rng.uniform(0.0, 1.5);
            // |n| <= 1 is the fixed form's range (n.h is clamped to 1; see gl_fixed.h).
            const glm::dvec3 n = rng.unit() * (rng.uniform() < 0.5 ? 1.0 : rng.uniform(0.3, 1.0));
            const FxPosition vf[3] = {FxPosition::from_double(v.x), FxPosition::from_double(v.y), FxPosition::from_double(v.z)};
            const FxUnit nf[3] = {FxUnit::from_double(n.x), FxUnit::from_double(n.y), FxUnit::from_double(n.z)};
            // The reference sees the same quantised inputs.
            const glm::dvec3 vq(vf[0].to_double(), vf[1].to_double(), vf[2].to_double());
            const glm::dvec3 nq(nf[0].to_double(), nf[1].to_double(), nf[2].to_double());
            const bool back = rng.uniform() < 0.25;
            const auto ref = reference_light(s, glm::dvec4(vq, 1.0), nq, back);
            if (ref.margin < 1e-4) continue;
            const LitColor8 c = light_vertex_fixed(pf, vf, nf, back);
            for (int ch = 0; ch < 4; ++ch) {
                worst = std::fmax(worst, std::fabs(c.primary[ch].raw - 255.0 * ref.pri[ch]));
                worst = std::fmax(worst, std::fabs(c.secondary[ch].raw - 255.0 * ref.sec[ch]));
            }
            ++compared;
        }
    }
    MESSAGE("fixed vs double: max |u8 - 255 ref| = " << worst << " LSB over " << compared << " vertices");
    CHECK(compared > kStates * 8);
    CHECK(worst <= 0.6);
}

TEST_CASE("gl fixed: object space, uniform scale, and range checks") {
    Rng rng(23);
    double worst = 0.0;
    for (int k = 0; k < kStates / 5; ++k) {
        const LightingState s = test::random_state(rng, 4);
        const float sc = rng.uf(0.5, 2.0);
        glm::mat4 mv(1.0f);
        mv[0][0] = mv[1][1] = mv[2][2] = sc;
        mv[3] = glm::vec4(0.1f, -0.2f, -3.0f, 1.0f);
        PreparedLighting<double> pd;
        REQUIRE(prepare_lighting(s, mv, LightingSpace::object, NormalOptions{true, false}, &pd) == Status::ok);
        PreparedLightingFixed pf;
        REQUIRE(prepare_fixed(pd, &pf) == Status::ok);
        for (int j = 0; j < 8; ++j) {
            const glm::dvec3 v = rng.unit() * 0.7;
            const glm::dvec3 n = rng.unit();
            const FxPosition vf[3] = {FxPosition::from_double(v.x), FxPosition::from_double(v.y), FxPosition::from_double(v.z)};
            const FxUnit nf[3] = {FxUnit::from_double(n.x), FxUnit::from_double(n.y), FxUnit::from_double(n.z)};
            const glm::dvec3 vq(vf[0].to_double(), vf[1].to_double(), vf[2].to_double());
            const glm::dvec3 nq(nf[0].to_double(), nf[1].to_double(), nf[2].to_double());
            const glm::dmat4 m(mv);
            const auto ref = reference_light(s, m * glm::dvec4(vq, 1.0), glm::normalize(glm::dmat3(m) * nq));
            if (ref.margin < 1e-4) continue;
            const LitColor8 c = light_vertex_fixed(pf, vf, nf, false);
            for (int ch = 0; ch < 3; ++ch) {
                worst = std::fmax(worst, std::fabs(c.primary[ch].raw - 255.0 * ref.pri[ch]));
                worst = std::fmax(worst, std::fabs(c.secondary[ch].raw - 255.0 * ref.sec[ch]));
            }
        }
    }
    MESSAGE("fixed object space: max " << worst << " LSB");
    CHECK(worst <= 0.6);

    LightingState s = default_state();
    s.light[0].enabled = true;
    s.light[0].position_eye = glm::vec4(5000.0f, 0.0f, 0.0f, 1.0f);
    PreparedLighting<double> pd;
    REQUIRE(prepare_eye(s, &pd) == Status::ok);
    PreparedLightingFixed pf;
    CHECK(prepare_fixed(pd, &pf) == Status::invalid_value);  // beyond kMaxFixedCoordinate
    s.light[0].position_eye = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
    s.light[0].diffuse = glm::vec4(100.0f);
    REQUIRE(prepare_eye(s, &pd) == Status::ok);
    CHECK(prepare_fixed(pd, &pf) == Status::invalid_value);  // colour product beyond 32
    s.light[0].diffuse = glm::vec4(1.0f);
    s.color_material.enabled = true;
    REQUIRE(prepare_eye(s, &pd) == Status::ok);
    CHECK(prepare_fixed(pd, &pf) == Status::invalid_value);  // colour material: float paths only
    CHECK(prepare_fixed(pd, nullptr) == Status::null_pointer);
}
