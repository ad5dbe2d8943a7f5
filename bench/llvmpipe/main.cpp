// pixlit-bench-llvmpipe: Mesa's llvmpipe and pixlit on the same per-pixel scenes, in one run.
// quad-dir and quad-spot as pixlit-bench-perpixel builds them (1920x1080, brick normal map
// 256x256 tiled 3x2; trilinear on the map's box-filtered mip chain, and nearest without
// mipmaps), drawn by Mesa through OSMesa (offscreen; Debian's libOSMesa runs llvmpipe) with
// a GLSL program that computes what pixlit's texel-matrix path computes, and by pixlit
// (texel_matrix, float_exact, best ISA). Both are compared with pixlit's double-precision
// reference over the pixels all three cover.
//
// Timing: rounds alternate the two renderers (order flipped each round); per frame the wall
// time and the process CPU time (every thread of the process: llvmpipe's rasterizer threads
// too). A llvmpipe frame is glClear + glDrawElements + glFinish, after a warm-up frame per
// (scene, filter) that JIT-compiles the shader variant; a pixlit frame is render() (its
// clears are outside the timing, as in pixlit-bench-perpixel). Medians are printed.
//
// Threads: LP_NUM_THREADS is read once, when the first context creates llvmpipe's screen, so
// --threads sets it before that (default 1: one rasterizer thread beside the thread that
// bins). pixlit then draws on max(1, N) threads.
//
// Exit status 1 (with a message) when Mesa's image is not a sane rendering of the scene:
// fewer than 99 % of the pixels drawn, or its RMSE against the reference above 6 (8-bit
// units), or the same for pixlit. A benchmark is not a test: this only catches a broken
// set-up (no context, a shader that does not compile, a flipped or blank image).
//
//   pixlit-bench-llvmpipe [--quick] [--json] [--threads N] [--rounds N]
//                         [--scene quad-dir|quad-spot] [--filter trilinear|nearest|both]
//                         [--width W --height H]
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>
#if defined(__unix__) || defined(__APPLE__)
#include <time.h>
#define LP_BENCH_PROCESS_CPU 1
#endif

#include <glm/glm.hpp>

#include "scene.h"
#include "pixlit/config.h"
#include "pixlit/core/color.h"
#include "pixlit/lighting/render.h"
#include "pixlit/lighting/sampling.h"
#include "pixlit/platform/clock.h"
#include "pixlit/platform/cpu.h"
#include "../support/quad_bench.h"
#if PIXLIT_HAVE_THREADS
#include "pixlit/platform/threads.h"
#endif

namespace pl = pixlit::lighting;

namespace {

// All threads of the process: llvmpipe rasterizes on threads of its own.
double process_cpu_seconds() {
#ifdef LP_BENCH_PROCESS_CPU
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
#else
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
#endif
}

struct Timing {
    double wall = 0, cpu = 0;
};

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ---- Mesa through OSMesa --------------------------------------------------------------------

// The GL 2.0 entry points, from OSMesaGetProcAddress (libOSMesa links the GL 1.1 ones).
struct Gl2 {
    PFNGLCREATESHADERPROC CreateShader = nullptr;
    PFNGLSHADERSOURCEPROC ShaderSource = nullptr;
    PFNGLCOMPILESHADERPROC CompileShader = nullptr;
    PFNGLGETSHADERIVPROC GetShaderiv = nullptr;
    PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog = nullptr;
    PFNGLDELETESHADERPROC DeleteShader = nullptr;
    PFNGLCREATEPROGRAMPROC CreateProgram = nullptr;
    PFNGLATTACHSHADERPROC AttachShader = nullptr;
    PFNGLBINDATTRIBLOCATIONPROC BindAttribLocation = nullptr;
    PFNGLLINKPROGRAMPROC LinkProgram = nullptr;
    PFNGLGETPROGRAMIVPROC GetProgramiv = nullptr;
    PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog = nullptr;
    PFNGLDELETEPROGRAMPROC DeleteProgram = nullptr;
    PFNGLUSEPROGRAMPROC UseProgram = nullptr;
    PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation = nullptr;
    PFNGLUNIFORM1IPROC Uniform1i = nullptr;
    PFNGLUNIFORM1FPROC Uniform1f = nullptr;
    PFNGLUNIFORM3FVPROC Uniform3fv = nullptr;
    PFNGLUNIFORM4FVPROC Uniform4fv = nullptr;
    PFNGLUNIFORMMATRIX3FVPROC UniformMatrix3fv = nullptr;
    PFNGLUNIFORMMATRIX4FVPROC UniformMatrix4fv = nullptr;
    PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer = nullptr;
    PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray = nullptr;

