#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_reference.h"
#include "pixlit/config.h"
#include "pixlit/lighting/spaces.h"
#include "pixlit/lighting/transform.h"

using namespace pixlit;
using namespace pixlit::gl;
using pixlit::test::reference_light;
using pixlit::test::Rng;

namespace {

#if PIXLIT_BARE_METAL
constexpr int kTrials = 30;
#else
constexpr int kTrials = 300;
#endif

double max_abs_diff(const glm::dvec4& a, const glm::dvec4& b) {
    const glm::dvec4 d = glm::abs(a - b);
    return std::fmax(std::fmax(d.x, d.y), std::fmax(d.z, d.w));
}

// Rotation * uniform scale (sometimes a mirror) and a translation.
glm::mat4 random_similarity(Rng& rng, double* scale) {
    const glm::vec3 axis(rng.unit());
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(rng.uf(-2, 2), rng.uf(-2, 2), rng.uf(-6, -3)));
    m = glm::rotate(m, rng.uf(0, 6.283), axis);
    const double pick = rng.uniform();
    const float s = pick < 0.3 ? 1.0f : rng.uf(0.25, 4.0);
    const float mirror = rng.uniform() < 0.2 ? -1.0f : 1.0f;
    m = glm::scale(m, glm::vec3(s * mirror, s, s));
    *scale = s;
    return m;
}

struct Lit {
    glm::dvec4 pri, sec;
};

Lit eye_space(const LightingState& s, const glm::mat4& mv, NormalOptions opt, const glm::dvec3& v_obj,
              const glm::dvec3& n_obj) {
    PreparedLighting<float> p;
    REQUIRE(prepare_lighting(s, mv, LightingSpace::eye, opt, &p) == Status::ok);
    const glm::vec4 v_eye = mv * glm::vec4(glm::vec3(v_obj), 1.0f);
    const glm::vec3 n_eye = transform_normal(normal_matrix(mv), rescale_factor(mv), opt, glm::vec3(n_obj));
    const auto c = light_vertex(p, glm::vec3(v_eye) / v_eye.w, n_eye, false, nullptr);
    return {glm::dvec4(c.primary), glm::dvec4(c.secondary)};
}

}  // namespace

TEST_CASE("transform: normal matrix is the inverse-transpose and keeps normals perpendicular") {
    Rng rng(3);
    for (int k = 0; k < 200; ++k) {
        glm::dmat4 m(1.0);
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = r < 3 ? rng.uniform(-2, 2) : 0.0;
        m[3] = glm::dvec4(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3), 1.0);
        if (std::fabs(glm::determinant(glm::dmat3(m))) < 0.05) continue;
        const glm::dmat3 nm = normal_matrix(m);
        const glm::dmat3 expect = glm::transpose(glm::inverse(glm::dmat3(m)));
        for (int c = 0; c < 3; ++c) CHECK(glm::length(nm[c] - expect[c]) < 1e-9);
        // A tangent t perpendicular to n stays perpendicular to the transformed normal.
        const glm::dvec3 n = rng.unit();
        const glm::dvec3 t = glm::normalize(glm::cross(n, rng.unit()));
        const glm::dvec3 t_eye = glm::dmat3(m) * t;
        const glm::dvec3 n_eye = nm * n;
        CHECK(std::fabs(glm::dot(t_eye, n_eye)) < 1e-9 * glm::length(t_eye) * glm::length(n_eye) + 1e-12);
        // The modelview itself (the common mistake) does not, unless it is angle preserving.
        (void)t_eye;
    }
    const glm::dmat4 stretch = glm::scale(glm::dmat4(1.0), glm::dvec3(4.0, 1.0, 1.0));
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 1, 0)), t = glm::normalize(glm::dvec3(1, -1, 0));
    CHECK(std::fabs(glm::dot(glm::dmat3(stretch) * n, glm::dmat3(stretch) * t)) > 1.0);
    CHECK(std::fabs(glm::dot(normal_matrix(stretch) * n, glm::dmat3(stretch) * t)) < 1e-12);
}

