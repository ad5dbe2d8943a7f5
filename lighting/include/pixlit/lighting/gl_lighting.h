// OpenGL 2.1 fixed-function lighting (spec section 2.14.1), per vertex.
//
// State: the GL's light, material, light-model and colour-material state, with GL's initial
// values. Setters validate like the GL: an invalid argument leaves the previous state in force
// and returns a status. The error convention used everywhere in this header:
//   - any NaN or Inf argument                      -> Status::non_finite
//   - a finite argument outside GL's valid range   -> Status::invalid_value (GL INVALID_VALUE)
//   - a light index outside [0, kMaxLights)        -> Status::too_many_lights
// (the GL reports NaN as INVALID_VALUE or leaves it undefined; pixlit separates the two cases
// so that a caller can tell a corrupted input from a range mistake).
//
// Evaluation: a LightingState is prepared once per draw into PreparedLighting<T> (T = float or
// double) for one lighting space (spaces.h), then light_vertex() evaluates, per vertex,
//
//   c_pri = e_cm + a_cm * a_cs
//         + sum_i att_i * spot_i * [ a_cm * a_cli + (n (.) VP_i) d_cm * d_cli ]
//   c_sec = sum_i att_i * spot_i * f_i * (n (.) h_i)^s_rm * s_cm * s_cli
//
// where x (.) y = max(x . y, 0); VP_i is the unit vector from the vertex to light i (for a
// directional light, w = 0, the normalised light position); h_i = normalize(VP_i + VP_e) with
// VP_e the unit vector to the eye (local viewer) or (0, 0, 1) in eye space (infinite viewer);
// f_i = 1 if n (.) VP_i != 0 (so n . VP_i > 0), else 0: the spec writes the clamped product,
// which is not "n . VP_i != 0": a light exactly grazing or behind the surface adds no
// specular. 0^0 = 1 for both the specular and the spot power.
//   att_i = 1 / (k0 + k1 d + k2 d^2) for positional lights (d = eye-space distance), 1 for
//           directional lights (GL applies attenuation only to positional lights).
//   spot_i = 1 if cutoff = 180; else (-VP_i (.) s_dli)^s_rli when -VP_i . s_dli >= cos(cutoff),
//           else 0. As the spec says, this applies to directional lights too (P_pli V = -VP_i,
//           the same for every vertex).
// Alpha: c_pri.a = d_cm.a, c_sec.a = 0. GL_SINGLE_COLOR adds c_sec into c_pri before the
// clamp and returns c_sec = 0; GL_SEPARATE_SPECULAR_COLOR clamps each to [0, 1] and the
// caller adds c_sec after texturing (colour sum, clamped again).
// Two-sided lighting (light_model.two_side) evaluates the back face with the back material and
// the normal negated. Colour material replaces one material property of the chosen face(s) by
// the vertex colour.
#ifndef PIXLIT_LIGHTING_GL_LIGHTING_H
#define PIXLIT_LIGHTING_GL_LIGHTING_H

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "pixlit/core/status.h"

namespace pixlit::gl {

// GL 2.1 requires at least 8 lights; pixlit fixes the count at compile time so that prepared
// state has a fixed size and a draw never allocates.
inline constexpr int kMaxLights = 8;
inline constexpr float kMaxShininess = 128.0f;     // GL: [0, 128]
inline constexpr float kMaxSpotExponent = 128.0f;  // GL: [0, 128]
inline constexpr float kMaxSpotCutoff = 90.0f;     // GL: [0, 90] or exactly 180
inline constexpr float kNoSpotCutoff = 180.0f;

template <class T> using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T> using Vec4 = glm::vec<4, T, glm::defaultp>;
template <class T> using Mat3x3 = glm::mat<3, 3, T, glm::defaultp>;

struct Material {
    glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;
};

// A light as the GL stores it: position and spot direction are in eye coordinates (the GL
// transforms them by the modelview current at glLight time; set_light_position does the same).
struct Light {
    bool enabled = false;
    glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};   // light 0: (1,1,1,1), see default_state()
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};  // light 0: (1,1,1,1)
    glm::vec4 position_eye{0.0f, 0.0f, 1.0f, 0.0f};
    glm::vec3 spot_direction_eye{0.0f, 0.0f, -1.0f};
    float spot_exponent = 0.0f;
    float spot_cutoff = kNoSpotCutoff;
    float constant_attenuation = 1.0f;
    float linear_attenuation = 0.0f;
    float quadratic_attenuation = 0.0f;
};

