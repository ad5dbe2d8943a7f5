// Host-only PNG reading and writing (target pixlit::platform_io, built when PIXLIT_HOST_IO is
// ON; never part of a bare-metal build). Backed by stb_image / stb_image_write, restricted to
// PNG. This part may allocate (std::vector) and touch files; the library proper does neither.
//
// Pixels are RGBA8: 4 bytes per pixel in r, g, b, a order, rows top to bottom, `stride`
// bytes apart (stride >= 4 * width). Returned buffers have tight rows (stride 4 * width).
// Decoding converts grey, grey+alpha, RGB, palette and 16-bit PNGs to RGBA8 (16-bit
// channels keep their high byte, missing alpha becomes 255).
//
// Errors: null_pointer (null path, pixels, buffer or size output), invalid_size (writing:
// width or height <= 0 or > kMaxImageDimension), invalid_stride (writing: stride < 4 * width;
// read_png_into: stride <= 0), buffer_too_small (read_png_into: the image does not fit the
// caller's buffer or stride; width/height still tell its size), decode_error (not a PNG,
// malformed, truncated, empty, or wider/taller than kMaxImageDimension), io_error (the file
// cannot be opened, read or written; also stb failing to allocate while encoding). Nothing is
// written to the caller's buffer or output unless the result is ok.
#ifndef PIXLIT_PLATFORM_IMAGE_IO_H
#define PIXLIT_PLATFORM_IMAGE_IO_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pixlit/core/status.h"

namespace pixlit {

// Largest width or height read or written. 16384^2 RGBA8 is 1 GiB, which bounds what a
// hostile file can make the decoder allocate.
inline constexpr int kMaxImageDimension = 16384;

// An owned RGBA8 image with tight rows.
struct ImageRgba8 {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4 bytes
};

// Encode to PNG bytes in memory (no filesystem needed).
Status encode_png(const std::uint8_t* rgba, int width, int height, int stride,
                  std::vector<std::uint8_t>& png_out);

// Write a PNG file (overwrites). A partially written file is removed on failure.
Status write_png(const char* path, const std::uint8_t* rgba, int width, int height, int stride);

// Decode PNG bytes from memory.
Status decode_image_memory(const std::uint8_t* bytes, std::size_t size, ImageRgba8& out);

// Read a PNG file into a returned buffer.
Status read_png(const char* path, ImageRgba8& out);

// Read a PNG file into the caller's buffer of dst_bytes bytes with rows stride bytes apart.
// width and height receive the image size whenever the header could be read (also on
// buffer_too_small); the image occupies (height - 1) * stride + 4 * width bytes.
Status read_png_into(const char* path, std::uint8_t* dst, std::size_t dst_bytes, int stride,
                     int* width, int* height);

}  // namespace pixlit

#endif