    template <class Fn>
    static bool get(Fn* fn, const char* name) {
        OSMESAproc p = OSMesaGetProcAddress(name);
        if (p == nullptr) return false;
        *fn = reinterpret_cast<Fn>(p);
        return true;
    }
    bool load() {
        return get(&CreateShader, "glCreateShader") && get(&ShaderSource, "glShaderSource") &&
               get(&CompileShader, "glCompileShader") && get(&GetShaderiv, "glGetShaderiv") &&
               get(&GetShaderInfoLog, "glGetShaderInfoLog") && get(&DeleteShader, "glDeleteShader") &&
               get(&CreateProgram, "glCreateProgram") && get(&AttachShader, "glAttachShader") &&
               get(&BindAttribLocation, "glBindAttribLocation") && get(&LinkProgram, "glLinkProgram") &&
               get(&GetProgramiv, "glGetProgramiv") && get(&GetProgramInfoLog, "glGetProgramInfoLog") &&
               get(&DeleteProgram, "glDeleteProgram") && get(&UseProgram, "glUseProgram") &&
               get(&GetUniformLocation, "glGetUniformLocation") && get(&Uniform1i, "glUniform1i") &&
               get(&Uniform1f, "glUniform1f") && get(&Uniform3fv, "glUniform3fv") &&
               get(&Uniform4fv, "glUniform4fv") && get(&UniformMatrix3fv, "glUniformMatrix3fv") &&
               get(&UniformMatrix4fv, "glUniformMatrix4fv") && get(&VertexAttribPointer, "glVertexAttribPointer") &&
               get(&EnableVertexAttribArray, "glEnableVertexAttribArray");
    }
};

// pixlit's vertex stage for the texel-matrix path (lighting/src/perpixel/render.cpp): T, B
// and N through the normal matrix, scaled together so that N is unit, and p_eye.
// What the vertex shader hands the fragment shader (p_eye only where a light or the viewer is
// local).
const char* kVaryings = R"(varying vec2 v_uv;
varying vec3 v_t;
varying vec3 v_b;
varying vec3 v_n;
#ifdef NEED_POSITION
varying vec3 v_p;
#endif
)";

const char* kVertexShader = R"(attribute vec3 a_pos;
attribute vec3 a_nrm;
attribute vec4 a_tan;
attribute vec2 a_uv;
uniform mat4 u_mv;
uniform mat4 u_mvp;
uniform mat3 u_nm;
void main() {
    gl_Position = u_mvp * vec4(a_pos, 1.0);
    vec3 ne = u_nm * a_nrm;
    float len = length(ne);
    float s = len > 0.0 ? 1.0 / len : 1.0;
    vec3 b = a_tan.w * cross(a_nrm, a_tan.xyz);
    v_t = u_nm * a_tan.xyz * s;
    v_b = u_nm * b * s;
    v_n = ne * s;
#ifdef NEED_POSITION
    v_p = (u_mv * vec4(a_pos, 1.0)).xyz;
#endif
    v_uv = a_uv;
}
)";