enum class ColorControl : std::uint8_t { single_color, separate_specular_color };

struct LightModel {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    bool local_viewer = false;
    bool two_side = false;
    ColorControl color_control = ColorControl::single_color;
};

enum class Face : std::uint8_t { front, back, front_and_back };
enum class ColorMaterialMode : std::uint8_t { emission, ambient, diffuse, specular, ambient_and_diffuse };

struct ColorMaterial {
    bool enabled = false;
    Face face = Face::front_and_back;
    ColorMaterialMode mode = ColorMaterialMode::ambient_and_diffuse;
};

struct LightingState {
    Material front;
    Material back;
    Light light[kMaxLights];
    LightModel model;
    ColorMaterial color_material;
};

// GL's initial state: every light disabled, light 0 with white diffuse and specular.
LightingState default_state() noexcept;

enum class MaterialColor : std::uint8_t { emission, ambient, diffuse, specular };
enum class LightColor : std::uint8_t { ambient, diffuse, specular };

// Setters. Colours may be any finite value (GL does not clamp lighting colours).
Status set_material_color(LightingState& s, Face face, MaterialColor which, const glm::vec4& c) noexcept;
Status set_shininess(LightingState& s, Face face, float shininess) noexcept;  // [0, 128]
Status set_light_enabled(LightingState& s, int light, bool enabled) noexcept;
Status set_light_color(LightingState& s, int light, LightColor which, const glm::vec4& c) noexcept;
// p_object is transformed by modelview (as glLightfv(GL_POSITION)); w = 0 means directional.
Status set_light_position(LightingState& s, int light, const glm::vec4& p_object,
                          const glm::mat4& modelview) noexcept;
// d_object is transformed by the upper 3x3 of modelview (as glLightfv(GL_SPOT_DIRECTION)).
Status set_spot_direction(LightingState& s, int light, const glm::vec3& d_object,
                          const glm::mat4& modelview) noexcept;
Status set_spot_exponent(LightingState& s, int light, float exponent) noexcept;  // [0, 128]
Status set_spot_cutoff(LightingState& s, int light, float cutoff_degrees) noexcept;  // [0,90] or 180
// Each coefficient >= 0 as in GL. pixlit also rejects k0 = k1 = k2 = 0 with invalid_value
// (the GL accepts it and then divides by zero; pixlit never produces Inf colours).
Status set_attenuation(LightingState& s, int light, float k0, float k1, float k2) noexcept;
Status set_light_model_ambient(LightingState& s, const glm::vec4& c) noexcept;
void set_local_viewer(LightingState& s, bool local_viewer) noexcept;
void set_two_side(LightingState& s, bool two_side) noexcept;
void set_color_control(LightingState& s, ColorControl control) noexcept;
void set_color_material(LightingState& s, bool enabled, Face face, ColorMaterialMode mode) noexcept;

// Checks a state written directly (not through the setters) by the same rules; prepare()
// calls it.
Status validate(const LightingState& s) noexcept;

// ---- prepared, per-draw form ---------------------------------------------------------------

enum class LightingSpace : std::uint8_t { eye, object, surface_local };

template <class T>
struct PreparedLight {
    Vec4<T> position;        // in the lighting space; w = 0: xyz is the unit direction to the light
    Vec3<T> spot_direction;  // unit, in the lighting space
    T cos_cutoff = T(-1);
    T spot_exponent = T(0);
    T k0 = T(1), k1 = T(0), k2 = T(0);
    bool positional = false;
    bool spot = false;
    bool attenuated = false;
    Vec3<T> ambient, diffuse, specular;  // light colours (used by colour material)
    Vec3<T> ambient_product[2];          // a_cm * a_cli per face (0 front, 1 back)
    Vec3<T> diffuse_product[2];
    Vec3<T> specular_product[2];
};

