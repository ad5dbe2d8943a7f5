// The render entry point: validation, the vertex stage of every path (setup code, GLM
// allowed), the variant lookup and the raster draw.
#include "pixlit/lighting/render.h"

#include <cmath>
#include <cstring>

#include "../common/triangle_chunks.h"
#include "kernel_isa.h"
#include "variant_list.h"
#include "pixlit/lighting/gl_lighting.h"
#include "pixlit/lighting/tangent_frame.h"
#include "pixlit/raster/raster.h"

namespace pixlit {
namespace lighting {

namespace {

constexpr std::size_t kAlign = 64;

std::size_t align_up(std::size_t v) { return (v + kAlign - 1) & ~(kAlign - 1); }

bool finite(float v) { return std::isfinite(v); }
bool finite(const glm::vec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
bool finite(const glm::vec4& v) { return finite(v.x) && finite(v.y) && finite(v.z) && finite(v.w); }
bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        if (!finite(m[c])) return false;
    return true;
}

bool is_positional(const SceneLight& l) { return l.position_world.w != 0.0f; }

struct EyeLight {
    glm::vec4 position;    // eye space; w = 0: unit direction to the light
    glm::vec3 spot_dir;    // unit
    float cos_cutoff;
};

EyeLight to_eye(const SceneLight& l, const glm::mat4& view) {
    EyeLight e;
    e.position = view * l.position_world;
    if (e.position.w != 0.0f) {
        e.position = glm::vec4(glm::vec3(e.position) / e.position.w, 1.0f);
    } else {
        const glm::vec3 d = glm::vec3(e.position);
        const float len = glm::length(d);
        e.position = glm::vec4(len > 0.0f ? d / len : glm::vec3(0, 0, 1), 0.0f);
    }
    const glm::vec3 s = glm::mat3(view) * l.spot_direction_world;
    const float sl = glm::length(s);
    e.spot_dir = sl > 0.0f ? s / sl : glm::vec3(0, 0, -1);
    e.cos_cutoff = -1.0f;
    if constexpr (detail::kAnyPositionalLight && detail::feature_compiled(kFeatSpot))
        if (l.spot_cutoff_deg < 180.0f) e.cos_cutoff = std::cos(l.spot_cutoff_deg * 3.14159265358979f / 180.0f);
    return e;
}

// att * spot at an eye-space point (the GL per-vertex terms).
float att_spot(const SceneLight& l, const EyeLight& e, const glm::vec3& p_eye) {
    if constexpr (!detail::kAnyPositionalLight) return 1.0f;
    if (e.position.w == 0.0f) return 1.0f;
    const glm::vec3 d = glm::vec3(e.position) - p_eye;
    const float dist = glm::length(d);
    float a = 1.0f / (l.k0 + l.k1 * dist + l.k2 * dist * dist);
    if (detail::feature_compiled(kFeatSpot) && e.cos_cutoff > -1.0f) {
        const glm::vec3 ln = dist > 0.0f ? d / dist : glm::vec3(0, 0, 1);
        const float c = -glm::dot(ln, e.spot_dir);
        a *= c >= e.cos_cutoff ? (l.spot_exponent == 0.0f ? 1.0f : std::pow(c > 0.0f ? c : 0.0f, l.spot_exponent)) : 0.0f;
    }
    return a;
}

// The per-vertex path's lighting: the GL fixed-function state the scene and the material
// stand for (lights placed with the camera's view as the modelview, as glLight does), prepared
// in eye space, so that this path is gl_lighting.h's equation and not a copy of it. Separate
// specular always: the kernel adds the secondary colour itself when the scene does not ask
// for it, which is the GL's clamp(primary + secondary) because both are non-negative.
// Its own frame: LightingState is about 1 KB and is not needed while drawing.
__attribute__((noinline)) Status prepare_per_vertex(const Scene& scene, const SceneMaterial& m,
                                                    gl::PreparedLighting<float>* out) {
    gl::LightingState g = gl::default_state();
    const gl::Face f = gl::Face::front_and_back;
    Status st = Status::ok;
    const auto ok = [&st](Status s) {
        if (st == Status::ok) st = s;
    };
    ok(gl::set_material_color(g, f, gl::MaterialColor::emission, glm::vec4(m.emission, 1.0f)));
    ok(gl::set_material_color(g, f, gl::MaterialColor::ambient, glm::vec4(m.ambient, 1.0f)));
    ok(gl::set_material_color(g, f, gl::MaterialColor::diffuse, glm::vec4(m.diffuse, m.alpha)));
    ok(gl::set_material_color(g, f, gl::MaterialColor::specular, glm::vec4(m.specular, 1.0f)));
    ok(gl::set_shininess(g, f, m.shininess));
    ok(gl::set_light_model_ambient(g, glm::vec4(scene.global_ambient, 1.0f)));
    gl::set_local_viewer(g, scene.local_viewer);
    gl::set_color_control(g, gl::ColorControl::separate_specular_color);
    for (int i = 0; i < scene.light_count; ++i) {
        const SceneLight& l = scene.lights[i];
        ok(gl::set_light_enabled(g, i, true));
        ok(gl::set_light_color(g, i, gl::LightColor::ambient, glm::vec4(l.ambient, 1.0f)));
        ok(gl::set_light_color(g, i, gl::LightColor::diffuse, glm::vec4(l.diffuse, 1.0f)));
        ok(gl::set_light_color(g, i, gl::LightColor::specular, glm::vec4(l.specular, 1.0f)));
        ok(gl::set_light_position(g, i, l.position_world, scene.camera.view));
        ok(gl::set_spot_direction(g, i, l.spot_direction_world, scene.camera.view));
        ok(gl::set_spot_cutoff(g, i, l.spot_cutoff_deg));
        ok(gl::set_spot_exponent(g, i, l.spot_exponent));
        ok(gl::set_attenuation(g, i, l.k0, l.k1, l.k2));
    }
    if (st != Status::ok) return st;
    return gl::prepare_eye(g, out);
}

// Only a build with the per-vertex path carries the prepared GL state (about 1.5 KB of stack).
template <bool kCompiled>
struct PerVertexLighting {
    const gl::PreparedLighting<float>* prepare(const Scene&, const SceneMaterial&, Status* st) {
        *st = Status::ok;
        return nullptr;
    }
};
template <>
struct PerVertexLighting<true> {
    gl::PreparedLighting<float> p;
    const gl::PreparedLighting<float>* prepare(const Scene& scene, const SceneMaterial& m, Status* st) {
        *st = prepare_per_vertex(scene, m, &p);
        return &p;
    }
};

// One object's vertex stage (setup code, GLM allowed): clip position and the path's varyings
// of mesh vertex v into out[0..stride).
struct VertexStage {
    static constexpr bool kSl = detail::path_compiled(Path::surface_local);
    static constexpr bool kPv = detail::path_compiled(Path::per_vertex);
    static constexpr bool kEyeFrame = detail::path_compiled(Path::texel_matrix) || detail::path_compiled(Path::reference);

