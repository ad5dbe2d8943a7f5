// The one translation unit that holds stb_image and stb_image_write (PNG only, memory only:
// files are read and written here with stdio, so stb never opens anything itself).
#include "pixlit/platform/image_io.h"

#include <climits>
#include <cstdio>
#include <cstring>

#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#define STBI_MAX_DIMENSIONS 16384
#define STBI_FAILURE_USERMSG
#define STB_IMAGE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_STATIC

// Third-party code: its warnings are not ours to fix, and are silenced here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wsign-compare"
#if defined(__clang__)
#pragma GCC diagnostic ignored "-Wunknown-warning-option"
#endif
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

static_assert(STBI_MAX_DIMENSIONS == pixlit::kMaxImageDimension, "stb's limit is the documented one");

namespace pixlit {

namespace {

// Files above this are not PNGs we would decode (the largest image is 1 GiB of pixels).
constexpr std::size_t kMaxFileBytes = std::size_t(1) << 30;

Status check_pixels(const std::uint8_t* rgba, int width, int height, int stride) {
    if (rgba == nullptr) return Status::null_pointer;
    if (width <= 0 || height <= 0 || width > kMaxImageDimension || height > kMaxImageDimension)
        return Status::invalid_size;
    if (stride < 4 * width) return Status::invalid_stride;
    return Status::ok;
}

void append_bytes(void* ctx, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(ctx);
    const auto* p = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), p, p + size);
}

Status read_file(const char* path, std::vector<std::uint8_t>& bytes) {
    if (path == nullptr) return Status::null_pointer;
    std::FILE* f = std::fopen(path, "rb");
    if (f == nullptr) return Status::io_error;
    bytes.clear();
    std::uint8_t chunk[65536];
    Status s = Status::ok;
    for (;;) {
        const std::size_t got = std::fread(chunk, 1, sizeof chunk, f);
        bytes.insert(bytes.end(), chunk, chunk + got);
        if (bytes.size() > kMaxFileBytes) {
            s = Status::decode_error;
            break;
        }
        if (got < sizeof chunk) {
            if (std::ferror(f)) s = Status::io_error;
            break;
        }
    }
    std::fclose(f);
    return s;
}

}  // namespace

Status encode_png(const std::uint8_t* rgba, int width, int height, int stride,
                  std::vector<std::uint8_t>& png_out) {
    const Status s = check_pixels(rgba, width, height, stride);
    if (s != Status::ok) return s;
    std::vector<std::uint8_t> png;
    // stb reads `height` rows of 4 * width bytes, `stride` apart; it never writes to rgba.
    if (stbi_write_png_to_func(&append_bytes, &png, width, height, 4, rgba, stride) == 0 || png.empty())
        return Status::io_error;  // stb could not allocate its buffers
    png_out.swap(png);
    return Status::ok;
}

Status write_png(const char* path, const std::uint8_t* rgba, int width, int height, int stride) {
    if (path == nullptr) return Status::null_pointer;
    std::vector<std::uint8_t> png;
    const Status s = encode_png(rgba, width, height, stride, png);
    if (s != Status::ok) return s;
    std::FILE* f = std::fopen(path, "wb");
    if (f == nullptr) return Status::io_error;
    const bool written = std::fwrite(png.data(), 1, png.size(), f) == png.size();
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        std::remove(path);
        return Status::io_error;
    }
    return Status::ok;
}

namespace {

// stb_image trusts a PNG chunk's length field and grows its IDAT buffer to it before reading,
// so a 172-byte file can make it allocate 1.4 GB. Every chunk must fit in the bytes that are
// actually there (length + type + data + CRC); a file that ends early is left to stb, which
// reports it as truncated.
bool png_chunks_fit(const std::uint8_t* bytes, std::size_t size) noexcept {
    static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (size < 8 || std::memcmp(bytes, kSignature, 8) != 0) return true;  // not PNG: stb refuses it
    std::size_t pos = 8;
    while (size - pos >= 8) {
        const std::uint32_t length = (std::uint32_t{bytes[pos]} << 24) |
                                     (std::uint32_t{bytes[pos + 1]} << 16) |
                                     (std::uint32_t{bytes[pos + 2]} << 8) | bytes[pos + 3];
        const std::size_t remaining = size - pos - 8;
        if (length > 0x7FFFFFFFu || length > remaining) return false;
        const bool iend = std::memcmp(bytes + pos + 4, "IEND", 4) == 0;
        pos += 8u + length;
        if (iend || size - pos < 4) break;
        pos += 4;  // CRC
    }
    return true;
}

}  // namespace

Status decode_image_memory(const std::uint8_t* bytes, std::size_t size, ImageRgba8& out) {
    if (bytes == nullptr) return Status::null_pointer;
    if (size == 0 || size > static_cast<std::size_t>(INT_MAX)) return Status::decode_error;
    if (!png_chunks_fit(bytes, size)) return Status::decode_error;
    const int len = static_cast<int>(size);
    int w = 0, h = 0, channels = 0;
    // The header first, so that an absurd size is refused before anything is allocated.
    if (stbi_info_from_memory(bytes, len, &w, &h, &channels) == 0) return Status::decode_error;
    if (w <= 0 || h <= 0 || w > kMaxImageDimension || h > kMaxImageDimension) return Status::decode_error;
    stbi_uc* pixels = stbi_load_from_memory(bytes, len, &w, &h, &channels, 4);
    if (pixels == nullptr) return Status::decode_error;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4u;
    out.pixels.assign(pixels, pixels + n);
    out.width = w;
    out.height = h;
    stbi_image_free(pixels);
    return Status::ok;
}

Status read_png(const char* path, ImageRgba8& out) {
    std::vector<std::uint8_t> bytes;
    const Status s = read_file(path, bytes);
    if (s != Status::ok) return s;
    if (bytes.empty()) return Status::decode_error;
    return decode_image_memory(bytes.data(), bytes.size(), out);
}

Status read_png_into(const char* path, std::uint8_t* dst, std::size_t dst_bytes, int stride,
                     int* width, int* height) {
    if (path == nullptr || dst == nullptr || width == nullptr || height == nullptr)
        return Status::null_pointer;
    if (stride <= 0) return Status::invalid_stride;
    ImageRgba8 img;
    const Status s = read_png(path, img);
    if (s != Status::ok) return s;
    *width = img.width;
    *height = img.height;
    const std::size_t row = static_cast<std::size_t>(img.width) * 4u;
    const std::size_t pitch = static_cast<std::size_t>(stride);
    if (pitch < row) return Status::buffer_too_small;
    const std::size_t need = (static_cast<std::size_t>(img.height) - 1u) * pitch + row;
    if (need > dst_bytes) return Status::buffer_too_small;
    for (int y = 0; y < img.height; ++y)
        std::memcpy(dst + static_cast<std::size_t>(y) * pitch, img.pixels.data() + static_cast<std::size_t>(y) * row, row);
    return Status::ok;
}

}  // namespace pixlit