// The texel-matrix path's per-pixel equation (the reference's in kernel_body.inl, in
// float), specialised per scene as pixlit's variants are: per light, directional or
// positional (attenuation, spot where the cutoff is below 180), self-shadowing
// s = clamp(8 L . N_geometric, 0, 1) on diffuse and specular, specular only where N.L > 0,
// local or infinite viewer; primary and secondary clamped, then their clamped sum (no base
// texture, so separate specular changes nothing).
std::string fragment_shader(const pl::Scene& s) {
    const pl::SceneMaterial& mat = s.objects[0].material;
    const bool specular = mat.specular != glm::vec3(0.0f);
    bool need_p = s.local_viewer;
    for (std::int32_t i = 0; i < s.light_count; ++i) need_p = need_p || s.lights[i].position_world.w != 0.0f;
    std::string f = "#version 120\n";
    if (need_p) f += "#define NEED_POSITION 1\n";
    f += "#define NL " + std::to_string(s.light_count) + "\n";
    f += R"(uniform sampler2D u_nmap;
uniform vec3 u_base;
uniform vec4 u_lpos[NL];
uniform vec3 u_sdir[NL];
uniform vec4 u_katt[NL];
uniform float u_sexp[NL];
uniform vec3 u_amb[NL];
uniform vec3 u_dif[NL];
uniform vec3 u_spc[NL];
uniform float u_shin;
uniform float u_alpha;
)";
    f += kVaryings;
    f += R"(void main() {
    vec3 m = texture2D(u_nmap, v_uv).rgb * 2.0 - 1.0;
    vec3 n = normalize(v_t * m.x + v_b * m.y + v_n * m.z);
    vec3 ng = normalize(v_n);
)";
    f += s.local_viewer ? "    vec3 vd = normalize(-v_p);\n" : "    vec3 vd = vec3(0.0, 0.0, 1.0);\n";
    f += "    vec3 pri = u_base;\n    vec3 sec = vec3(0.0);\n";
    for (std::int32_t i = 0; i < s.light_count; ++i) {
        const pl::SceneLight& lt = s.lights[i];
        const std::string k = std::to_string(i);
        f += "    {\n";
        if (lt.position_world.w != 0.0f) {
            f += "        vec3 l = u_lpos[" + k + "].xyz - v_p;\n";
            f += "        float d = length(l);\n        l = l / d;\n";
            f += "        float att = 1.0 / (u_katt[" + k + "].x + u_katt[" + k + "].y * d + u_katt[" + k +
                 "].z * d * d);\n";
            if (lt.spot_cutoff_deg < 180.0f) {
                f += "        float c = -dot(l, u_sdir[" + k + "]);\n";
                f += "        att *= c >= u_katt[" + k + "].w ? pow(max(c, 0.0), u_sexp[" + k + "]) : 0.0;\n";
            }
        } else {
            f += "        vec3 l = u_lpos[" + k + "].xyz;\n        float att = 1.0;\n";
        }
        f += "        float ndl = dot(n, l);\n";
        f += "        float ss = clamp(8.0 * dot(ng, l), 0.0, 1.0);\n";
        f += "        pri += att * (u_amb[" + k + "] + (max(ndl, 0.0) * ss) * u_dif[" + k + "]);\n";
        if (specular) {
            f += "        vec3 h = normalize(l + vd);\n";
            f += "        float sp = ndl > 0.0 ? pow(max(dot(n, h), 0.0), u_shin) * ss * att : 0.0;\n";
            f += "        sec += sp * u_spc[" + k + "];\n";
        }
        f += "    }\n";
    }
    f += "    gl_FragColor = vec4(clamp(clamp(pri, 0.0, 1.0) + clamp(sec, 0.0, 1.0), 0.0, 1.0), u_alpha);\n}\n";
    return f;
}

class Mesa {
public:
    ~Mesa() {
        if (ctx_ != nullptr) OSMesaDestroyContext(ctx_);
    }

