// footprint-requires: pixlit/raster/raster.h pixlit/raster/shaders.h
// footprint-links: raster
// A 320x240 RGB565 frame with a 16-bit depth buffer, rendered as 15 strips of 16 rows into one
// colour strip and one depth strip (reused) with the raster's flat shader (scalar kernel): the
// strip RAM figure. Exit status 0 when the frame's centre pixel checks out.
#include <cstddef>
#include <cstdint>

#include "pixlit/core/color.h"
#include "pixlit/raster/raster.h"
#include "pixlit/raster/shaders.h"

#include "footprint_probe.h"

namespace {
constexpr std::int32_t kWidth = 320;
constexpr std::int32_t kHeight = 240;
constexpr std::int32_t kStripRows = 16;
constexpr std::int32_t kTrianglesPerFlush = 16;
alignas(8) std::uint16_t g_color[kWidth * kStripRows];
alignas(8) std::uint16_t g_depth[kWidth * kStripRows];
std::uint16_t g_centre = 0;   // the frame's centre pixel, kept from its strip
// Sized by arena_bytes_for() at run time; this bound is checked below.
constexpr std::size_t kArenaBytes = 4 * 1024;
alignas(16) unsigned char g_arena[kArenaBytes];
}  // namespace

int main() {
    namespace pr = pixlit::raster;
    if (pr::Rasterizer::arena_bytes_for(kWidth, kStripRows, kTrianglesPerFlush, 0, 0) > kArenaBytes) return 3;
    static const float positions[] = {-0.9f, -0.9f, 0.2f, 1.0f, 0.9f, -0.9f, 0.2f, 1.0f,
                                      0.0f, 0.9f, 0.2f, 1.0f};
    static const std::uint16_t indices[] = {0, 1, 2};
    pr::Rasterizer rasterizer(g_arena, kArenaBytes);
    footprint::paint_stack();
    const pr::FlatUniforms white;
    for (std::int32_t y0 = 0; y0 < kHeight; y0 += kStripRows) {
        pixlit::ColorView color = pixlit::make_color_view(g_color, kWidth, kStripRows, kWidth * 2,
                                                          pixlit::PixelFormat::rgb565);
        pixlit::DepthView depth = pixlit::make_depth_view(g_depth, kWidth, kStripRows, kWidth * 2,
                                                          pixlit::DepthFormat::d16);
        color.origin_y = y0;
        depth.origin_y = y0;
        if (pixlit::clear(color, pixlit::Rgba8{0, 0, 0, 255}) != pixlit::Status::ok) return 2;
        if (pixlit::clear(depth, 1.0f) != pixlit::Status::ok) return 2;
        pr::DrawCall call;
        call.state.viewport = pixlit::Rect{0, 0, kWidth, kHeight};
        call.vertices.positions = positions;
        call.vertices.vertex_count = 3;
        call.indices.indices = indices;
        call.indices.type = pr::IndexType::u16;
        call.indices.count = 3;
        call.color = color;
        call.depth = &depth;
        if (pr::draw_flat(rasterizer, call, white, pixlit::Isa::scalar) != pixlit::Status::ok) return 2;
        if (y0 <= 120 && 120 < y0 + kStripRows) g_centre = g_color[(120 - y0) * kWidth + 160];
    }
    footprint::report("stack_bytes", footprint::stack_used());
    footprint::report("arena_bytes_needed",
                      pr::Rasterizer::arena_bytes_for(kWidth, kStripRows, kTrianglesPerFlush, 0, 0));
    footprint::report("rasterizer_bytes", sizeof(pr::Rasterizer));
    return g_centre == 0xFFFFu ? 0 : 1;
}
