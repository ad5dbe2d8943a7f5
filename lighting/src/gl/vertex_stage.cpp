#include "pixlit/lighting/vertex_stage.h"

#include "pixlit/lighting/gl_fixed.h"
#include "pixlit/lighting/spaces.h"

namespace pixlit::gl {

std::int32_t gouraud_varying_count(const LightingState& s) noexcept {
    return s.model.two_side ? kGouraudTwoSidedVaryings : kGouraudVaryings;
}

namespace {

void store(float* dst, const LitColor<float>& c) noexcept {
    dst[0] = c.primary.r;
    dst[1] = c.primary.g;
    dst[2] = c.primary.b;
    dst[3] = c.primary.a;
    dst[4] = c.secondary.r;
    dst[5] = c.secondary.g;
    dst[6] = c.secondary.b;
}

void store(float* dst, const LitColor8& c) noexcept {
    for (int k = 0; k < 4; ++k) dst[k] = c.primary[k].to_float();
    for (int k = 0; k < 3; ++k) dst[4 + k] = c.secondary[k].to_float();
}

}  // namespace

Status run_vertex_stage(const Mesh& mesh, const Transforms& t, const LightingState& s,
                        const VertexStageOptions& o, VertexStageOutput* out) noexcept {
    if (out == nullptr || out->clip == nullptr || out->varyings == nullptr) return Status::null_pointer;
    const bool tangent = o.space == LightingSpace::surface_local;
    Status st = validate(mesh, static_cast<std::uint32_t>(kMeshNormals) | (tangent ? static_cast<std::uint32_t>(kMeshTangents) : 0u));
    if (st != Status::ok) return st;
    st = validate(t);
    if (st != Status::ok) return st;
    if (out->capacity < mesh.vertex_count) return Status::buffer_too_small;
    if (o.precision == Precision::fixed && (s.color_material.enabled || tangent))
        return Status::variant_not_compiled;

    PreparedLighting<float> pf;
    PreparedLightingFixed px;
    LightingSpace used = LightingSpace::eye;
    if (o.precision == Precision::fixed) {
        PreparedLighting<double> pd;
        st = prepare_lighting(s, t.modelview, o.space, t.normals, &pd);
        if (st != Status::ok) return st;
        st = prepare_fixed(pd, &px);
        if (st != Status::ok) return st;
        used = pd.space;
        pf.object_normalize = pd.object_normalize;  // object_normal() reads only these two
        pf.object_normal_scale = static_cast<float>(pd.object_normal_scale);
    } else {
        st = prepare_lighting(s, t.modelview, o.space, t.normals, &pf);
        if (st != Status::ok) return st;
        used = pf.space;
    }
    const glm::mat4 mvp = t.projection * t.modelview;
    const glm::mat3 nm = normal_matrix(t.modelview);
    const float rescale = rescale_factor(t.modelview);
    const std::int32_t nv = gouraud_varying_count(s);
    const bool two = s.model.two_side;
    for (std::uint32_t i = 0; i < mesh.vertex_count; ++i) {
        const glm::vec3 p_obj = mesh.position(i);
        const glm::vec4 clip = mvp * glm::vec4(p_obj, 1.0f);
        float* c = out->clip + 4u * i;
        c[0] = clip.x;
        c[1] = clip.y;
        c[2] = clip.z;
        c[3] = clip.w;
        glm::vec4 color(1.0f);
        if (mesh.colors != nullptr) {
            for (int k = 0; k < 4; ++k) color[k] = static_cast<float>(mesh.colors[4u * i + static_cast<std::uint32_t>(k)]) / 255.0f;
        }
        const glm::vec3 n_obj = mesh.normal(i);
        glm::vec3 v, n;
        if (used == LightingSpace::eye) {
            const glm::vec4 v_eye = t.modelview * glm::vec4(p_obj, 1.0f);
            v = glm::vec3(v_eye) / v_eye.w;
            n = transform_normal(nm, rescale, t.normals, n_obj);
        } else {
            v = p_obj;
            n = object_normal(pf, n_obj);
        }
        float* dst = out->varyings + static_cast<std::size_t>(nv) * i;
        if (o.precision == Precision::fixed) {
            if (used != LightingSpace::eye) n = object_normal(pf, n_obj);
            const FxPosition vf[3] = {FxPosition::from_float(v.x), FxPosition::from_float(v.y), FxPosition::from_float(v.z)};
            const FxUnit nf[3] = {FxUnit::from_float(n.x), FxUnit::from_float(n.y), FxUnit::from_float(n.z)};
            store(dst, light_vertex_fixed(px, vf, nf, false));
            if (two) store(dst + kGouraudVaryings, light_vertex_fixed(px, vf, nf, true));
        } else if (used == LightingSpace::surface_local) {
            const glm::vec4 tw = mesh.tangent(i);
            const glm::vec3 nn = detail::safe_normalize(n_obj);
            const glm::vec3 tt(tw);
            const glm::vec3 bb = tw.w * glm::cross(nn, tt);
            store(dst, light_vertex_surface_local(pf, v, tt, bb, nn, false, &color));
            if (two) store(dst + kGouraudVaryings, light_vertex_surface_local(pf, v, tt, bb, nn, true, &color));
        } else {
            store(dst, light_vertex(pf, v, n, false, &color));
            if (two) store(dst + kGouraudVaryings, light_vertex(pf, v, n, true, &color));
        }
    }
    out->varying_count = nv;
    out->space_used = used;
    return Status::ok;
}

}  // namespace pixlit::gl