TEST_CASE("transform: GL_RESCALE_NORMAL factor and GL_NORMALIZE, zero-length normals") {
    Rng rng(4);
    for (int k = 0; k < 100; ++k) {
        double s = 1.0;
        const glm::dmat4 m(random_similarity(rng, &s));
        const double f = rescale_factor(m);
        CHECK(f == doctest::Approx(s).epsilon(1e-5));
        const glm::dvec3 n = rng.unit();
        NormalOptions opt;
        opt.rescale = true;
        const glm::dvec3 r = transform_normal(normal_matrix(m), f, opt, n);
        CHECK(glm::length(r) == doctest::Approx(1.0).epsilon(1e-5));
        opt.rescale = false;
        CHECK(glm::length(transform_normal(normal_matrix(m), f, opt, n)) == doctest::Approx(1.0 / s).epsilon(1e-5));
    }
    // Non-uniform: f is 1/|third row of M^-1|, exactly as the spec writes it.
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(2, 0.5, 0, 0);
    m[1] = glm::dvec4(0, 3, 0, 0);
    m[2] = glm::dvec4(0.25, 0, 0.5, 0);
    const glm::dmat3 inv = glm::inverse(glm::dmat3(m));
    const double row3 = std::sqrt(inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2]);
    CHECK(rescale_factor(m) == doctest::Approx(1.0 / row3));
    // Zero normal: GL_NORMALIZE gives the zero vector (pixlit's choice), never NaN.
    NormalOptions both{true, true};
    const glm::vec3 z = transform_normal(normal_matrix(glm::mat4(m)), rescale_factor(glm::mat4(m)), both,
                                         glm::vec3(0.0f));
    CHECK(z == glm::vec3(0.0f));
    // ... which lights as emission + ambient only.
    LightingState s = default_state();
    s.light[0].enabled = true;
    s.front.specular = glm::vec4(1.0f);
    PreparedLighting<float> p;
    REQUIRE(prepare_lighting(s, glm::mat4(1.0f), LightingSpace::eye, both, &p) == Status::ok);
    const auto c = light_vertex(p, glm::vec3(0.0f), z, false, nullptr);
    CHECK(c.primary.r == doctest::Approx(0.2 * 0.2).epsilon(1e-6));
    CHECK(std::isfinite(c.primary.g));
}

TEST_CASE("transform: validation and the window mapping") {
    Transforms t;
    t.viewport = {0, 0, 64, 32, 0.0f, 1.0f};
    CHECK(validate(t) == Status::ok);
    t.modelview[1][1] = std::numeric_limits<float>::quiet_NaN();
    CHECK(validate(t) == Status::non_finite);
    t.modelview = glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 1.0f));
    CHECK(validate(t) == Status::invalid_value);
    t.modelview = glm::mat4(1.0f);
    t.viewport.width = 0;
    CHECK(validate(t) == Status::invalid_size);
    t.viewport.width = 64;
    t.viewport.depth_far = 2.0f;
    CHECK(validate(t) == Status::invalid_value);
    t.viewport.depth_far = 1.0f;
    const glm::vec4 w = clip_to_window(t.viewport, glm::vec4(-2.0f, 2.0f, 0.0f, 2.0f));
    CHECK(w.x == doctest::Approx(0.0));
    CHECK(w.y == doctest::Approx(32.0));
    CHECK(w.z == doctest::Approx(0.5));
}

TEST_CASE("spaces: modelview analysis detects non-uniform scale, shear and projection") {
    Rng rng(5);
    for (int k = 0; k < 50; ++k) {
        double s = 1.0;
        const glm::mat4 m = random_similarity(rng, &s);
        const ModelviewAnalysis a = analyse_modelview(m);
        CHECK(a.angle_preserving);
        CHECK(a.scale == doctest::Approx(s).epsilon(1e-5));
    }
    CHECK(!analyse_modelview(glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.001f, 1.0f))).angle_preserving);
    glm::mat4 shear(1.0f);
    shear[1][0] = 0.01f;
    CHECK(!analyse_modelview(shear).angle_preserving);
    glm::mat4 proj(1.0f);
    proj[2][3] = -1.0f;
    CHECK(!analyse_modelview(proj).angle_preserving);
    LightingState st = default_state();
    st.light[0].enabled = true;
    PreparedLighting<float> p;
    const glm::mat4 stretch = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 1.0f));
    REQUIRE(prepare_lighting(st, stretch, LightingSpace::object, NormalOptions{}, &p) == Status::ok);
    CHECK(p.space == LightingSpace::eye);
    REQUIRE(prepare_lighting(st, glm::mat4(2.0f), LightingSpace::object, NormalOptions{}, &p) == Status::ok);
    CHECK(p.space == LightingSpace::eye);  // w row (0,0,0,2): not affine
    CHECK(prepare_lighting(st, glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 1.0f)), LightingSpace::object,
                           NormalOptions{}, &p) == Status::invalid_value);
    CHECK(prepare_lighting<float>(st, glm::mat4(1.0f), LightingSpace::object, NormalOptions{}, nullptr) ==
          Status::null_pointer);
    REQUIRE(prepare_lighting(st, glm::scale(glm::mat4(1.0f), glm::vec3(3.0f)), LightingSpace::surface_local,
                             NormalOptions{}, &p) == Status::ok);
    CHECK(p.space == LightingSpace::surface_local);
}

