// Host-only texture loading (target pixlit::texture_io, built only when pixlit::platform_io
// exists, i.e. PIXLIT_HOST_IO is ON). PNG bytes or files are decoded by platform_io
// (stb_image) to RGBA8 and converted to the requested TextureFormat: rgb8 drops alpha, l8 and
// rg8 keep red (and green), rgb565 rounds to nearest. This part allocates (std::vector) and
// touches files; the library proper does neither.
// Errors: those of platform_io (decode_error for malformed or truncated data, io_error for
// unreadable files, null_pointer), invalid_size (larger than kMaxTextureDimension),
// unsupported_format. *out is untouched unless the result is ok.
#ifndef PIXLIT_CORE_TEXTURE_IO_H
#define PIXLIT_CORE_TEXTURE_IO_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pixlit/core/status.h"
#include "pixlit/core/texture.h"

namespace pixlit {

struct LoadedTexture {
    std::vector<std::uint16_t> storage;   // 2-byte aligned, so rgb565 views are valid
    TextureView view;                     // tightly packed over storage
};

Status decode_texture_png(const std::uint8_t* bytes, std::size_t size, TextureFormat format,
                          LoadedTexture* out);
Status load_texture_png(const char* path, TextureFormat format, LoadedTexture* out);

}  // namespace pixlit

#endif
