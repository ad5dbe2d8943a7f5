#include "pixlit/lighting/transform.h"

#include <cmath>

#include "pixlit/core/view.h"

namespace pixlit::gl {

namespace {

bool finite(const glm::mat4& m) noexcept {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace

Status validate(const Transforms& t) noexcept {
    if (!finite(t.modelview) || !finite(t.projection)) return Status::non_finite;
    if (!std::isfinite(t.viewport.depth_near) || !std::isfinite(t.viewport.depth_far)) return Status::non_finite;
    if (t.viewport.width <= 0 || t.viewport.height <= 0 || t.viewport.width > kMaxViewDimension ||
        t.viewport.height > kMaxViewDimension)
        return Status::invalid_size;
    if (t.viewport.depth_near < 0.0f || t.viewport.depth_near > 1.0f || t.viewport.depth_far < 0.0f ||
        t.viewport.depth_far > 1.0f)
        return Status::invalid_value;
    const glm::dmat3 m3{glm::dmat4(t.modelview)};
    double mx = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) mx = std::fmax(mx, std::fabs(m3[c][r]));
    if (!(std::fabs(glm::determinant(m3)) > 1e-12 * mx * mx * mx)) return Status::invalid_value;
    return Status::ok;
}

}  // namespace pixlit::gl
