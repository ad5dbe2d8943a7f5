#include "pixlit/core/status.h"

namespace pixlit {

const char* status_name(Status s) noexcept {
    switch (s) {
        case Status::ok: return "ok";
        case Status::null_pointer: return "null_pointer";
        case Status::invalid_size: return "invalid_size";
        case Status::invalid_stride: return "invalid_stride";
        case Status::misaligned: return "misaligned";
        case Status::buffer_too_small: return "buffer_too_small";
        case Status::format_mismatch: return "format_mismatch";
        case Status::unsupported_format: return "unsupported_format";
        case Status::index_out_of_range: return "index_out_of_range";
        case Status::too_many_varyings: return "too_many_varyings";
        case Status::too_many_lights: return "too_many_lights";
        case Status::invalid_value: return "invalid_value";
        case Status::non_finite: return "non_finite";
        case Status::variant_not_compiled: return "variant_not_compiled";
        case Status::decode_error: return "decode_error";
        case Status::io_error: return "io_error";
        case Status::not_available: return "not_available";
    }
    return "unknown_status";
}

}  // namespace pixlit