template <class T>
struct PreparedLighting {
    using scalar_type = T;
    int count = 0;  // enabled lights, packed to the front
    PreparedLight<T> light[kMaxLights];
    Vec3<T> base[2];         // e_cm + a_cm * a_cs per face
    T alpha[2] = {T(1), T(1)};  // d_cm.a per face
    T shininess[2] = {T(0), T(0)};
    Vec3<T> scene_ambient;   // a_cs
    Material material[2];    // raw copies for colour material
    Vec3<T> eye_direction;   // infinite viewer: eye-space (0,0,1) in the lighting space, unit
    Vec3<T> eye_position;    // local viewer: the eye in the lighting space
    T distance_scale = T(1); // eye-space length of one lighting-space unit (uniform scale)
    // Object and surface-local spaces: what the GL normal transform would do to a normal's
    // length, applied to the untransformed normal (eye space: unused, see transform.h).
    T object_normal_scale = T(1);
    bool object_normalize = false;
    bool local_viewer = false;
    bool two_side = false;
    bool separate_specular = false;
    ColorMaterial color_material;
    LightingSpace space = LightingSpace::eye;
};

// Eye-space preparation: light positions and directions are used as stored.
template <class T>
Status prepare_eye(const LightingState& s, PreparedLighting<T>* out) noexcept;

template <class T>
struct LitColor {
    Vec4<T> primary;    // clamped to [0, 1]
    Vec4<T> secondary;  // clamped to [0, 1]; 0 in single-colour mode; alpha 0
};

namespace detail {

template <class T>
inline T spot_or_specular_power(T x, T e) noexcept {
    // GL: 0^0 = 1 (std::pow(0, 0) is 1 too, but make the definition explicit).
    if (e == T(0)) return T(1);
    if (x <= T(0)) return T(0);
    return std::pow(x, e);
}

// GL's final clamp to [0, 1]. Written so that NaN maps to 0 (and +-Inf to 1 and 0): finite
// but extreme state (a denormal attenuation constant makes 1/k0 overflow, and Inf * 0 is NaN)
// must still give a colour in [0, 1]. Identical to glm::clamp for every finite value.
template <class T>
inline T clamp01(T c) noexcept {
    return c > T(0) ? (c < T(1) ? c : T(1)) : T(0);
}

template <class T>
inline Vec3<T> clamp01(const Vec3<T>& v) noexcept {
    return Vec3<T>(clamp01(v.x), clamp01(v.y), clamp01(v.z));
}

// normalize() that maps the zero vector to zero instead of NaN.
template <class T>
inline Vec3<T> safe_normalize(const Vec3<T>& v) noexcept {
    const T len = glm::length(v);
    return len > T(0) ? v / len : Vec3<T>(T(0));
}

template <class T>
inline Vec3<T> rgb(const glm::vec4& c) noexcept {
    return Vec3<T>(static_cast<T>(c.r), static_cast<T>(c.g), static_cast<T>(c.b));
}

}  // namespace detail

