// Shared by the golden scenes: the (ISA, thread count) configurations every scene is rendered
// at, and the fixed setup matrices. Setup uses no transcendental function (no glm::perspective,
// glm::rotate): tanf/sinf/cosf differ in the last bit between glibc and newlib, and a golden
// must not depend on the C library of the target.
#ifndef PIXLIT_TESTS_GOLDEN_UTIL_H
#define PIXLIT_TESTS_GOLDEN_UTIL_H

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "pixlit/config.h"
#include "pixlit/platform/cpu.h"

namespace pixlit::golden {

struct RunConfig {
    Isa isa = Isa::scalar;
    int threads = 1;
};

// Every ISA this machine runs (scalar always, first), each at 1 thread and, where the build has
// threads, at 2. The first entry (scalar, 1 thread) is the host reference configuration.
inline std::vector<RunConfig> run_configs() {
    std::vector<RunConfig> out;
    const Isa isas[] = {Isa::scalar, Isa::sse2, Isa::avx2, Isa::avx512, Isa::neon};
    for (Isa isa : isas) {
        if (!isa_supported(isa)) continue;
        out.push_back({isa, 1});
#if PIXLIT_HAVE_THREADS
        out.push_back({isa, 2});
#endif
    }
    return out;
}

inline std::string config_name(const RunConfig& c) {
    return std::string(isa_name(c.isa)) + "/" + std::to_string(c.threads) + "t";
}

// Symmetric perspective frustum of vertical half-angle atan(tan_half): glm::perspective
// without the tangent (tan_half is a literal).
inline glm::mat4 frustum_projection(float tan_half, float aspect, float z_near, float z_far) {
    const float top = z_near * tan_half;
    const float right = top * aspect;
    return glm::frustum(-right, right, -top, top, z_near, z_far);
}

// Rotation by the angle whose cosine and sine are c and s (literals, c^2 + s^2 = 1 to float
// precision) about the x, y or z axis.
inline glm::mat4 rotation_x(float c, float s) {
    glm::mat4 m(1.0f);
    m[1][1] = c, m[1][2] = s, m[2][1] = -s, m[2][2] = c;
    return m;
}
inline glm::mat4 rotation_y(float c, float s) {
    glm::mat4 m(1.0f);
    m[0][0] = c, m[0][2] = -s, m[2][0] = s, m[2][2] = c;
    return m;
}
inline glm::mat4 rotation_z(float c, float s) {
    glm::mat4 m(1.0f);
    m[0][0] = c, m[0][1] = s, m[1][0] = -s, m[1][1] = c;
    return m;
}

}  // namespace pixlit::golden

#endif