    // The first context creates llvmpipe's screen, which reads LP_NUM_THREADS.
    bool init(std::int32_t w, std::int32_t h, std::string* err) {
        w_ = w;
        h_ = h;
        ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
        if (ctx_ == nullptr) return fail(err, "OSMesaCreateContextExt failed");
        buf_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u, 0);
        if (!OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, w, h)) return fail(err, "OSMesaMakeCurrent failed");
        if (!gl_.load()) return fail(err, "GL 2.0 entry points missing");
        const GLubyte* r = glGetString(GL_RENDERER);
        renderer_ = r != nullptr ? reinterpret_cast<const char*>(r) : "?";
        glGenTextures(1, &tex_);
        return true;
    }

    const std::string& renderer() const { return renderer_; }

    // Program, texture and state for one scene and filter. chain: the normal map's mip chain
    // (trilinear), or null (nearest, level 0 only).
    bool setup(const demo::OwnedScene& os, const pixlit::MipChain* chain, std::string* err) {
        const pl::Scene& s = os.scene;
        const std::string fs = fragment_shader(s);
        const bool need_p = fs.find("NEED_POSITION") != std::string::npos;
        const std::string vs = std::string("#version 120\n") + (need_p ? "#define NEED_POSITION 1\n" : "") +
                               kVaryings + kVertexShader;
        if (prog_ != 0) gl_.DeleteProgram(prog_);
        prog_ = 0;
        const GLuint v = compile(GL_VERTEX_SHADER, vs, err), f = compile(GL_FRAGMENT_SHADER, fs, err);
        if (v == 0 || f == 0) return false;
        prog_ = gl_.CreateProgram();
        gl_.AttachShader(prog_, v);
        gl_.AttachShader(prog_, f);
        // Attribute 0 aliases the compatibility profile's vertex position.
        gl_.BindAttribLocation(prog_, 0, "a_pos");
        gl_.BindAttribLocation(prog_, 1, "a_nrm");
        gl_.BindAttribLocation(prog_, 2, "a_tan");
        gl_.BindAttribLocation(prog_, 3, "a_uv");
        gl_.LinkProgram(prog_);
        gl_.DeleteShader(v);
        gl_.DeleteShader(f);
        GLint ok = 0;
        gl_.GetProgramiv(prog_, GL_LINK_STATUS, &ok);
        if (!ok) {
            char log[2048] = {};
            gl_.GetProgramInfoLog(prog_, sizeof log, nullptr, log);
            return fail(err, std::string("link: ") + log);
        }
        gl_.UseProgram(prog_);

        // Uniforms: what render() hands its kernels (render.cpp: products of material and
        // light colours, eye-space lights, the spot cutoff's cosine in float).
        const pl::SceneObject& o = s.objects[0];
        const pl::SceneMaterial& mat = o.material;
        const glm::mat4 mv = s.camera.view * o.model;
        const glm::mat4 mvp = s.camera.projection * mv;
        const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(mv)));
        gl_.UniformMatrix4fv(loc("u_mv"), 1, GL_FALSE, &mv[0][0]);
        gl_.UniformMatrix4fv(loc("u_mvp"), 1, GL_FALSE, &mvp[0][0]);
        gl_.UniformMatrix3fv(loc("u_nm"), 1, GL_FALSE, &nm[0][0]);
        const glm::vec3 base = mat.emission + mat.ambient * s.global_ambient;
        gl_.Uniform3fv(loc("u_base"), 1, &base.x);
        gl_.Uniform1f(loc("u_shin"), mat.shininess);
        gl_.Uniform1f(loc("u_alpha"), mat.alpha);
        gl_.Uniform1i(loc("u_nmap"), 0);
        for (std::int32_t i = 0; i < s.light_count; ++i) {
            const pl::SceneLight& l = s.lights[i];
            glm::vec4 pe = s.camera.view * l.position_world;
            if (pe.w != 0.0f) pe = glm::vec4(glm::vec3(pe) / pe.w, 1.0f);
            else pe = glm::vec4(glm::normalize(glm::vec3(pe)), 0.0f);
            const glm::vec3 sd = glm::normalize(glm::mat3(s.camera.view) * l.spot_direction_world);
            const float cos_cutoff =
                l.spot_cutoff_deg < 180.0f ? std::cos(l.spot_cutoff_deg * 3.14159265358979f / 180.0f) : -1.0f;
            const glm::vec4 katt(l.k0, l.k1, l.k2, cos_cutoff);
            const glm::vec3 amb = mat.ambient * l.ambient, dif = mat.diffuse * l.diffuse, spc = mat.specular * l.specular;
            const std::string k = "[" + std::to_string(i) + "]";
            set4(("u_lpos" + k).c_str(), pe);
            set3(("u_sdir" + k).c_str(), sd);
            set4(("u_katt" + k).c_str(), katt);
            gl_.Uniform1f(loc(("u_sexp" + k).c_str()), l.spot_exponent);
            set3(("u_amb" + k).c_str(), amb);
            set3(("u_dif" + k).c_str(), dif);
            set3(("u_spc" + k).c_str(), spc);
        }

        // The normal map and, for trilinear, pixlit's own box-filtered levels (the same texels).
        const pixlit::TextureView& nmap = o.normal_map;
        glBindTexture(GL_TEXTURE_2D, tex_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        const std::int32_t levels = chain != nullptr ? chain->level_count : 1;
        for (std::int32_t i = 0; i < levels; ++i) {
            const pixlit::TextureView& t = i == 0 ? nmap : chain->levels[i];
            glPixelStorei(GL_UNPACK_ROW_LENGTH, t.stride_bytes / 4);
            glTexImage2D(GL_TEXTURE_2D, i, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data);
        }
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, chain != nullptr ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, chain != nullptr ? GL_LINEAR : GL_NEAREST);

        const demo::OwnedMesh& m = os.meshes[0];
        gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, m.positions.data());
        gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, m.normals.data());
        gl_.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 0, m.tangents.data());
        gl_.VertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, 0, m.uvs.data());
        for (GLuint a = 0; a < 4; ++a) gl_.EnableVertexAttribArray(a);
        indices_ = m.indices.data();
        index_count_ = static_cast<GLsizei>(m.indices.size());

        glViewport(0, 0, w_, h_);
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClearDepth(1.0);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDisable(GL_CULL_FACE);
        glDisable(GL_DITHER);
        glDisable(GL_BLEND);
        const GLenum e = glGetError();
        if (e != GL_NO_ERROR) {
            char msg[64];
            std::snprintf(msg, sizeof msg, "GL error 0x%x in set-up", e);
            return fail(err, msg);
        }
        return true;
    }

    // One frame: clear, draw (draw = false: clear only), finish. Returns its wall and CPU time.
    Timing frame(bool draw = true) {
        const double c0 = process_cpu_seconds(), t0 = pixlit::now_seconds();
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (draw) glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, indices_);
        glFinish();
        const double t1 = pixlit::now_seconds(), c1 = process_cpu_seconds();
        return Timing{t1 - t0, c1 - c0};
    }

    // The last frame, top row first (OSMesa's row 0 is the bottom).
    void read(std::vector<std::uint8_t>* rgba) const {
        rgba->resize(buf_.size());
        const std::size_t row = static_cast<std::size_t>(w_) * 4u;
        for (std::int32_t y = 0; y < h_; ++y)
            std::memcpy(rgba->data() + static_cast<std::size_t>(y) * row,
                        buf_.data() + static_cast<std::size_t>(h_ - 1 - y) * row, row);
    }

