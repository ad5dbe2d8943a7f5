// The per-pixel paths and the precision ladder (docs/per-pixel.md has the trade-off table).
#ifndef PIXLIT_LIGHTING_RUNGS_H
#define PIXLIT_LIGHTING_RUNGS_H

#include <cstdint>

namespace pixlit {
namespace lighting {

enum class Path : std::uint8_t {
    per_vertex,      // Gouraud: the GL equation per vertex (gl_lighting.h), colours interpolated
    surface_local,   // GeForce2: L and V per vertex in the tangent frame, N from the map
    texel_matrix,    // GeForce3: eye-space T, B, N interpolated, N moved to eye space per pixel
    reference,       // double precision, exact transforms, normalisation and pow, per pixel
};
inline constexpr int kPathCount = 4;

// How interpolated vectors are renormalised and in which arithmetic the equation runs.
enum class Rung : std::uint8_t {
    float_exact,          // float, 1/sqrt(x) exact (rsqrt.h)
    float_fast,           // float, bit-trick rsqrt + 1 Newton step, rel. error 1.75e-3
    cube_map,             // float equation, L and H through the normalization cube map
    combiner_newton,      // register-combiner program, L and H by the combiner Newton step
    register_combiners,   // register-combiner program, L and H through the cube map (GeForce2)
    none,                 // float, interpolated vectors used as they come
};
inline constexpr int kRungCount = 6;

constexpr bool is_integer_rung(Rung r) noexcept {
    return r == Rung::combiner_newton || r == Rung::register_combiners;
}
constexpr bool uses_cube_map(Rung r) noexcept {
    return r == Rung::cube_map || r == Rung::register_combiners;
}

const char* path_name(Path p) noexcept;   // "per_vertex", "surface_local", ...
const char* rung_name(Rung r) noexcept;   // "float_exact", ...

}  // namespace lighting
}  // namespace pixlit

#endif
