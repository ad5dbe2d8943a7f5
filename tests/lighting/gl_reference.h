// The GL 2.1 lighting equation (section 2.14.1) written out once more in double precision,
// directly from the specification text and the raw LightingState, as the independent reference
// for the library's prepared evaluation, its spaces and its fixed-point form.
#ifndef PIXLIT_TESTS_GL_REFERENCE_H
#define PIXLIT_TESTS_GL_REFERENCE_H

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "pixlit/lighting/gl_lighting.h"

namespace pixlit::test {

struct RefColor {
    glm::dvec4 pri;
    glm::dvec4 sec;
    // The smallest distance of any discontinuity input from its threshold (spot cone edge,
    // n.VP = 0 for the f factor): callers skip vertices too close to one to compare.
    double margin = 1e9;
};

inline glm::dvec3 d3(const glm::vec4& c) { return glm::dvec3(c.x, c.y, c.z); }

// v_eye: homogeneous eye-space vertex; n_eye: the normal as used by lighting (after the normal
// transform and optional normalize/rescale).
inline RefColor reference_light(const gl::LightingState& s, const glm::dvec4& v_eye,
                                const glm::dvec3& n_eye, bool back = false,
                                const glm::dvec4* vertex_color = nullptr) {
    const gl::Material& m0 = back ? s.back : s.front;
    glm::dvec3 e = d3(m0.emission), a = d3(m0.ambient), d = d3(m0.diffuse), sp = d3(m0.specular);
    double alpha = m0.diffuse.a;
    const auto& cm = s.color_material;
    if (cm.enabled && vertex_color != nullptr &&
        (cm.face == gl::Face::front_and_back || (cm.face == gl::Face::back) == back)) {
        const glm::dvec3 c(*vertex_color);
        switch (cm.mode) {
            case gl::ColorMaterialMode::emission: e = c; break;
            case gl::ColorMaterialMode::ambient: a = c; break;
            case gl::ColorMaterialMode::diffuse: d = c; alpha = vertex_color->a; break;
            case gl::ColorMaterialMode::specular: sp = c; break;
            case gl::ColorMaterialMode::ambient_and_diffuse: a = c; d = c; alpha = vertex_color->a; break;
        }
    }
    const glm::dvec3 n = back ? -n_eye : n_eye;
    const glm::dvec3 V = glm::dvec3(v_eye) / v_eye.w;
    RefColor r;
    glm::dvec3 pri = e + a * d3(s.model.ambient);
    glm::dvec3 sec(0.0);
    for (const gl::Light& l : s.light) {
        if (!l.enabled) continue;
        const glm::dvec4 P(l.position_eye);
        glm::dvec3 VP;
        double att = 1.0;
        if (P.w != 0.0) {
            const glm::dvec3 to = glm::dvec3(P) / P.w - V;
            const double dist = glm::length(to);
            VP = to / dist;
            att = 1.0 / (double(l.constant_attenuation) + double(l.linear_attenuation) * dist +
                         double(l.quadratic_attenuation) * dist * dist);
        } else {
            VP = glm::normalize(glm::dvec3(P));
        }
        double spot = 1.0;
        if (l.spot_cutoff != 180.0f) {
            const double sdot = glm::dot(-VP, glm::normalize(glm::dvec3(l.spot_direction_eye)));
            const double c = l.spot_cutoff == 90.0f ? 0.0 : std::cos(double(l.spot_cutoff) * 3.14159265358979323846 / 180.0);
            r.margin = std::fmin(r.margin, std::fabs(sdot - c));
            if (sdot >= c) {
                spot = l.spot_exponent == 0.0f ? 1.0 : std::pow(std::fmax(sdot, 0.0), double(l.spot_exponent));
            } else {
                spot = 0.0;
            }
        }
        const double ndotvp = std::fmax(glm::dot(n, VP), 0.0);
        r.margin = std::fmin(r.margin, std::fabs(glm::dot(n, VP)));
        const double f = ndotvp != 0.0 ? 1.0 : 0.0;
        const glm::dvec3 VPe = s.model.local_viewer ? glm::normalize(-V) : glm::dvec3(0, 0, 1);
        const glm::dvec3 h = glm::normalize(VP + VPe);
        const double ndoth = std::fmax(glm::dot(n, h), 0.0);
        const double srm = double(m0.shininess);
        const double power = srm == 0.0 ? 1.0 : std::pow(ndoth, srm);
        pri += att * spot * (a * d3(l.ambient) + ndotvp * d * d3(l.diffuse));
        sec += att * spot * f * power * sp * d3(l.specular);
    }
    const auto clamp01 = [](glm::dvec3 x) { return glm::clamp(x, glm::dvec3(0.0), glm::dvec3(1.0)); };
    const double al = glm::clamp(alpha, 0.0, 1.0);
    if (s.model.color_control == gl::ColorControl::separate_specular_color) {
        r.pri = glm::dvec4(clamp01(pri), al);
        r.sec = glm::dvec4(clamp01(sec), 0.0);
    } else {
        r.pri = glm::dvec4(clamp01(pri + sec), al);
        r.sec = glm::dvec4(0.0);
    }
    return r;
}

// A small deterministic generator (xorshift64*), identical on every target.
struct Rng {
    std::uint64_t state;
    explicit Rng(std::uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 1) {}
    std::uint64_t next() {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        return state * 0x2545F4914F6CDD1Dull;
    }
    double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    float uf(double lo, double hi) { return static_cast<float>(uniform(lo, hi)); }
    glm::dvec3 unit() {
        for (;;) {
            const glm::dvec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            const double l = glm::length(v);
            if (l > 0.1 && l <= 1.0) return v / l;
        }
    }
};

// A random but valid lighting state with `lights` enabled lights of mixed kinds.
inline gl::LightingState random_state(Rng& rng, int lights) {
    gl::LightingState s = gl::default_state();
    auto col = [&](double hi) {
        return glm::vec4(rng.uf(0, hi), rng.uf(0, hi), rng.uf(0, hi), rng.uf(0.2, 1.0));
    };
    for (int f = 0; f < 2; ++f) {
        gl::Material& m = f == 0 ? s.front : s.back;
        m.emission = col(0.2);
        m.ambient = col(0.5);
        m.diffuse = col(0.8);
        m.specular = col(0.8);
        const double pick = rng.uniform();
        m.shininess = pick < 0.1 ? 0.0f : pick < 0.2 ? 128.0f : rng.uf(0, 128);
    }
    s.model.ambient = col(0.3);
    s.model.local_viewer = rng.uniform() < 0.5;
    s.model.color_control = rng.uniform() < 0.5 ? gl::ColorControl::single_color
                                                 : gl::ColorControl::separate_specular_color;
    for (int i = 0; i < lights; ++i) {
        gl::Light& l = s.light[i];
        l.enabled = true;
        l.ambient = col(0.2);
        l.diffuse = col(0.8);
        l.specular = col(0.8);
        const glm::dvec3 dir = rng.unit();
        if (rng.uniform() < 0.4) {
            l.position_eye = glm::vec4(glm::vec3(dir * rng.uniform(0.5, 3.0)), 0.0f);
        } else {
            l.position_eye = glm::vec4(glm::vec3(dir * rng.uniform(2.0, 6.0)), 1.0f);
            if (rng.uniform() < 0.5) {
                l.constant_attenuation = rng.uf(0.5, 1.5);
                l.linear_attenuation = rng.uf(0.0, 0.3);
                l.quadratic_attenuation = rng.uf(0.0, 0.05);
            }
        }
        if (rng.uniform() < 0.4) {
            l.spot_cutoff = rng.uniform() < 0.1 ? 90.0f : rng.uf(10, 90);
            l.spot_exponent = rng.uniform() < 0.2 ? 0.0f : rng.uf(0, 128);
            // Aim roughly at the origin so that the cone covers some vertices.
            l.spot_direction_eye = glm::vec3(glm::normalize(-dir + 0.3 * rng.unit()));
        }
    }
    return s;
}

}  // namespace pixlit::test

#endif