private:
    static bool fail(std::string* err, const std::string& msg) {
        *err = msg;
        return false;
    }
    GLint loc(const char* name) const { return gl_.GetUniformLocation(prog_, name); }
    void set3(const char* name, const glm::vec3& v) const { gl_.Uniform3fv(loc(name), 1, &v.x); }
    void set4(const char* name, const glm::vec4& v) const { gl_.Uniform4fv(loc(name), 1, &v.x); }
    GLuint compile(GLenum type, const std::string& src, std::string* err) const {
        const GLuint sh = gl_.CreateShader(type);
        const GLchar* p = src.c_str();
        gl_.ShaderSource(sh, 1, &p, nullptr);
        gl_.CompileShader(sh);
        GLint ok = 0;
        gl_.GetShaderiv(sh, GL_COMPILE_STATUS, &ok);
        if (ok) return sh;
        char log[2048] = {};
        gl_.GetShaderInfoLog(sh, sizeof log, nullptr, log);
        *err = std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: " + log;
        gl_.DeleteShader(sh);
        return 0;
    }

    OSMesaContext ctx_ = nullptr;
    Gl2 gl_;
    std::int32_t w_ = 0, h_ = 0;
    std::vector<std::uint8_t> buf_;
    std::string renderer_;
    GLuint tex_ = 0, prog_ = 0;
    const std::uint32_t* indices_ = nullptr;
    GLsizei index_count_ = 0;
};

// ---- pixlit -----------------------------------------------------------------------------------

struct Target {
    std::int32_t w, h;
    std::vector<std::uint8_t> px;
    std::vector<std::uint32_t> depth;
    std::vector<std::uint8_t> ws;
};

// One render(); colour cleared to alpha 0 (coverage), depth to 1, outside the timing.
pixlit::Status pixlit_frame(Target& t, const pl::Scene& s, const pl::RenderOptions& o, Timing* tm) {
    const pixlit::ColorView cv = pixlit::make_color_view(t.px.data(), t.w, t.h, t.w * 4, pixlit::PixelFormat::rgba8888);
    const pixlit::DepthView dv = pixlit::make_depth_view(t.depth.data(), t.w, t.h, t.w * 4, pixlit::DepthFormat::d32);
    const std::size_t need = pl::render_workspace_bytes(s, o, t.w, t.h);
    if (t.ws.size() < need) t.ws.resize(need);
    pixlit::clear(cv, pixlit::Rgba8{0, 0, 0, 0});
    pixlit::clear(dv, 1.0f);
    const double c0 = process_cpu_seconds(), t0 = pixlit::now_seconds();
    const pixlit::Status st = pl::render(s, o, cv, &dv, t.ws.data(), t.ws.size());
    const double t1 = pixlit::now_seconds(), c1 = process_cpu_seconds();
    if (tm != nullptr) *tm = Timing{t1 - t0, c1 - c0};
    return st;
}

// ---- comparison -------------------------------------------------------------------------------

struct Err {
    int max_diff = 0;
    double rmse = 0, over1 = 0;
};

bool covered(const std::vector<std::uint8_t>& img, std::size_t i) { return img[4 * i + 3] == 255; }

// Over the pixels that a, b and the reference all drew (alpha 255; the clears leave 0).
Err compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
            const std::vector<std::uint8_t>& ref, std::size_t* common) {
    Err e;
    double sum = 0;
    std::size_t over = 0, n = 0;
    for (std::size_t i = 0; i < ref.size() / 4; ++i) {
        if (!covered(a, i) || !covered(b, i) || !covered(ref, i)) continue;
        ++n;
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const int d = std::abs(static_cast<int>(a[4 * i + c]) - static_cast<int>(ref[4 * i + c]));
            sum += static_cast<double>(d * d);
            worst = d > worst ? d : worst;
        }
        over += worst > 1 ? 1u : 0u;
        e.max_diff = worst > e.max_diff ? worst : e.max_diff;
    }
    if (n > 0) {
        e.rmse = std::sqrt(sum / static_cast<double>(3 * n));
        e.over1 = 100.0 * static_cast<double>(over) / static_cast<double>(n);
    }
    if (common != nullptr) *common = n;
    return e;
}