TEST_CASE("spaces: eye, object and surface-local give the GL colour on random scenes") {
    Rng rng(11);
    double worst[3] = {0, 0, 0};
    int compared = 0;
    for (int k = 0; k < kTrials; ++k) {
        double scale = 1.0;
        const glm::mat4 mv = random_similarity(rng, &scale);
        const LightingState s = test::random_state(rng, 1 + static_cast<int>(rng.next() % kMaxLights));
        const int mode = static_cast<int>(rng.next() % 4);
        const NormalOptions opt{mode == 1 || mode == 3, mode == 2 || mode == 3};
        PreparedLighting<float> po, pt;
        REQUIRE(prepare_lighting(s, mv, LightingSpace::object, opt, &po) == Status::ok);
        REQUIRE(prepare_lighting(s, mv, LightingSpace::surface_local, opt, &pt) == Status::ok);
        REQUIRE(po.space == LightingSpace::object);
        for (int j = 0; j < 8; ++j) {
            const glm::dvec3 v_obj = rng.unit() * rng.uniform(0.0, 1.0);
            const bool unit = rng.uniform() < 0.5;
            const glm::dvec3 n_obj = rng.unit() * (unit ? 1.0 : rng.uniform(0.5, 2.0));
            // Reference: GL's eye-space path in double.
            const glm::dmat4 m(mv);
            const glm::dvec4 v_eye = m * glm::dvec4(v_obj, 1.0);
            const glm::dvec3 n_eye = transform_normal(normal_matrix(m), rescale_factor(m), opt, n_obj);
            const auto ref = reference_light(s, v_eye, n_eye);
            if (ref.margin < 1e-3) continue;
            ++compared;
            const Lit e = eye_space(s, mv, opt, v_obj, n_obj);
            worst[0] = std::fmax(worst[0], std::fmax(max_abs_diff(e.pri, ref.pri), max_abs_diff(e.sec, ref.sec)));
            const glm::vec3 n_o = object_normal(po, glm::vec3(n_obj));
            const auto o = light_vertex(po, glm::vec3(v_obj), n_o, false, nullptr);
            worst[1] = std::fmax(worst[1], std::fmax(max_abs_diff(glm::dvec4(o.primary), ref.pri),
                                                     max_abs_diff(glm::dvec4(o.secondary), ref.sec)));
            // Surface-local needs the GL normal to be unit: normalize on, or unit normals with rescale.
            const bool gl_unit = opt.normalize || (unit && opt.rescale) || (unit && scale == 1.0);
            if (gl_unit) {
                const glm::dvec3 nn = glm::normalize(n_obj);
                const glm::dvec3 t = glm::normalize(glm::cross(nn, rng.unit()));
                const glm::dvec3 b = glm::cross(nn, t);
                const auto c = light_vertex_surface_local(pt, glm::vec3(v_obj), glm::vec3(t), glm::vec3(b),
                                                          glm::vec3(nn), false, nullptr);
                worst[2] = std::fmax(worst[2], std::fmax(max_abs_diff(glm::dvec4(c.primary), ref.pri),
                                                         max_abs_diff(glm::dvec4(c.secondary), ref.sec)));
            }
        }
    }
    MESSAGE("max error vs double eye-space GL: eye " << worst[0] << ", object " << worst[1]
                                                     << ", surface-local " << worst[2] << " (" << compared
                                                     << " vertices)");
    CHECK(compared > kTrials * 4);
    // Float tolerance: 5e-5 = 0.013 of an 8-bit step, for |v| <= 1, lights within 6 units and
    // scales in [0.25, 4] (specular powers up to 128 amplify a 1e-7 angle error by 128).
    for (double w : worst) CHECK(w < 5e-5);
}

