#include "pixlit/lighting/gl_lighting.h"

#include <cmath>

namespace pixlit::gl {

namespace {

bool finite(float x) noexcept { return std::isfinite(x); }
bool finite(const glm::vec4& c) noexcept { return finite(c.x) && finite(c.y) && finite(c.z) && finite(c.w); }
bool finite(const glm::vec3& c) noexcept { return finite(c.x) && finite(c.y) && finite(c.z); }

bool light_index_ok(int i) noexcept { return i >= 0 && i < kMaxLights; }

Status check_range(float x, float lo, float hi) noexcept {
    if (!finite(x)) return Status::non_finite;
    if (x < lo || x > hi) return Status::invalid_value;
    return Status::ok;
}

Status check_cutoff(float c) noexcept {
    if (!finite(c)) return Status::non_finite;
    if (c == kNoSpotCutoff) return Status::ok;
    if (c < 0.0f || c > kMaxSpotCutoff) return Status::invalid_value;
    return Status::ok;
}

Status check_attenuation(float k0, float k1, float k2) noexcept {
    if (!finite(k0) || !finite(k1) || !finite(k2)) return Status::non_finite;
    if (k0 < 0.0f || k1 < 0.0f || k2 < 0.0f) return Status::invalid_value;
    if (k0 == 0.0f && k1 == 0.0f && k2 == 0.0f) return Status::invalid_value;
    return Status::ok;
}

Status check_material(const Material& m) noexcept {
    if (!finite(m.emission) || !finite(m.ambient) || !finite(m.diffuse) || !finite(m.specular))
        return Status::non_finite;
    return check_range(m.shininess, 0.0f, kMaxShininess);
}

Status check_light(const Light& l) noexcept {
    if (!finite(l.ambient) || !finite(l.diffuse) || !finite(l.specular) || !finite(l.position_eye) ||
        !finite(l.spot_direction_eye))
        return Status::non_finite;
    Status st = check_range(l.spot_exponent, 0.0f, kMaxSpotExponent);
    if (st != Status::ok) return st;
    st = check_cutoff(l.spot_cutoff);
    if (st != Status::ok) return st;
    return check_attenuation(l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation);
}

glm::vec4& material_slot(Material& m, MaterialColor which) noexcept {
    switch (which) {
        case MaterialColor::emission: return m.emission;
        case MaterialColor::ambient: return m.ambient;
        case MaterialColor::diffuse: return m.diffuse;
        case MaterialColor::specular: break;
    }
    return m.specular;
}

glm::vec4& light_slot(Light& l, LightColor which) noexcept {
    switch (which) {
        case LightColor::ambient: return l.ambient;
        case LightColor::diffuse: return l.diffuse;
        case LightColor::specular: break;
    }
    return l.specular;
}

}  // namespace

LightingState default_state() noexcept {
    LightingState s;
    s.light[0].diffuse = glm::vec4(1.0f);
    s.light[0].specular = glm::vec4(1.0f);
    return s;
}

Status set_material_color(LightingState& s, Face face, MaterialColor which, const glm::vec4& c) noexcept {
    if (!finite(c)) return Status::non_finite;
    if (face != Face::back) material_slot(s.front, which) = c;
    if (face != Face::front) material_slot(s.back, which) = c;
    return Status::ok;
}

Status set_shininess(LightingState& s, Face face, float shininess) noexcept {
    const Status st = check_range(shininess, 0.0f, kMaxShininess);
    if (st != Status::ok) return st;
    if (face != Face::back) s.front.shininess = shininess;
    if (face != Face::front) s.back.shininess = shininess;
    return Status::ok;
}

Status set_light_enabled(LightingState& s, int light, bool enabled) noexcept {
    if (!light_index_ok(light)) return Status::too_many_lights;
    s.light[light].enabled = enabled;
    return Status::ok;
}

Status set_light_color(LightingState& s, int light, LightColor which, const glm::vec4& c) noexcept {
    if (!light_index_ok(light)) return Status::too_many_lights;
    if (!finite(c)) return Status::non_finite;
    light_slot(s.light[light], which) = c;
    return Status::ok;
}

Status set_light_position(LightingState& s, int light, const glm::vec4& p_object,
                          const glm::mat4& modelview) noexcept {
    if (!light_index_ok(light)) return Status::too_many_lights;
    if (!finite(p_object)) return Status::non_finite;
    const glm::vec4 p_eye = modelview * p_object;
    if (!finite(p_eye)) return Status::non_finite;
    s.light[light].position_eye = p_eye;
    return Status::ok;
}

Status set_spot_direction(LightingState& s, int light, const glm::vec3& d_object,
                          const glm::mat4& modelview) noexcept {
    if (!light_index_ok(light)) return Status::too_many_lights;
    if (!finite(d_object)) return Status::non_finite;
    const glm::vec3 d_eye = glm::mat3(modelview) * d_object;
    if (!finite(d_eye)) return Status::non_finite;
    s.light[light].spot_direction_eye = d_eye;
    return Status::ok;
}

Status set_spot_exponent(LightingState& s, int light, float exponent) noexcept {
    if (!light_index_ok(light)) return Status::too_many_lights;
    const Status st = check_range(exponent, 0.0f, kMaxSpotExponent);
    if (st != Status::ok) return st;
    s.light[light].spot_exponent = exponent;
    return Status::ok;
}

Status set_spot_cutoff(LightingState& s, int light, float cutoff_degrees) noexcept {
    if (!light_index_ok(light)) return Status::too_many_lights;
    const Status st = check_cutoff(cutoff_degrees);
    if (st != Status::ok) return st;
    s.light[light].spot_cutoff = cutoff_degrees;
    return Status::ok;
}

Status set_attenuation(LightingState& s, int light, float k0, float k1, float k2) noexcept {
    if (!light_index_ok(light)) return Status::too_many_lights;
    const Status st = check_attenuation(k0, k1, k2);
    if (st != Status::ok) return st;
    s.light[light].constant_attenuation = k0;
    s.light[light].linear_attenuation = k1;
    s.light[light].quadratic_attenuation = k2;
    return Status::ok;
}

Status set_light_model_ambient(LightingState& s, const glm::vec4& c) noexcept {
    if (!finite(c)) return Status::non_finite;
    s.model.ambient = c;
    return Status::ok;
}

void set_local_viewer(LightingState& s, bool local_viewer) noexcept { s.model.local_viewer = local_viewer; }
void set_two_side(LightingState& s, bool two_side) noexcept { s.model.two_side = two_side; }
void set_color_control(LightingState& s, ColorControl control) noexcept { s.model.color_control = control; }
void set_color_material(LightingState& s, bool enabled, Face face, ColorMaterialMode mode) noexcept {
    s.color_material.enabled = enabled;
    s.color_material.face = face;
    s.color_material.mode = mode;
}

Status validate(const LightingState& s) noexcept {
    Status st = check_material(s.front);
    if (st != Status::ok) return st;
    st = check_material(s.back);
    if (st != Status::ok) return st;
    if (!finite(s.model.ambient)) return Status::non_finite;
    for (const Light& l : s.light) {
        if (!l.enabled) continue;
        st = check_light(l);
        if (st != Status::ok) return st;
    }
    return Status::ok;
}

template <class T>
Status prepare_eye(const LightingState& s, PreparedLighting<T>* out) noexcept {
    if (out == nullptr) return Status::null_pointer;
    const Status st = validate(s);
    if (st != Status::ok) return st;
    *out = PreparedLighting<T>{};
    PreparedLighting<T>& p = *out;
    p.material[0] = s.front;
    p.material[1] = s.back;
    p.scene_ambient = detail::rgb<T>(s.model.ambient);
    for (int f = 0; f < 2; ++f) {
        const Material& m = p.material[f];
        p.base[f] = detail::rgb<T>(m.emission) + detail::rgb<T>(m.ambient) * p.scene_ambient;
        p.alpha[f] = static_cast<T>(m.diffuse.a);
        p.shininess[f] = static_cast<T>(m.shininess);
    }
    for (const Light& l : s.light) {
        if (!l.enabled) continue;
        PreparedLight<T>& L = p.light[p.count++];
        L.positional = l.position_eye.w != 0.0f;
        if (L.positional) {
            const T w = static_cast<T>(l.position_eye.w);
            L.position = Vec4<T>(Vec3<T>(l.position_eye) / w, T(1));
        } else {
            L.position = Vec4<T>(detail::safe_normalize(Vec3<T>(l.position_eye)), T(0));
        }
        L.spot = l.spot_cutoff != kNoSpotCutoff;
        // cos(90 deg) is exactly 0 by definition; std::cos(pi/2) is not.
        L.cos_cutoff = l.spot_cutoff == kMaxSpotCutoff
                           ? T(0)
                           : static_cast<T>(std::cos(static_cast<double>(l.spot_cutoff) * 3.14159265358979323846 / 180.0));
        L.spot_direction = detail::safe_normalize(Vec3<T>(l.spot_direction_eye));
        L.spot_exponent = static_cast<T>(l.spot_exponent);
        L.k0 = static_cast<T>(l.constant_attenuation);
        L.k1 = static_cast<T>(l.linear_attenuation);
        L.k2 = static_cast<T>(l.quadratic_attenuation);
        L.attenuated = L.positional && !(L.k0 == T(1) && L.k1 == T(0) && L.k2 == T(0));
        L.ambient = detail::rgb<T>(l.ambient);
        L.diffuse = detail::rgb<T>(l.diffuse);
        L.specular = detail::rgb<T>(l.specular);
        for (int f = 0; f < 2; ++f) {
            const Material& m = p.material[f];
            L.ambient_product[f] = detail::rgb<T>(m.ambient) * L.ambient;
            L.diffuse_product[f] = detail::rgb<T>(m.diffuse) * L.diffuse;
            L.specular_product[f] = detail::rgb<T>(m.specular) * L.specular;
        }
    }
    p.eye_direction = Vec3<T>(T(0), T(0), T(1));
    p.eye_position = Vec3<T>(T(0));
    p.distance_scale = T(1);
    p.local_viewer = s.model.local_viewer;
    p.two_side = s.model.two_side;
    p.separate_specular = s.model.color_control == ColorControl::separate_specular_color;
    p.color_material = s.color_material;
    p.space = LightingSpace::eye;
    return Status::ok;
}

template Status prepare_eye<float>(const LightingState&, PreparedLighting<float>*) noexcept;
template Status prepare_eye<double>(const LightingState&, PreparedLighting<double>*) noexcept;

}  // namespace pixlit::gl