std::size_t covered_count(const std::vector<std::uint8_t>& img) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < img.size() / 4; ++i) n += covered(img, i) ? 1u : 0u;
    return n;
}

using pixlit::bench::filter_label;

std::string json_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        if (static_cast<unsigned char>(c) >= 0x20) o += c;
    }
    return o;
}

// The exit-status check, in 8-bit steps. A correct set-up is far below (the error columns in
// docs/llvmpipe.md); a flipped, blank or mis-lit image is far above.
constexpr double kMaxSaneRmse = 6.0;
constexpr double kMinCoveredShare = 0.99;

}  // namespace

int main(int argc, char** argv) {
    bool quick = false, json = false;
    std::int32_t w = 1920, h = 1080;
    int threads = 1, rounds_arg = 0;
    bool size_given = false;
    std::string only_scene, filter_arg = "both";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick") quick = true;
        else if (a == "--json") json = true;
        else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
        else if (a == "--rounds" && i + 1 < argc) rounds_arg = std::atoi(argv[++i]);
        else if (a == "--scene" && i + 1 < argc) only_scene = argv[++i];
        else if (a == "--filter" && i + 1 < argc) filter_arg = argv[++i];
        else if (a == "--width" && i + 1 < argc) { w = std::atoi(argv[++i]); size_given = true; }
        else if (a == "--height" && i + 1 < argc) { h = std::atoi(argv[++i]); size_given = true; }
        else {
            std::fprintf(stderr,
                         "usage: pixlit-bench-llvmpipe [--quick] [--json] [--threads N] [--rounds N] "
                         "[--scene quad-dir|quad-spot] [--filter trilinear|nearest|both] [--width W --height H]\n");
            return 2;
        }
    }
    std::vector<pl::TexFilter> filters;
    if (!pixlit::bench::parse_filters(filter_arg, false, &filters)) {
        std::fprintf(stderr, "pixlit-bench-llvmpipe: unknown --filter %s\n", filter_arg.c_str());
        return 2;
    }
    if (quick && !size_given) {
        w = 320;
        h = 180;
    }
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192 || threads < 0 || threads > 64) {
        std::fprintf(stderr, "pixlit-bench-llvmpipe: bad size %dx%d or thread count %d\n", w, h, threads);
        return 2;
    }
    const int rounds = rounds_arg > 0 ? rounds_arg : (quick ? 2 : 5);

    // Before the first context: llvmpipe reads it when it creates its screen.
    const std::string lp_threads = std::to_string(threads);
#ifdef _WIN32
    _putenv_s("LP_NUM_THREADS", lp_threads.c_str());
#else
    setenv("LP_NUM_THREADS", lp_threads.c_str(), 1);
#endif
    Mesa mesa;
    std::string err;
    if (!mesa.init(w, h, &err)) {
        std::fprintf(stderr, "pixlit-bench-llvmpipe: %s\n", err.c_str());
        return 1;
    }
    const int pixlit_threads = threads > 1 ? threads : 1;
#if PIXLIT_HAVE_THREADS
    pixlit::ThreadPool pool(pixlit_threads);
#else
    if (pixlit_threads > 1) {
        std::fprintf(stderr, "pixlit-bench-llvmpipe: this build has no threads (--threads %d)\n", threads);
        return 2;
    }
