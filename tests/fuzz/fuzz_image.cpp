// Fuzzes PNG decoding (pixlit/platform/image_io.h): decode_image_memory on the raw bytes,
// and read_png_into (through a temporary file) into a guarded caller buffer whose size and
// stride come from the first bytes. Properties checked:
//   - decode ok  => 1 <= width, height <= kMaxImageDimension and pixels.size() == w * h * 4;
//     decode fail => status decode_error (the only error the memory path documents here)
//   - read_png_into never writes outside the caller's buffer (guard bytes), writes nothing
//     at all unless ok, and agrees with decode_image_memory on ok and on the image size.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

#include "fuzz_input.h"
#include "pixlit/platform/image_io.h"

namespace {

using pixlit::Status;
using pixlit::fuzz::fail;

const std::string& temp_path() {
    static const std::string path =
        "/tmp/pixlit-fuzz-image-" + std::to_string(static_cast<long>(getpid())) + ".png";
    return path;
}


}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Header: 1 mode byte, 2 bytes buffer pixels, 2 bytes stride; the rest is the file.
    pixlit::fuzz::Input in(data, size);
    const std::uint8_t mode = in.u8();
    const std::int32_t buf_pixels = in.range(0, 256 * 256);
    const std::int32_t stride_sel = in.range(-8, 1100);
    const std::uint8_t* png = in.rest();
    const std::size_t png_size = in.remaining();

    pixlit::ImageRgba8 img;
    img.width = -7;
    const Status s = pixlit::decode_image_memory(png_size ? png : nullptr, png_size, img);
    if (s == Status::ok) {
        if (img.width < 1 || img.height < 1 || img.width > pixlit::kMaxImageDimension ||
            img.height > pixlit::kMaxImageDimension)
            fail("decode ok with an out-of-range size");
        if (img.pixels.size() != static_cast<std::size_t>(img.width) *
                                     static_cast<std::size_t>(img.height) * 4u)
            fail("decode ok but pixels.size() != w * h * 4");
    } else if (s != Status::decode_error && s != Status::null_pointer) {
        fail("decode failed with an undocumented status", pixlit::status_name(s));
    }
    if (png_size == 0 && s == Status::ok) fail("empty input decoded ok");

    // The file path is slower (a write per input): only for inputs that ask for it.
    if ((mode & 3u) != 0) return 0;
    {
        std::FILE* f = std::fopen(temp_path().c_str(), "wb");
        if (!f) return 0;
        if (png_size) std::fwrite(png, 1, png_size, f);
        std::fclose(f);
    }
    constexpr std::size_t kGuard = 64;
    const std::size_t dst_bytes = static_cast<std::size_t>(buf_pixels) * 4u + (mode >> 2u);
    std::vector<std::uint8_t> storage(dst_bytes + 2 * kGuard);
    for (std::size_t i = 0; i < storage.size(); ++i)
        storage[i] = static_cast<std::uint8_t>(0xA5u ^ (i * 151u));
    std::uint8_t* dst = storage.data() + kGuard;
    int w = -1, h = -1;
    const std::int32_t stride = stride_sel;
    const Status r = pixlit::read_png_into(temp_path().c_str(), dst, dst_bytes, stride, &w, &h);
    bool pixels_changed = false;
    for (std::size_t i = 0; i < storage.size(); ++i) {
        const bool inside = i >= kGuard && i < kGuard + dst_bytes;
        const bool same = storage[i] == static_cast<std::uint8_t>(0xA5u ^ (i * 151u));
        if (!inside && !same) fail("read_png_into wrote outside the caller's buffer");
        if (inside && !same) pixels_changed = true;
    }
    if (r != Status::ok && pixels_changed)
        fail("read_png_into wrote into the buffer but failed", pixlit::status_name(r));
    if (r == Status::ok) {
        if (s != Status::ok) fail("read_png_into ok on bytes that decode_image_memory rejects");
        if (w != img.width || h != img.height) fail("read_png_into and decode disagree on size");
        if (stride < 4 * w) fail("read_png_into ok with stride < 4 * width");
        if (static_cast<std::size_t>(h - 1) * static_cast<std::size_t>(stride) +
                4u * static_cast<std::size_t>(w) > dst_bytes)
            fail("read_png_into ok but the image does not fit the buffer");
        for (int y = 0; y < h; ++y)
            if (std::memcmp(dst + static_cast<std::size_t>(y) * static_cast<std::size_t>(stride),
                            img.pixels.data() + static_cast<std::size_t>(y) * 4u *
                                                    static_cast<std::size_t>(w),
                            4u * static_cast<std::size_t>(w)) != 0)
                fail("read_png_into pixels differ from decode_image_memory");
    } else if (s == Status::ok && r == Status::decode_error) {
        fail("read_png_into decode_error on bytes that decode_image_memory accepts");
    }
    return 0;
}
