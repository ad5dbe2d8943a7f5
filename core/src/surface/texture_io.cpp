#include "pixlit/core/texture_io.h"

#include "pixlit/platform/image_io.h"

namespace pixlit {
namespace {

Status convert(const ImageRgba8& img, TextureFormat format, LoadedTexture* out) {
    if (bytes_per_texel(format) == 0) return Status::unsupported_format;
    if (img.width <= 0 || img.height <= 0 || img.width > kMaxTextureDimension ||
        img.height > kMaxTextureDimension) {
        return Status::invalid_size;
    }
    LoadedTexture t;
    const std::size_t bytes = texture_bytes(img.width, img.height, format);
    t.storage.assign(bytes / 2u + 1u, 0u);
    const MutableTextureView dst =
        make_texture_view(static_cast<void*>(t.storage.data()), img.width, img.height, 0, format);
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p =
                img.pixels.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) +
                                     static_cast<std::size_t>(x)) * 4u;
            store_texel(dst, x, y, Texel8{p[0], p[1], p[2], p[3]});
        }
    }
    t.view = dst.view();
    *out = std::move(t);
    out->view.data = out->storage.data();
    return Status::ok;
}

}  // namespace

Status decode_texture_png(const std::uint8_t* bytes, std::size_t size, TextureFormat format,
                          LoadedTexture* out) {
    if (out == nullptr) return Status::null_pointer;
    ImageRgba8 img;
    const Status st = decode_image_memory(bytes, size, img);
    if (st != Status::ok) return st;
    return convert(img, format, out);
}

Status load_texture_png(const char* path, TextureFormat format, LoadedTexture* out) {
    if (out == nullptr) return Status::null_pointer;
    ImageRgba8 img;
    const Status st = read_png(path, img);
    if (st != Status::ok) return st;
    return convert(img, format, out);
}

}  // namespace pixlit