namespace detail {

// One body for every space. kTangent: v and the light/eye data are in object space and the
// per-light vectors VP and h are moved into the vertex's frame (columns T, B, N) before the dot
// products, where the normal is (0, 0, 1) by definition.
template <class T, bool kTangent>
inline LitColor<T> light_vertex_impl(const PreparedLighting<T>& p, const Vec3<T>& v, const Vec3<T>& n_in,
                                     const Mat3x3<T>* tbn, bool back, const Vec4<T>* vertex_color) noexcept {
    const int face = back ? 1 : 0;
    const Vec3<T> n = kTangent ? Vec3<T>(T(0), T(0), back ? T(-1) : T(1)) : (back ? -n_in : n_in);
    Vec3<T> base = p.base[face];
    T alpha = p.alpha[face];
    const bool cm = p.color_material.enabled && vertex_color != nullptr &&
                    (p.color_material.face == Face::front_and_back ||
                     (p.color_material.face == Face::front) == (face == 0));
    Vec3<T> cm_color(T(0));
    const auto mode = p.color_material.mode;
    if (cm) {
        cm_color = Vec3<T>(*vertex_color);
        const Material& m = p.material[face];
        const Vec3<T> e = mode == ColorMaterialMode::emission ? cm_color : rgb<T>(m.emission);
        const Vec3<T> a = (mode == ColorMaterialMode::ambient || mode == ColorMaterialMode::ambient_and_diffuse)
                              ? cm_color : rgb<T>(m.ambient);
        base = e + a * p.scene_ambient;
        if (mode == ColorMaterialMode::diffuse || mode == ColorMaterialMode::ambient_and_diffuse) {
            alpha = (*vertex_color).a;
        }
    }
    Vec3<T> pri = base;
    Vec3<T> sec(T(0));
    const T s_rm = p.shininess[face];
    const Vec3<T> vp_eye = p.local_viewer ? safe_normalize(p.eye_position - v) : p.eye_direction;
    for (int i = 0; i < p.count; ++i) {
        const PreparedLight<T>& L = p.light[i];
        Vec3<T> vp;
        T att = T(1);
        if (L.positional) {
            vp = Vec3<T>(L.position) - v;
            const T len = glm::length(vp);
            if (len > T(0)) vp /= len;
            if (L.attenuated) {
                const T d = len * p.distance_scale;
                att = T(1) / (L.k0 + L.k1 * d + L.k2 * d * d);
            }
        } else {
            vp = Vec3<T>(L.position);
        }
        if (L.spot) {
            const T sd = glm::dot(-vp, L.spot_direction);
            if (sd < L.cos_cutoff) continue;  // spot_i = 0: this light adds nothing
            att *= spot_or_specular_power(sd, L.spot_exponent);
        }
        Vec3<T> amb_p = L.ambient_product[face];
        Vec3<T> dif_p = L.diffuse_product[face];
        Vec3<T> spe_p = L.specular_product[face];
        if (cm) {
            if (mode == ColorMaterialMode::ambient || mode == ColorMaterialMode::ambient_and_diffuse)
                amb_p = cm_color * L.ambient;
            if (mode == ColorMaterialMode::diffuse || mode == ColorMaterialMode::ambient_and_diffuse)
                dif_p = cm_color * L.diffuse;
            if (mode == ColorMaterialMode::specular) spe_p = cm_color * L.specular;
        }
        Vec3<T> h = vp + vp_eye;
        if constexpr (kTangent) {
            vp = vp * *tbn;  // row vector times TBN = (T.vp, B.vp, N.vp)
            h = h * *tbn;
        }
        const T n_dot_vp = glm::dot(n, vp);
        Vec3<T> term = amb_p;
        if (n_dot_vp > T(0)) {
            term += n_dot_vp * dif_p;
            const T hl = glm::length(h);
            // h = 0 only if VP = -VP_e: n.h is then taken as 0 (the direction is undefined).
            const T n_dot_h = hl > T(0) ? glm::dot(n, h) / hl : T(0);
            sec += att * spot_or_specular_power(n_dot_h, s_rm) * spe_p;
        }
        pri += att * term;
    }
    LitColor<T> r;
    if (p.separate_specular) {
        r.primary = Vec4<T>(clamp01(pri), clamp01(alpha));
        r.secondary = Vec4<T>(clamp01(sec), T(0));
    } else {
        r.primary = Vec4<T>(clamp01(pri + sec), clamp01(alpha));
        r.secondary = Vec4<T>(T(0));
    }
    return r;
}

}  // namespace detail

// Lights one vertex in the prepared space (eye or object). v: vertex position in that space
// (w already divided out); n: the normal in that space as the GL would use it (eye space: after
// the normal transform and any rescale/normalize, transform.h; object space: object_normal()).
// back: evaluate the back face (back material, normal negated; for two-sided lighting).
// vertex_color: the current colour, used only when colour material is enabled (may be null).
template <class T>
inline LitColor<T> light_vertex(const PreparedLighting<T>& p, const Vec3<T>& v, const Vec3<T>& n,
                                bool back,
                                const Vec4<typename PreparedLighting<T>::scalar_type>* vertex_color) noexcept {
    return detail::light_vertex_impl<T, false>(p, v, n, nullptr, back, vertex_color);
}

}  // namespace pixlit::gl

#endif
