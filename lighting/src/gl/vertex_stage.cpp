#include "pixlit/lighting/vertex_stage.h"

#include "pixlit/lighting/gl_fixed.h"
#include "pixlit/lighting/spaces.h"
#include "vertex_stage_plan.h"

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

#if PIXLIT_GL_FIXED
void store(float* dst, const LitColor8& c) noexcept {
    for (int k = 0; k < 4; ++k) dst[k] = c.primary[k].to_float();
    for (int k = 0; k < 3; ++k) dst[4 + k] = c.secondary[k].to_float();
}

// Its own frame: the double-precision state exists only while the fixed state is made.
__attribute__((noinline)) Status prepare_fixed_plan(const LightingState& s, const Transforms& t,
                                                    const VertexStageOptions& o,
                                                    detail::VertexStagePlan* plan) noexcept {
    PreparedLighting<double> pd;
#if PIXLIT_GL_SPACES
    Status st = prepare_lighting(s, t.modelview, o.space, t.normals, &pd);
#else
    (void)t;
    (void)o;
    Status st = prepare_eye(s, &pd);
#endif
    if (st != Status::ok) return st;
    st = prepare_fixed(pd, &plan->px);
    if (st != Status::ok) return st;
    plan->used = pd.space;
    plan->pf.object_normalize = pd.object_normalize;  // object_normal() reads only these two
    plan->pf.object_normal_scale = static_cast<float>(pd.object_normal_scale);
    return Status::ok;
}
#endif

}  // namespace

namespace detail {

Status plan_vertex_stage(const Mesh& mesh, const Transforms& t, const LightingState& s,
                         const VertexStageOptions& o, std::uint32_t capacity, std::uint32_t min_capacity,
                         VertexStagePlan* plan) noexcept {
    const bool tangent = o.space == LightingSpace::surface_local;
    Status st = validate(mesh, static_cast<std::uint32_t>(kMeshNormals) | (tangent ? static_cast<std::uint32_t>(kMeshTangents) : 0u));
    if (st != Status::ok) return st;
    st = validate(t);
    if (st != Status::ok) return st;
    if (capacity < min_capacity) return Status::buffer_too_small;
    if (o.precision == Precision::fixed && (s.color_material.enabled || tangent))
        return Status::variant_not_compiled;
    plan->fixed = o.precision == Precision::fixed;
    if (plan->fixed) {
#if PIXLIT_GL_FIXED
        st = prepare_fixed_plan(s, t, o, plan);
#else
        st = Status::variant_not_compiled;
#endif
    } else {
#if PIXLIT_GL_SPACES
        st = prepare_lighting(s, t.modelview, o.space, t.normals, &plan->pf);
#else
        // Object and surface-local lighting give the GL's eye-space colours (spaces.h); a
        // build without them lights every request in eye space (space_used says so).
        st = prepare_eye(s, &plan->pf);
#endif
        plan->used = plan->pf.space;
    }
    if (st != Status::ok) return st;
    plan->mvp = t.projection * t.modelview;
    plan->modelview = t.modelview;
    plan->nm = normal_matrix(t.modelview);
    plan->rescale = rescale_factor(t.modelview);
    plan->normals = t.normals;
    plan->nv = gouraud_varying_count(s);
    plan->two = s.model.two_side;
    return Status::ok;
}

void light_vertex_at(const VertexStagePlan& plan, const Mesh& mesh, std::uint32_t i, float* c,
                     float* dst) noexcept {
    const glm::vec3 p_obj = mesh.position(i);
    const glm::vec4 clip = plan.mvp * glm::vec4(p_obj, 1.0f);
    c[0] = clip.x;
    c[1] = clip.y;
    c[2] = clip.z;
    c[3] = clip.w;
    glm::vec4 color(1.0f);
    if (mesh.colors != nullptr) {
        for (int k = 0; k < 4; ++k) color[k] = static_cast<float>(mesh.colors[4u * i + static_cast<std::uint32_t>(k)]) / 255.0f;
    }
    const glm::vec3 n_obj = mesh.normal(i);
    const PreparedLighting<float>& pf = plan.pf;
    glm::vec3 v, n;
    if (plan.used == LightingSpace::eye) {
        const glm::vec4 v_eye = plan.modelview * glm::vec4(p_obj, 1.0f);
        v = glm::vec3(v_eye) / v_eye.w;
        n = transform_normal(plan.nm, plan.rescale, plan.normals, n_obj);
    } else {
        v = p_obj;
        n = object_normal(pf, n_obj);
    }
    if (plan.fixed) {
#if PIXLIT_GL_FIXED
        if (plan.used != LightingSpace::eye) n = object_normal(pf, n_obj);
        const FxPosition vf[3] = {FxPosition::from_float(v.x), FxPosition::from_float(v.y), FxPosition::from_float(v.z)};
        const FxUnit nf[3] = {FxUnit::from_float(n.x), FxUnit::from_float(n.y), FxUnit::from_float(n.z)};
        store(dst, light_vertex_fixed(plan.px, vf, nf, false));
        if (plan.two) store(dst + kGouraudVaryings, light_vertex_fixed(plan.px, vf, nf, true));
#endif
        return;
    }
#if PIXLIT_GL_SPACES
    if (plan.used == LightingSpace::surface_local) {
        const glm::vec4 tw = mesh.tangent(i);
        const glm::vec3 nn = detail::safe_normalize(n_obj);
        const glm::vec3 tt(tw);
        const glm::vec3 bb = tw.w * glm::cross(nn, tt);
        store(dst, light_vertex_surface_local(pf, v, tt, bb, nn, false, &color));
        if (plan.two) store(dst + kGouraudVaryings, light_vertex_surface_local(pf, v, tt, bb, nn, true, &color));
        return;
    }
#endif
    store(dst, light_vertex(pf, v, n, false, &color));
    if (plan.two) store(dst + kGouraudVaryings, light_vertex(pf, v, n, true, &color));
}

}  // namespace detail

Status run_vertex_stage(const Mesh& mesh, const Transforms& t, const LightingState& s,
                        const VertexStageOptions& o, VertexStageOutput* out) noexcept {
    if (out == nullptr || out->clip == nullptr || out->varyings == nullptr) return Status::null_pointer;
    detail::VertexStagePlan plan;
    const Status st = detail::plan_vertex_stage(mesh, t, s, o, out->capacity, mesh.vertex_count, &plan);
    if (st != Status::ok) return st;
    for (std::uint32_t i = 0; i < mesh.vertex_count; ++i)
        detail::light_vertex_at(plan, mesh, i, out->clip + 4u * i,
                                out->varyings + static_cast<std::size_t>(plan.nv) * i);
    out->varying_count = plan.nv;
    out->space_used = plan.used;
    return Status::ok;
}

}  // namespace pixlit::gl
