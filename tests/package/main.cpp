// An application's view of pixlit: its own frame buffer with guard bytes around it, a frame
// rendered into it through the public API, and pixel checks. Exit status 0 = every check held.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <pixlit/config.h>
#include <pixlit/core/color.h>
#include <pixlit/core/status.h>
#include <pixlit/core/view.h>
#include <pixlit/platform/cpu.h>
#include <pixlit/raster/raster.h>
#include <pixlit/raster/shaders.h>

namespace {

constexpr std::int32_t kWidth = 64;
constexpr std::int32_t kHeight = 48;
constexpr std::int32_t kStride = kWidth * 4 + 16;   // padded rows: pixlit must honour stride
constexpr std::size_t kGuard = 64;
constexpr std::uint8_t kSentinel = 0xA5;

int g_failures = 0;

void check(bool ok, const char* what) {
    if (!ok) {
        std::printf("FAIL: %s\n", what);
        ++g_failures;
    }
}

}  // namespace

int main() {
    static std::array<std::uint8_t, kGuard + static_cast<std::size_t>(kStride * kHeight) + kGuard> memory;
    memory.fill(kSentinel);
    std::uint8_t* frame = memory.data() + kGuard;

    const pixlit::ColorView view =
        pixlit::make_color_view(frame, kWidth, kHeight, kStride, pixlit::PixelFormat::rgba8888);
    check(pixlit::validate(view) == pixlit::Status::ok, "validate(view)");

    // The frame: a background, then a depth-tested triangle over the middle drawn by the
    // rasterizer with its flat shader, then a strip cleared through a sub-view (as an MCU
    // application renders a frame in strips).
    const pixlit::Rgba8 background{10, 20, 30, 255};
    const pixlit::Rgba8 strip_colour{200, 100, 50, 255};
    check(pixlit::clear(view, background) == pixlit::Status::ok, "clear(view)");

    std::vector<std::uint16_t> depth_memory(static_cast<std::size_t>(kWidth * kHeight));
    const pixlit::DepthView depth = pixlit::make_depth_view(
        depth_memory.data(), kWidth, kHeight, kWidth * 2, pixlit::DepthFormat::d16);
    check(pixlit::clear(depth, 1.0f) == pixlit::Status::ok, "clear(depth)");

    // Clip space: a triangle from (-0.8, -0.8) to (0.8, -0.8) to (0, 0.8) at z = 0.
    const float positions[] = {-0.8f, -0.8f, 0.0f, 1.0f, 0.8f, -0.8f, 0.0f, 1.0f,
                               0.0f, 0.8f, 0.0f, 1.0f};
    const std::uint16_t indices[] = {0, 1, 2};
    pixlit::raster::DrawCall call;
    call.state.viewport = pixlit::Rect{0, 0, kWidth, kHeight};
    call.vertices.positions = positions;
    call.vertices.vertex_count = 3;
    call.indices.indices = indices;
    call.indices.type = pixlit::raster::IndexType::u16;
    call.indices.count = 3;
    call.color = view;
    call.depth = &depth;
    const std::size_t arena_bytes = pixlit::raster::Rasterizer::arena_bytes_for(kWidth, kHeight, 16, 0, 0);
    std::vector<std::max_align_t> arena(arena_bytes / sizeof(std::max_align_t) + 1);
    pixlit::raster::Rasterizer rasterizer(arena.data(), arena.size() * sizeof(std::max_align_t));
    pixlit::raster::FlatUniforms red;
    red.rgba[0] = 1.0f;
    red.rgba[1] = 0.0f;
    red.rgba[2] = 0.0f;
    red.rgba[3] = 1.0f;
    check(pixlit::raster::draw_flat(rasterizer, call, red) == pixlit::Status::ok, "draw_flat");

    pixlit::ColorView strip;
    check(pixlit::sub_view(view, pixlit::Rect{0, 40, kWidth, 8}, &strip) == pixlit::Status::ok,
          "sub_view");
    check(pixlit::clear(strip, strip_colour) == pixlit::Status::ok, "clear(strip)");

    const pixlit::Rgba8 red8{255, 0, 0, 255};
    pixlit::Rgba8 got;
    check(pixlit::read_pixel(view, 0, 0, &got) == pixlit::Status::ok && got == background,
          "pixel (0, 0) is the background");
    check(pixlit::read_pixel(view, kWidth / 2, kHeight / 2, &got) == pixlit::Status::ok && got == red8,
          "the centre pixel is inside the triangle");
    check(pixlit::read_pixel(view, 2, kHeight / 2, &got) == pixlit::Status::ok && got == background,
          "pixel (2, 24) is left of the triangle");
    check(pixlit::read_pixel(view, 20, 44, &got) == pixlit::Status::ok && got == strip_colour,
          "pixel (20, 44) is the strip colour");
    float z = 0.0f;
    check(pixlit::read_depth(depth, kWidth / 2, kHeight / 2, &z) == pixlit::Status::ok && z > 0.4f &&
              z < 0.6f,
          "depth at the centre is the triangle's window z (0.5)");
    check(pixlit::read_depth(depth, 0, 0, &z) == pixlit::Status::ok && z == 1.0f,
          "depth outside the triangle is untouched");
    // Bytes in memory, independent of pixlit's own read-back: rgba8888 is R, G, B, A.
    const std::uint8_t* p = frame + 44 * kStride + 20 * 4;
    check(p[0] == 200 && p[1] == 100 && p[2] == 50 && p[3] == 255, "rgba8888 byte order");

    // Row padding and the guard bytes around the buffer are untouched.
    bool guards = true;
    for (std::size_t i = 0; i < kGuard; ++i) {
        guards = guards && memory[i] == kSentinel && memory[memory.size() - 1 - i] == kSentinel;
    }
    for (std::int32_t y = 0; y < kHeight; ++y) {
        for (std::int32_t b = kWidth * 4; b < kStride; ++b) guards = guards && frame[y * kStride + b] == kSentinel;
    }
    check(guards, "guard bytes and row padding untouched");

    // Bad input is a status, not a crash.
    check(pixlit::validate(pixlit::make_color_view(nullptr, kWidth, kHeight, kStride,
                                                   pixlit::PixelFormat::rgba8888)) != pixlit::Status::ok,
          "null view rejected");

    std::printf("pixlit %d.%d.%d consumer: triangle drawn with the %s kernel, %s\n", PIXLIT_VERSION_MAJOR,
                PIXLIT_VERSION_MINOR, PIXLIT_VERSION_PATCH, pixlit::isa_name(pixlit::best_isa()),
                g_failures == 0 ? "all checks passed" : "FAILED");
    return g_failures == 0 ? 0 : 1;
}