    const Scene* scene = nullptr;
    const Mesh* mesh = nullptr;
    const EyeLight* eye_lights = nullptr;
    const gl::PreparedLighting<float>* gl = nullptr;   // per_vertex
    VariantKey key;
    VaryingLayout lay;
    std::size_t stride = 0;
    glm::mat4 mv{1.0f}, mvp{1.0f};
    glm::mat3 nm{1.0f};                                // inverse transpose of mv
    glm::vec3 eye_object{0.0f}, view_dir_object{0.0f, 0.0f, 1.0f};   // surface_local
    glm::vec4 light_object[kMaxPerPixelLights];
    glm::vec3 half_eye[kMaxPerPixelLights];            // texel dots: unit H of each light, per draw

    void run(std::uint32_t v, float* out) const {
        const Mesh& m = *mesh;
        float* var = out + 4;
        const glm::vec3 p = m.position(v);
        const glm::vec4 clip = mvp * glm::vec4(p, 1.0f);
        for (int c = 0; c < 4; ++c) out[c] = clip[c];
        const glm::vec3 p_eye = glm::vec3(mv * glm::vec4(p, 1.0f));
        const glm::vec3 n_obj = m.normal(v);
        if (lay.uv >= 0) {
            const glm::vec2 t = m.uvs ? m.uv(v) : glm::vec2(0.0f);
            var[lay.uv] = t.x;
            var[lay.uv + 1] = t.y;
        }
        if constexpr (kPv) if (key.path == Path::per_vertex) {
            // GL_NORMALIZE semantics: the transformed normal made unit.
            glm::vec3 n = nm * n_obj;
            const float nl = glm::length(n);
            n = nl > 0.0f ? n / nl : glm::vec3(0.0f);
            const gl::LitColor<float> c = gl::light_vertex(*gl, p_eye, n, false, nullptr);
            for (int i = 0; i < 3; ++i) {
                var[lay.primary + i] = c.primary[i];
                var[lay.secondary + i] = c.secondary[i];
            }
            return;
        }
        glm::vec3 t_obj(1, 0, 0), b_obj(0, 1, 0);
        if (m.tangents != nullptr) {
            const glm::vec4 t4 = m.tangent(v);
            t_obj = glm::vec3(t4);
            b_obj = t4.w * glm::cross(n_obj, t_obj);
        }
        if constexpr (kSl) if (key.path == Path::surface_local) {
            // GeForce2 set-up: object-space L and V, moved into the tangent frame by its
            // transpose. Under a non-uniform model scale the object-space angles are not
            // the eye-space ones: the error this path is known for (tests measure it).
            const auto to_tangent = [&](const glm::vec3& d) {
                return glm::vec3(glm::dot(t_obj, d), glm::dot(b_obj, d), glm::dot(n_obj, d));
            };
            const glm::vec3 v_obj = scene->local_viewer ? glm::normalize(eye_object - p) : view_dir_object;
            const glm::vec3 vt = to_tangent(v_obj);
            for (int c = 0; c < 3; ++c) var[lay.view + c] = vt[c];
            for (std::int32_t i = 0; i < scene->light_count; ++i) {
                const glm::vec4& lo = light_object[i];
                const glm::vec3 l_obj = lo.w != 0.0f ? glm::normalize(glm::vec3(lo) / lo.w - p) : glm::vec3(lo);
                const glm::vec3 lt = to_tangent(l_obj);
                for (int c = 0; c < 3; ++c) var[lay.light[i] + c] = lt[c];
                if (lay.atten[i] >= 0) var[lay.atten[i]] = att_spot(scene->lights[i], eye_lights[i], p_eye);
            }
            return;
        }
        // texel matrix and reference: T, B, N through the normal matrix (correct for any
        // invertible modelview), scaled together so that the geometric normal is unit.
        if constexpr (!kEyeFrame) return;
        const glm::vec3 n_e = nm * n_obj;
        const float len = glm::length(n_e);
        const float s = len > 0.0f ? 1.0f / len : 1.0f;
        const glm::vec3 t_e = nm * t_obj * s, b_e = nm * b_obj * s, nn_e = n_e * s;
        if (detail::texel_dots(key)) {
            // The rows' dots with each light's direction and half vector (directional lights,
            // infinite viewer: both per-draw constants).
            const auto to_texel = [&](const glm::vec3& d) {
                return glm::vec3(glm::dot(t_e, d), glm::dot(b_e, d), glm::dot(nn_e, d));
            };
            for (std::int32_t i = 0; i < scene->light_count; ++i) {
                const glm::vec3 lt = to_texel(glm::vec3(eye_lights[i].position));
                for (int c = 0; c < 3; ++c) var[lay.light[i] + c] = lt[c];
                if (lay.half[i] < 0) continue;
                const glm::vec3 ht = to_texel(half_eye[i]);
                for (int c = 0; c < 3; ++c) var[lay.half[i] + c] = ht[c];
            }
            return;
        }
        for (int c = 0; c < 3; ++c) {
            if (lay.position >= 0) var[lay.position + c] = p_eye[c];
            var[lay.frame + c] = t_e[c];
            var[lay.frame + 3 + c] = b_e[c];
            var[lay.frame + 6 + c] = nn_e[c];
        }
        for (std::int32_t i = 0; i < scene->light_count; ++i)
            if (lay.atten[i] >= 0) var[lay.atten[i]] = att_spot(scene->lights[i], eye_lights[i], p_eye);
    }
};

std::int32_t to_rc_u(float x) {
    const float c = x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
    return static_cast<std::int32_t>(c * 255.0f + 0.5f);
}

KernelTexture kernel_texture(const TextureView& t) {
    KernelTexture k;
    k.texels = static_cast<const std::uint32_t*>(t.data);
    k.width = t.width;
    k.height = t.height;
    k.stride_texels = t.stride_bytes / 4;
    return k;
}

static_assert(kKernelMaxMipLevels == kMaxMipLevels, "perpixel.h mirrors sampling.h's level count");

KernelMips kernel_mips(const TextureView& t, const MipChain* chain) {
    KernelMips m;
    m.level[0] = kernel_texture(t);
    m.count = 1;
    if (chain != nullptr && t.data != nullptr) {
        for (std::int32_t i = 1; i < chain->level_count; ++i) m.level[i] = kernel_texture(chain->levels[i]);
        m.count = chain->level_count;
    }
    return m;
}

Status check_texture(const TextureView& t);

// A chain for texture t: level 0 is t, level i is max(1, size >> i) per axis, every level an
// RGBA8 texture the kernels can gather from. invalid_value: level 0 is another texture or
// the chain is empty; invalid_size: a level's size is not the halving of the one above.
Status check_chain(const TextureView& t, const MipChain* chain) {
    if (chain == nullptr) return Status::ok;
    if (t.data == nullptr) return Status::invalid_value;
    if (chain->level_count < 1 || chain->level_count > kMaxMipLevels) return Status::invalid_value;
    const TextureView& l0 = chain->levels[0];
    if (l0.data != t.data || l0.width != t.width || l0.height != t.height || l0.stride_bytes != t.stride_bytes)
        return Status::invalid_value;
    for (std::int32_t i = 1; i < chain->level_count; ++i) {
        const TextureView& l = chain->levels[i];
        if (l.data == nullptr) return Status::null_pointer;
        const Status s = check_texture(l);
        if (s != Status::ok) return s;
        const std::int32_t w = t.width >> i, h = t.height >> i;
        if (l.width != (w > 0 ? w : 1) || l.height != (h > 0 ? h : 1)) return Status::invalid_size;
    }
    return Status::ok;
}

Status check_texture(const TextureView& t) {
    if (t.data == nullptr) return Status::ok;
    const Status s = validate(t);
    if (s != Status::ok) return s;
    if (t.format != TextureFormat::rgba8 || (t.stride_bytes % 4) != 0) return Status::unsupported_format;
    if ((reinterpret_cast<std::uintptr_t>(t.data) & 3u) != 0) return Status::misaligned;
    return Status::ok;
}

std::uint32_t required_attributes(const VariantKey& k) {
    std::uint32_t r = kMeshNormals;
    if (k.features & (kFeatNormalMap | kFeatBaseTexture)) r |= kMeshUvs;
    if ((k.features & kFeatNormalMap) && k.path != Path::per_vertex) r |= kMeshTangents;
    return r;
}

// The kernel parts that this build has (kernel_part.h); absent parts are empty tables.
#define PIXLIT_PP_NO_PART detail::VariantTable{nullptr, 0}
#if PIXLIT_KERNEL_PARTS > 1
#define PIXLIT_PP_PART1(isa) detail::variants_##isa##_p1()
#else
#define PIXLIT_PP_PART1(isa) PIXLIT_PP_NO_PART
#endif
#if PIXLIT_KERNEL_PARTS > 2
#define PIXLIT_PP_PART2(isa) detail::variants_##isa##_p2()
#else
#define PIXLIT_PP_PART2(isa) PIXLIT_PP_NO_PART
#endif
#if PIXLIT_KERNEL_PARTS > 3
#define PIXLIT_PP_PART3(isa) detail::variants_##isa##_p3()
#else
#define PIXLIT_PP_PART3(isa) PIXLIT_PP_NO_PART
#endif
#define PIXLIT_PP_TABLES(isa) \
    detail::KernelTables{{detail::variants_##isa(), PIXLIT_PP_PART1(isa), PIXLIT_PP_PART2(isa), PIXLIT_PP_PART3(isa)}, PIXLIT_KERNEL_PARTS}

detail::KernelTables table_for(Isa isa) {
    switch (isa) {
#if PIXLIT_ENABLE_SSE2
        case Isa::sse2: return PIXLIT_PP_TABLES(sse2);
#endif
#if PIXLIT_ENABLE_AVX2
        case Isa::avx2: return PIXLIT_PP_TABLES(avx2);
#endif
#if PIXLIT_ENABLE_AVX512
        case Isa::avx512: return PIXLIT_PP_TABLES(avx512);
#endif
#if PIXLIT_ENABLE_NEON
        case Isa::neon: return PIXLIT_PP_TABLES(neon);
#endif
        default: return PIXLIT_PP_TABLES(scalar);
    }
}

struct WorkspaceLayout {
    std::size_t cube_offset = 0, cube_bytes = 0;
    std::size_t vertex_offset = 0, vertex_bytes = 0;
    std::uint32_t vertex_slots = 0;   // a mesh with more vertices is drawn in chunks
    std::size_t arena_offset = 0, arena_bytes = 0;
    std::size_t total = 0;
};

// Inputs already validated (render_workspace_bytes and render check them first).
WorkspaceLayout workspace_layout(const Scene& scene, const RenderOptions& opt, std::int32_t w,
                                 std::int32_t h) {
    WorkspaceLayout l;
    if (detail::kAnyCubeMapRung && uses_cube_map(opt.rung) && opt.cube_map == nullptr &&
        (opt.path == Path::surface_local || opt.path == Path::texel_matrix))
        l.cube_bytes = cube::cube_map_bytes(opt.cube_size);
    std::uint32_t vertices = 0;
    std::int32_t varyings = 0;
    for (std::int32_t i = 0; i < scene.object_count; ++i) {
        const SceneObject& o = scene.objects[i];
        if (o.mesh == nullptr) continue;
        if (o.mesh->vertex_count > vertices) vertices = o.mesh->vertex_count;
        const std::int32_t n = detail::layout_for(variant_for(scene, o, opt)).count;
        if (n > varyings) varyings = n;
    }
    if (varyings > raster::kMaxVaryings) varyings = raster::kMaxVaryings;   // render() rejects it
    l.vertex_slots = opt.vertex_slots == 0 || opt.vertex_slots > vertices ? vertices : opt.vertex_slots;
    l.vertex_offset = align_up(l.cube_bytes);
    l.vertex_bytes = static_cast<std::size_t>(l.vertex_slots) * (4u + static_cast<std::size_t>(varyings)) * sizeof(float);
    l.arena_offset = align_up(l.vertex_offset + l.vertex_bytes);
    const std::int32_t tpf = opt.triangles_per_flush > 0 ? opt.triangles_per_flush : kDefaultTrianglesPerFlush;
    l.arena_bytes = raster::Rasterizer::arena_bytes_for(w, h, tpf, varyings, 0);
    l.total = l.arena_offset + l.arena_bytes + kAlign;
    return l;
}

Status check_memory_options(const RenderOptions& opt) {
    if (opt.triangles_per_flush < 0 || opt.triangles_per_flush > kMaxTrianglesPerFlush) return Status::invalid_value;
    if (opt.vertex_slots > 0 && opt.vertex_slots < 3) return Status::invalid_value;
    return Status::ok;
}

}  // namespace

VariantKey variant_for(const Scene& scene, const SceneObject& o, const RenderOptions& opt) noexcept {
    VariantKey k;
    k.path = opt.path;
    k.rung = opt.rung;
    const std::int32_t n = scene.light_count < 0 ? 0 : (scene.light_count > 3 ? 3 : scene.light_count);
    k.light_count = static_cast<std::uint8_t>(n);
    std::uint16_t f = 0;
    for (std::int32_t i = 0; i < n; ++i) {
        const SceneLight& l = scene.lights[i];
        if (is_positional(l)) {
            k.positional_mask = static_cast<std::uint8_t>(k.positional_mask | (1u << i));
            if (l.spot_cutoff_deg < 180.0f) f |= kFeatSpot;
            if (l.k0 != 1.0f || l.k1 != 0.0f || l.k2 != 0.0f) f |= kFeatAttenuation;
        }
    }
    const glm::vec3& s = o.material.specular;
    if (s.x > 0.0f || s.y > 0.0f || s.z > 0.0f) f |= kFeatSpecular;
    if (scene.separate_specular) f |= kFeatSeparateSpecular;
    if (scene.local_viewer) f |= kFeatLocalViewer;
    if (o.normal_map.data != nullptr) f |= kFeatNormalMap;
    if (o.base_texture.data != nullptr) f |= kFeatBaseTexture;
    if (opt.self_shadow) f |= kFeatSelfShadow;
    if (opt.per_pixel_attenuation) f |= kFeatPerPixelAttenuation;
    k.features = f;
    return canonical(k);
}

std::size_t render_workspace_bytes(const Scene& scene, const RenderOptions& opt, std::int32_t width,
                                   std::int32_t height) noexcept {
    if (width <= 0 || height <= 0 || width > kMaxViewDimension || height > kMaxViewDimension) return 0;
    if (scene.object_count < 0 || (scene.object_count > 0 && scene.objects == nullptr)) return 0;
    if (scene.light_count < 0 || scene.light_count > kMaxPerPixelLights ||
        (scene.light_count > 0 && scene.lights == nullptr))
        return 0;
    if (check_memory_options(opt) != Status::ok) return 0;
    return workspace_layout(scene, opt, width, height).total;
}

Status render(const Scene& scene, const RenderOptions& opt, const ColorView& color, const DepthView* depth,
              void* workspace, std::size_t workspace_bytes, VariantKey* missing_key) noexcept {
    // ---- validation: nothing is written before all of it passed --------------------------
    Status st = validate(color);
    if (st != Status::ok) return st;
    if (depth != nullptr) {
        st = validate(*depth);
        if (st != Status::ok) return st;
        if (depth->width != color.width || depth->height != color.height) return Status::invalid_size;
    }
    if (workspace == nullptr) return Status::null_pointer;
    if (scene.object_count < 0 || scene.light_count < 0) return Status::invalid_size;
    if (scene.object_count > 0 && scene.objects == nullptr) return Status::null_pointer;
    if (scene.light_count > 0 && scene.lights == nullptr) return Status::null_pointer;
    if (scene.light_count > kMaxPerPixelLights) return Status::too_many_lights;
    if (!isa_supported(opt.isa)) return Status::not_available;
    if ((st = check_memory_options(opt)) != Status::ok) return st;
    if (!finite(scene.camera.view) || !finite(scene.camera.projection) || !finite(scene.global_ambient))
        return Status::non_finite;
    if (uses_cube_map(opt.rung) && (opt.cube_size < cube::kMinFaceSize || opt.cube_size > cube::kMaxFaceSize))
        return Status::invalid_value;
    for (std::int32_t i = 0; i < scene.light_count; ++i) {
        const SceneLight& l = scene.lights[i];
        if (!finite(l.position_world) || !finite(l.spot_direction_world) || !finite(l.ambient) ||
            !finite(l.diffuse) || !finite(l.specular) || !finite(l.spot_cutoff_deg) ||
            !finite(l.spot_exponent) || !finite(l.k0) || !finite(l.k1) || !finite(l.k2))
            return Status::non_finite;
        if (!((l.spot_cutoff_deg >= 0.0f && l.spot_cutoff_deg <= 90.0f) || l.spot_cutoff_deg == 180.0f))
            return Status::invalid_value;
        if (l.spot_exponent < 0.0f || l.spot_exponent > 128.0f) return Status::invalid_value;
        if (l.k0 < 0.0f || l.k1 < 0.0f || l.k2 < 0.0f || (l.k0 + l.k1 + l.k2) <= 0.0f) return Status::invalid_value;
    }
    const detail::KernelTables table = table_for(opt.isa);
    for (std::int32_t i = 0; i < scene.object_count; ++i) {
        const SceneObject& o = scene.objects[i];
        if (o.mesh == nullptr) return Status::null_pointer;
        const VariantKey k = variant_for(scene, o, opt);
        st = validate(*o.mesh, required_attributes(k));
        if (st != Status::ok) return st;
        if (o.mesh->vertex_count > 0xFFFFFFu) return Status::invalid_size;
        if ((st = check_texture(o.normal_map)) != Status::ok) return st;
        if ((st = check_texture(o.base_texture)) != Status::ok) return st;
        if ((st = check_chain(o.normal_map, o.normal_map_mips)) != Status::ok) return st;
        if ((st = check_chain(o.base_texture, o.base_texture_mips)) != Status::ok) return st;
        if (!finite(o.model) || !finite(o.material.emission) || !finite(o.material.ambient) ||
            !finite(o.material.diffuse) || !finite(o.material.specular) || !finite(o.material.alpha) ||
            !finite(o.material.shininess))
            return Status::non_finite;
        if (o.material.shininess < 0.0f || o.material.shininess > 128.0f) return Status::invalid_value;
        if (detail::find_draw(table, encode(k)) == nullptr) {
            if (missing_key != nullptr) *missing_key = k;
            return Status::variant_not_compiled;
        }
        if (detail::layout_for(k).count > raster::kMaxVaryings) return Status::too_many_varyings;
    }
    const WorkspaceLayout wl = workspace_layout(scene, opt, color.width, color.height);
    if (workspace_bytes < wl.total) return Status::buffer_too_small;

    // ---- workspace ------------------------------------------------------------------------
    std::uint8_t* base = static_cast<std::uint8_t*>(workspace);
    base += (kAlign - (reinterpret_cast<std::uintptr_t>(base) & (kAlign - 1))) & (kAlign - 1);
    const std::uint8_t* cube_texels = opt.cube_map;
    if (detail::kAnyCubeMapRung && wl.cube_bytes > 0) {
        cube::CubeMapView cv;
        st = cube::generate_normalization_cube_map(base + wl.cube_offset, wl.cube_bytes, opt.cube_size, &cv);
        if (st != Status::ok) return st;
        cube_texels = cv.texels;
    }
    float* vbuf = reinterpret_cast<float*>(base + wl.vertex_offset);
    raster::Rasterizer rast(base + wl.arena_offset, wl.arena_bytes);
    st = rast.set_thread_pool(opt.pool);
    if (st != Status::ok) return st;

    const std::int32_t frame_w = opt.frame_width > 0 ? opt.frame_width : color.width;
    const std::int32_t frame_h = opt.frame_height > 0 ? opt.frame_height : color.height;
    EyeLight eye_lights[kMaxPerPixelLights];
    for (std::int32_t i = 0; i < scene.light_count; ++i) eye_lights[i] = to_eye(scene.lights[i], scene.camera.view);

    PerVertexLighting<VertexStage::kPv> pv_lighting;
    for (std::int32_t oi = 0; oi < scene.object_count; ++oi) {
        const SceneObject& o = scene.objects[oi];
        const Mesh& mesh = *o.mesh;
        const VariantKey k = variant_for(scene, o, opt);
        const VaryingLayout lay = detail::layout_for(k);
        const SceneMaterial& mat = o.material;

        KernelUniforms u;
        u.layout = lay;
        u.light_count = scene.light_count;
        const glm::vec3 base_col = mat.emission + mat.ambient * scene.global_ambient;
        for (int c = 0; c < 3; ++c) {
            u.base[c] = base_col[c];
            u.rc_base[c] = to_rc_u(base_col[c]);
        }
        u.alpha = mat.alpha;
        u.rc_alpha = to_rc_u(mat.alpha);
        u.shininess = mat.shininess;
        u.rc_exponent = static_cast<std::int32_t>(mat.shininess + 0.5f);
        if (u.rc_exponent < 1) u.rc_exponent = 1;
        u.budget = opt.budget;
        u.filter = opt.filter;
        u.normal_map = kernel_texture(o.normal_map);
        u.base_texture = kernel_texture(o.base_texture);
        u.normal_map_mips = kernel_mips(o.normal_map, o.normal_map_mips);
        u.base_texture_mips = kernel_mips(o.base_texture, o.base_texture_mips);
        u.cube_texels = cube_texels;
        u.cube_size = opt.cube_size;
        u.cube_filter = opt.cube_filter;
        for (std::int32_t i = 0; i < scene.light_count; ++i) {
            const SceneLight& sl = scene.lights[i];
            const EyeLight& el = eye_lights[i];
            KernelLight& kl = u.light[i];
            for (int c = 0; c < 4; ++c) kl.position_eye[c] = el.position[c];
            for (int c = 0; c < 3; ++c) kl.spot_direction_eye[c] = el.spot_dir[c];
            kl.cos_cutoff = el.cos_cutoff;
            kl.spot_exponent = sl.spot_exponent;
            kl.k0 = sl.k0;
            kl.k1 = sl.k1;
            kl.k2 = sl.k2;
            for (int c = 0; c < 3; ++c) {
                kl.ambient[c] = mat.ambient[c] * sl.ambient[c];
                kl.diffuse[c] = mat.diffuse[c] * sl.diffuse[c];
                kl.specular[c] = mat.specular[c] * sl.specular[c];
                kl.rc_ambient[c] = to_rc_u(kl.ambient[c]);
                kl.rc_diffuse[c] = to_rc_u(kl.diffuse[c]);
                kl.rc_specular[c] = to_rc_u(kl.specular[c]);
            }
        }

        // ---- vertex stage ------------------------------------------------------------------
        VertexStage vs;
        vs.scene = &scene;
        vs.mesh = &mesh;
        vs.eye_lights = eye_lights;
        vs.key = k;
        vs.lay = lay;
        vs.stride = 4u + static_cast<std::size_t>(lay.count);
        vs.mv = scene.camera.view * o.model;
        vs.mvp = scene.camera.projection * vs.mv;
        if constexpr (VertexStage::kPv || VertexStage::kEyeFrame)
            vs.nm = glm::transpose(glm::inverse(glm::mat3(vs.mv)));
        if (k.path == Path::per_vertex) {
            vs.gl = pv_lighting.prepare(scene, mat, &st);
            if (st != Status::ok) return st;
        }
        if (detail::texel_dots(k)) {
            for (std::int32_t i = 0; i < scene.light_count; ++i) {
                const glm::vec3 h = glm::vec3(eye_lights[i].position) + glm::vec3(0.0f, 0.0f, 1.0f);
                const float hl = glm::length(h);
                vs.half_eye[i] = hl > 0.0f ? h / hl : glm::vec3(0.0f);
            }
        }
        if constexpr (VertexStage::kSl) {
            const glm::mat4 inv_mv = glm::inverse(vs.mv);
            vs.eye_object = glm::vec3(inv_mv * glm::vec4(0, 0, 0, 1));
            vs.view_dir_object = glm::normalize(glm::mat3(inv_mv) * glm::vec3(0, 0, 1));
            for (std::int32_t i = 0; i < scene.light_count; ++i) {
                const glm::vec4& pe = eye_lights[i].position;
                vs.light_object[i] = inv_mv * pe;
                if (pe.w == 0.0f) vs.light_object[i] = glm::vec4(glm::normalize(glm::vec3(vs.light_object[i])), 0.0f);
            }
        }

        raster::DrawCall call;
        call.state.viewport = Rect{0, 0, frame_w, frame_h};
        call.state.cull = raster::CullMode::back;
        call.state.depth_func = raster::DepthFunc::less;
        call.vertices.positions = vbuf;
        call.vertices.position_stride_bytes = static_cast<std::int32_t>(vs.stride * sizeof(float));
        call.vertices.varyings = vbuf + 4;
        call.vertices.varying_stride_bytes = static_cast<std::int32_t>(vs.stride * sizeof(float));
        call.vertices.varying_count = lay.count;
        call.color = color;
        call.depth = depth;
        const VariantCode code = encode(k);
        const detail::DrawFn fn = detail::find_draw(table, code);
        if (mesh.vertex_count <= wl.vertex_slots) {
            for (std::uint32_t v = 0; v < mesh.vertex_count; ++v) vs.run(v, vbuf + vs.stride * v);
            call.vertices.vertex_count = static_cast<std::int32_t>(mesh.vertex_count);
            call.indices.indices = mesh.indices;
            call.indices.type = mesh.index_type == IndexType::u16 ? raster::IndexType::u16 : raster::IndexType::u32;
            call.indices.count = static_cast<std::int32_t>(mesh.index_count);
            st = fn(rast, call, u);
            if (st != Status::ok) return st;
            continue;
        }
        // Fewer vertex slots than the mesh has vertices: lit and drawn in chunks; the bytes
        // are those of the whole-mesh draw.
        st = lighting_detail::draw_in_chunks(
            mesh, wl.vertex_slots, call,
            [&](std::uint32_t v, std::uint32_t slot) { vs.run(v, vbuf + vs.stride * slot); },
            [&](const raster::DrawCall& c) { return fn(rast, c, u); });
        if (st != Status::ok) return st;
    }
    return Status::ok;
}

}  // namespace lighting
}  // namespace pixlit
