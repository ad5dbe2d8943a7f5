// Status codes returned by every pixlit entry point that can fail. pixlit never throws and
// never aborts on bad input: it returns one of these before touching any caller buffer.
#ifndef PIXLIT_CORE_STATUS_H
#define PIXLIT_CORE_STATUS_H

#include <cstdint>

namespace pixlit {

enum class Status : std::uint8_t {
    ok = 0,
    null_pointer,          // a required pointer (buffer, array, output) is null
    invalid_size,          // width/height/count zero, negative or above a stated limit
    invalid_stride,        // stride smaller than a row, or not a multiple of the element size
    misaligned,            // a buffer that needs alignment does not have it
    buffer_too_small,      // the caller's buffer cannot hold what was asked for
    format_mismatch,       // views or textures whose formats do not fit together
    unsupported_format,    // a pixel/depth/texture format this operation does not handle
    index_out_of_range,    // a mesh index beyond the vertex count
    too_many_varyings,     // more varyings than the raster's compile-time maximum
    too_many_lights,       // more lights than the lighting compile-time maximum
    invalid_value,         // a parameter outside its valid range (GL's INVALID_VALUE)
    non_finite,            // NaN or Inf where a finite value is required
    variant_not_compiled,  // the draw needs a kernel variant this build does not contain
    decode_error,          // a malformed, truncated or unsupported image/file
    io_error,              // a host file could not be opened, read or written
    not_available,         // a feature compiled out of this build (threads, host I/O, ISA)
};

// A stable, human-readable name for logs and test output ("ok", "null_pointer", ...).
const char* status_name(Status s) noexcept;

constexpr bool is_ok(Status s) noexcept { return s == Status::ok; }

}  // namespace pixlit

#endif