TEST_CASE("spaces: object space under non-uniform scale is wrong, so the fallback is needed") {
    Rng rng(12);
    double worst_forced = 0.0, worst_fallback = 0.0;
    for (int k = 0; k < kTrials / 3; ++k) {
        glm::mat4 mv = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -4));
        mv = glm::rotate(mv, rng.uf(0, 6.283), glm::vec3(rng.unit()));
        mv = glm::scale(mv, glm::vec3(rng.uf(0.3, 3.0), rng.uf(0.3, 3.0), rng.uf(0.3, 3.0)));
        const LightingState s = test::random_state(rng, 2);
        const NormalOptions opt{true, false};
        PreparedLighting<double> forced, fallback;
        REQUIRE(prepare_lighting(s, mv, LightingSpace::object, opt, &forced, SpacePolicy::force) == Status::ok);
        REQUIRE(prepare_lighting(s, mv, LightingSpace::object, opt, &fallback) == Status::ok);
        CHECK(forced.space == LightingSpace::object);
        CHECK(fallback.space == LightingSpace::eye);
        const glm::dmat4 m(mv);
        for (int j = 0; j < 8; ++j) {
            const glm::dvec3 v_obj = rng.unit() * 0.8;
            const glm::dvec3 n_obj = rng.unit();
            const glm::dvec4 v_eye = m * glm::dvec4(v_obj, 1.0);
            const glm::dvec3 n_eye = transform_normal(normal_matrix(m), rescale_factor(m), opt, n_obj);
            const auto ref = reference_light(s, v_eye, n_eye);
            const auto f = light_vertex(forced, v_obj, object_normal(forced, n_obj), false, nullptr);
            worst_forced = std::fmax(worst_forced, max_abs_diff(f.primary + f.secondary, ref.pri + ref.sec));
            if (ref.margin < 1e-6) continue;
            const auto e = light_vertex(fallback, glm::dvec3(v_eye), n_eye, false, nullptr);
            worst_fallback = std::fmax(worst_fallback, max_abs_diff(e.primary + e.secondary, ref.pri + ref.sec));
        }
    }
    MESSAGE("non-uniform scale: forced object space error " << worst_forced << ", fallback " << worst_fallback);
    CHECK(worst_forced > 0.1);
    CHECK(worst_fallback < 1e-9);
}

TEST_CASE("spaces: surface-local vectors are the object-space vectors in the tangent frame") {
    Rng rng(13);
    for (int k = 0; k < 50; ++k) {
        double scale = 1.0;
        const glm::mat4 mv = random_similarity(rng, &scale);
        const LightingState s = test::random_state(rng, 1);
        PreparedLighting<double> p;
        REQUIRE(prepare_lighting(s, mv, LightingSpace::surface_local, NormalOptions{true, false}, &p) == Status::ok);
        const glm::dvec3 v = rng.unit() * 0.5;
        const glm::dvec3 n = rng.unit();
        const glm::dvec3 t = glm::normalize(glm::cross(n, rng.unit()));
        const glm::dvec3 b = glm::cross(n, t);
        glm::dvec3 l_t, h_t;
        double att = 0.0;
        surface_local_vectors(p, 0, v, t, b, n, &l_t, &h_t, &att);
        // Against eye space: the light direction at the vertex, rotated into the frame.
        const glm::dmat4 m(mv);
        const glm::dvec3 v_eye(m * glm::dvec4(v, 1.0));
        const glm::dvec4 P(s.light[0].position_eye);
        const glm::dvec3 vp_eye = P.w != 0.0 ? glm::normalize(glm::dvec3(P) / P.w - v_eye) : glm::normalize(glm::dvec3(P));
        const glm::dmat3 r = glm::dmat3(m) / scale;  // rotation part
        // 1e-6: the float modelview is orthogonal * s only to ~1e-7.
        CHECK(std::fabs(l_t.z - glm::dot(r * n, vp_eye)) < 1e-6);
        CHECK(std::fabs(l_t.x - glm::dot(r * t, vp_eye)) < 1e-6);
        CHECK(glm::length(l_t) == doctest::Approx(1.0));
        CHECK(glm::length(h_t) == doctest::Approx(1.0));
        CHECK(att >= 0.0);
    }
}
