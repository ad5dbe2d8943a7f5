#include "pixlit/lighting/cube_map.h"

#include <cmath>

namespace pixlit {
namespace lighting {
namespace cube {

void face_direction(Face f, float s, float t, float out[3]) noexcept {
    const float sc = 2.0f * s - 1.0f;
    const float tc = 2.0f * t - 1.0f;
    switch (f) {
        case Face::pos_x: out[0] = 1.0f; out[1] = -tc; out[2] = -sc; break;
        case Face::neg_x: out[0] = -1.0f; out[1] = -tc; out[2] = sc; break;
        case Face::pos_y: out[0] = sc; out[1] = 1.0f; out[2] = tc; break;
        case Face::neg_y: out[0] = sc; out[1] = -1.0f; out[2] = -tc; break;
        case Face::pos_z: out[0] = sc; out[1] = -tc; out[2] = 1.0f; break;
        case Face::neg_z: out[0] = -sc; out[1] = -tc; out[2] = -1.0f; break;
    }
}

Status generate_normalization_cube_map(std::uint8_t* out, std::size_t out_bytes,
                                       std::int32_t face_size, CubeMapView* view) noexcept {
    if (out == nullptr || view == nullptr) return Status::null_pointer;
    if (face_size < kMinFaceSize || face_size > kMaxFaceSize) return Status::invalid_size;
    if (out_bytes < cube_map_bytes(face_size)) return Status::buffer_too_small;
    const float inv_n = 1.0f / static_cast<float>(face_size);
    std::uint8_t* p = out;
    for (int f = 0; f < 6; ++f)
        for (std::int32_t j = 0; j < face_size; ++j)
            for (std::int32_t i = 0; i < face_size; ++i) {
                float d[3];
                face_direction(static_cast<Face>(f), (static_cast<float>(i) + 0.5f) * inv_n,
                               (static_cast<float>(j) + 0.5f) * inv_n, d);
                // Set-up code: double keeps the encoding independent of float rounding.
                const double dx = static_cast<double>(d[0]), dy = static_cast<double>(d[1]),
                             dz = static_cast<double>(d[2]);
                const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
                for (int c = 0; c < 3; ++c) {
                    const double b = std::floor(127.5 + 127.5 * (static_cast<double>(d[c]) / len) + 0.5);
                    *p++ = static_cast<std::uint8_t>(b < 0.0 ? 0.0 : (b > 255.0 ? 255.0 : b));
                }
            }
    view->texels = out;
    view->face_size = face_size;
    return Status::ok;
}

}  // namespace cube
}  // namespace lighting
}  // namespace pixlit