#endif

    const struct {
        const char* name;
        demo::QuadScene kind;
    } scenes[] = {{"quad-dir", demo::QuadScene::dir}, {"quad-spot", demo::QuadScene::spot}};
    const double pixels = static_cast<double>(w) * static_cast<double>(h);
    Target t{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(pixels) * 4u),
             std::vector<std::uint32_t>(static_cast<std::size_t>(pixels)), {}};
    const pixlit::Isa isa = pixlit::best_isa();

    std::string js = "{\"bench\":\"llvmpipe\",\"width\":" + std::to_string(w) + ",\"height\":" + std::to_string(h) +
                     ",\"renderer\":\"" + json_escape(mesa.renderer()) + "\",\"lp_num_threads\":" + lp_threads +
                     ",\"pixlit_threads\":" + std::to_string(pixlit_threads) + ",\"pixlit_isa\":\"" +
                     pixlit::isa_name(isa) + "\",\"rounds\":" + std::to_string(rounds) + ",\"results\":[";
    if (!json) {
        std::printf("Mesa: %s, LP_NUM_THREADS=%s; pixlit: texel_matrix float_exact, %s, %d thread%s; %dx%d, "
                    "median of %d alternating rounds\n",
                    mesa.renderer().c_str(), lp_threads.c_str(), pixlit::isa_name(isa), pixlit_threads,
                    pixlit_threads > 1 ? "s" : "", w, h, rounds);
        std::printf("%-9s %-9s | %9s %9s | %9s %9s | %6s %6s | %-22s | %-22s\n", "", "", "llvmpipe", "", "pixlit", "",
                    "pixlit/", "llvmpipe", "llvmpipe vs reference", "pixlit vs reference");
        std::printf("%-9s %-9s | %9s %9s | %9s %9s | %6s %6s | %4s %7s %9s | %4s %7s %9s\n", "scene", "filter",
                    "Mpx/s cpu", "wall", "Mpx/s cpu", "wall", "cpu", "wall", "max", "rmse", ">1LSB %", "max", "rmse",
                    ">1LSB %");
    }
    bool first_json = true, sane = true;
    std::string problems;
    for (const auto& sc : scenes) {
        if (!only_scene.empty() && only_scene != sc.name) continue;
        demo::OwnedScene s;
        demo::build_quad_scene(s, sc.kind, w, h);
        // The normal map's box-filtered chain (bench/support/quad_bench.h, as pixlit-bench-perpixel).
        const pixlit::TextureView nm = s.objects[0].normal_map;
        pixlit::bench::NormalMapChain mips;
        if (mips.build(nm) != pixlit::Status::ok) {
            std::fprintf(stderr, "pixlit-bench-llvmpipe: mip chain failed\n");
            return 1;
        }
        for (pl::TexFilter filter : filters) {
            const bool tri = filter == pl::TexFilter::trilinear;
            s.objects[0].normal_map_mips = tri ? &mips.chain : nullptr;
            pl::RenderOptions ref_opt;
            ref_opt.path = pl::Path::reference;
            ref_opt.filter = filter;
            pl::RenderOptions opt = ref_opt;
            opt.path = pl::Path::texel_matrix;
            opt.rung = pl::Rung::float_exact;
            opt.isa = isa;
#if PIXLIT_HAVE_THREADS
            opt.pool = pixlit_threads > 1 ? &pool : nullptr;
#endif
            pixlit::Status st = pixlit_frame(t, s.scene, ref_opt, nullptr);
            if (st == pixlit::Status::ok) {
                const std::vector<std::uint8_t> ref = t.px;
                st = pixlit_frame(t, s.scene, opt, nullptr);   // warm-up (workspace, caches)
                if (st == pixlit::Status::ok) {
                    if (!mesa.setup(s, tri ? &mips.chain : nullptr, &err)) {
                        std::fprintf(stderr, "pixlit-bench-llvmpipe: %s\n", err.c_str());
                        return 1;
                    }
                    const Timing first = mesa.frame();   // JIT-compiles this state's shader variant
                    std::vector<double> lw, lc, pw, pc;
                    for (int r = 0; r < rounds && st == pixlit::Status::ok; ++r) {
                        Timing a, b;
                        if (r % 2 == 0) {
                            a = mesa.frame();
                            st = pixlit_frame(t, s.scene, opt, &b);
                        } else {
                            st = pixlit_frame(t, s.scene, opt, &b);
                            a = mesa.frame();
                        }
                        lw.push_back(a.wall);
                        lc.push_back(a.cpu);
                        pw.push_back(b.wall);
                        pc.push_back(b.cpu);
                    }
                    if (st == pixlit::Status::ok) {
                        std::vector<std::uint8_t> lp;
                        mesa.read(&lp);
                        // What a frame costs llvmpipe without drawing (clear, binning of the
                        // clear, OSMesa's copy to the caller's buffer at glFinish).
                        std::vector<double> cw;
                        for (int r = 0; r < 3; ++r) cw.push_back(mesa.frame(false).wall);
                        std::size_t common = 0;
                        const Err el = compare(lp, t.px, ref, &common);
                        const Err ep = compare(t.px, lp, ref, nullptr);
                        const double lp_cov = static_cast<double>(covered_count(lp)) / pixels;
                        const double px_cov = static_cast<double>(covered_count(t.px)) / pixels;
                        const double l_cpu = pixels / median(lc) / 1e6, l_wall = pixels / median(lw) / 1e6;
                        const double p_cpu = pixels / median(pc) / 1e6, p_wall = pixels / median(pw) / 1e6;
                        char where[96];
                        std::snprintf(where, sizeof where, "%s %s", sc.name, filter_label(filter));
                        const auto check_sane = [&](const char* who, double cov, double rmse) {
                            if (cov >= kMinCoveredShare && rmse <= kMaxSaneRmse) return;
                            sane = false;
                            char m[200];
                            std::snprintf(m, sizeof m, "%s: %s image covers %.1f %% of the pixels, RMSE %.2f\n", where,
                                          who, 100.0 * cov, rmse);
                            problems += m;
                        };
                        check_sane("Mesa's", lp_cov, el.rmse);
                        check_sane("pixlit's", px_cov, ep.rmse);
                        if (!json)
                            std::printf("%-9s %-9s | %9.1f %9.1f | %9.1f %9.1f | %6.2f %6.2f | %4d %7.3f %9.3f | %4d %7.3f "
                                        "%9.3f\n",
                                        sc.name, filter_label(filter), l_cpu, l_wall, p_cpu, p_wall, p_cpu / l_cpu,
                                        p_wall / l_wall, el.max_diff, el.rmse, el.over1, ep.max_diff, ep.rmse, ep.over1);
                        const auto mpx = [&](const std::vector<double>& v, bool lo) {
                            return pixels / (lo ? *std::max_element(v.begin(), v.end()) : *std::min_element(v.begin(), v.end())) / 1e6;
                        };
                        char buf[1400];
                        std::snprintf(
                            buf, sizeof buf,
                            "%s{\"scene\":\"%s\",\"filter\":\"%s\","
                            "\"llvmpipe\":{\"mpix_per_s_cpu\":%.2f,\"mpix_per_s_wall\":%.2f,\"mpix_per_s_cpu_range\":[%.2f,%.2f],"
                            "\"mpix_per_s_wall_range\":[%.2f,%.2f],\"first_frame_ms\":%.2f,\"clear_only_frame_ms\":%.3f,"
                            "\"max_diff\":%d,\"rmse\":%.4f,\"share_over_1lsb\":%.3f,\"covered_share\":%.4f},"
                            "\"pixlit\":{\"mpix_per_s_cpu\":%.2f,\"mpix_per_s_wall\":%.2f,\"mpix_per_s_cpu_range\":[%.2f,%.2f],"
                            "\"mpix_per_s_wall_range\":[%.2f,%.2f],"
                            "\"max_diff\":%d,\"rmse\":%.4f,\"share_over_1lsb\":%.3f,\"covered_share\":%.4f},"
                            "\"ratio_cpu\":%.3f,\"ratio_wall\":%.3f,\"compared_pixels\":%zu}",
                            first_json ? "" : ",", sc.name, filter_label(filter), l_cpu, l_wall, mpx(lc, true),
                            mpx(lc, false), mpx(lw, true), mpx(lw, false), first.wall * 1e3, median(cw) * 1e3,
                            el.max_diff, el.rmse, el.over1, lp_cov, p_cpu, p_wall, mpx(pc, true), mpx(pc, false),
                            mpx(pw, true), mpx(pw, false), ep.max_diff, ep.rmse, ep.over1, px_cov, p_cpu / l_cpu,
                            p_wall / l_wall, common);
                        js += buf;
                        first_json = false;
                        if (!json)
                            std::printf("%-9s %-9s   llvmpipe first frame (JIT) %.1f ms, clear-only frame %.2f ms\n", "",
                                        "", first.wall * 1e3, median(cw) * 1e3);
                    }
                }
            }
            if (st != pixlit::Status::ok) {
                // A build without this scene's variants (PIXLIT_VARIANTS): nothing to compare.
                if (!json)
                    std::printf("%-9s %-9s skipped: pixlit %s (PIXLIT_VARIANTS)\n", sc.name, filter_label(filter),
                                pixlit::status_name(st));
                char buf[200];
                std::snprintf(buf, sizeof buf, "%s{\"scene\":\"%s\",\"filter\":\"%s\",\"skipped\":\"%s\"}",
                              first_json ? "" : ",", sc.name, filter_label(filter), pixlit::status_name(st));
                js += buf;
                first_json = false;
            }
        }
    }
    js += std::string("],\"sane\":") + (sane ? "true" : "false") + "}";
    if (json) std::printf("%s\n", js.c_str());
    if (!sane) {
        std::fprintf(stderr, "pixlit-bench-llvmpipe: implausible images:\n%s", problems.c_str());
        return 1;
    }
    return 0;
}
