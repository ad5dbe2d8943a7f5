#include "pixlit/lighting/variant.h"

#include "kernel_isa.h"
#include "variant_list.h"

namespace pixlit {
namespace lighting {

const char* path_name(Path p) noexcept {
    const unsigned i = static_cast<unsigned>(p);
    return i < static_cast<unsigned>(kPathCount) ? kPathKeyNames[i] : "?";
}

const char* rung_name(Rung r) noexcept {
    const unsigned i = static_cast<unsigned>(r);
    return i < static_cast<unsigned>(kRungCount) ? kRungKeyNames[i] : "?";
}

namespace {

struct Writer {
    char* buf;
    std::size_t size;
    std::size_t len = 0;
    void put(const char* s) {
        for (; *s; ++s, ++len)
            if (len + 1 < size) buf[len] = *s;
    }
    void finish() {
        if (size > 0) buf[len < size ? len : size - 1] = '\0';
    }
};

}  // namespace

std::size_t format_variant_key(const VariantKey& k, char* buf, std::size_t size) noexcept {
    Writer w{buf, buf == nullptr ? 0 : size};
    w.put(path_name(k.path));
    w.put("/");
    w.put(rung_name(k.rung));
    w.put("/L");
    const char digit[2] = {static_cast<char>('0' + (k.light_count & 7)), '\0'};
    w.put(digit);
    w.put("[");
    for (int i = 0; i < k.light_count; ++i) {
        if (i) w.put(",");
        w.put(((k.positional_mask >> i) & 1) ? "p" : "d");
    }
    w.put("]/");
    bool first = true;
    for (int b = 0; b < kFeatureCount; ++b)
        if (k.features & (1u << b)) {
            if (!first) w.put("+");
            w.put(kFeatureKeyNames[b]);
            first = false;
        }
    if (first) w.put("-");
    w.finish();
    return w.len;
}

std::size_t compiled_variant_count() noexcept { return detail::kCompiledVariantCount; }

VariantKey compiled_variant(std::size_t i) noexcept {
    return i < detail::kCompiledVariantCount ? decode(detail::kCompiledSet.codes[i]) : VariantKey{};
}

bool variant_compiled(const VariantKey& k) noexcept {
    const VariantCode c = encode(canonical(k));
    for (std::size_t i = 0; i < detail::kCompiledVariantCount; ++i)
        if (detail::kCompiledSet.codes[i] == c) return true;
    return false;
}

}  // namespace lighting
}  // namespace pixlit
