#include "golden.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "image_compare.h"

namespace pixlit::test {

namespace {

constexpr std::array<std::uint32_t, 256> make_crc_table() noexcept {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[i] = c;
    }
    return t;
}

struct Registry {
    struct Entry {
        const Golden* table;
        std::size_t count;
    };
    Entry entries[64];
    std::size_t n = 0;
};

Registry& registry() noexcept {
    static Registry r;
    return r;
}

// Names printed in regenerate mode (the table lines already on stdout). Fixed capacity: past
// it, lines print again, which is harmless.
enum class Printed { first, again, conflict };
Printed note_printed(const char* name, std::uint32_t crc) noexcept {
    struct Seen {
        const char* name;
        std::uint32_t crc;
    };
    static Seen seen[512];
    static std::size_t n = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (std::strcmp(seen[i].name, name) == 0) return seen[i].crc == crc ? Printed::again : Printed::conflict;
    if (n < sizeof seen / sizeof seen[0]) {
        // The name must outlive the run: keep a copy in a fixed pool.
        static char pool[512 * 64];
        static std::size_t used = 0;
        const std::size_t len = std::strlen(name) + 1;
        if (used + len > sizeof pool) return Printed::first;
        std::memcpy(pool + used, name, len);
        seen[n++] = {pool + used, crc};
        used += len;
    }
    return Printed::first;
}

// CRC of one row, each element of elem bytes fed little-endian.
std::uint32_t crc_row(const std::uint8_t* p, std::int32_t width, int elem, int elems_per_px,
                      std::uint32_t crc) noexcept {
    const std::int32_t n = width * elems_per_px;
    if (elem == 1) return crc32(p, static_cast<std::size_t>(n), crc);
    for (std::int32_t i = 0; i < n; ++i, p += elem) {
        std::uint8_t le[4];
        if (elem == 2) {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            le[0] = static_cast<std::uint8_t>(v), le[1] = static_cast<std::uint8_t>(v >> 8);
        } else {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            for (int k = 0; k < 4; ++k) le[k] = static_cast<std::uint8_t>(v >> (8 * k));
        }
        crc = crc32(le, static_cast<std::size_t>(elem), crc);
    }
    return crc;
}

bool report(const char* name, std::uint32_t actual, bool* matched) {
    std::uint32_t expected = 0;
    const bool found = find_golden(name, &expected);
    if (regenerate_goldens()) {
        // A scene checked at several ISAs / thread counts prints its line once; a second,
        // different value for the same name means the configurations disagree on the host.
        const Printed p = note_printed(name, actual);
        if (p == Printed::conflict) {
            std::printf("golden '%s': regenerated with two different values (second 0x%08X): the "
                        "configurations of this run disagree\n",
                        name, static_cast<unsigned>(actual));
            *matched = false;
            return false;
        }
        if (p == Printed::first) std::printf("    {\"%s\", 0x%08Xu},\n", name, static_cast<unsigned>(actual));
        *matched = true;
        return true;
    }
    *matched = found && expected == actual;
    if (!found) {
        std::printf("golden '%s': not in any table; actual 0x%08X. Run with "
                    "PIXLIT_REGENERATE_GOLDENS=1 and paste the printed line.\n",
                    name, static_cast<unsigned>(actual));
    } else if (!*matched) {
        std::printf("golden '%s': expected 0x%08X, actual 0x%08X. If the change is intended, "
                    "run with PIXLIT_REGENERATE_GOLDENS=1 and paste the printed line.\n",
                    name, static_cast<unsigned>(expected), static_cast<unsigned>(actual));
    }
    return *matched;
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) noexcept {
    static constexpr std::array<std::uint32_t, 256> table = make_crc_table();
    const std::uint8_t* p = static_cast<const std::uint8_t*>(data);
    std::uint32_t c = ~crc;
    for (std::size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
    return ~c;
}

std::uint32_t crc32_of(const ColorView& v) noexcept {
    if (validate(v) != Status::ok) return 0;
    int elem = 1, per_px = 4;
    switch (v.format) {
        case PixelFormat::rgba8888:
        case PixelFormat::bgra8888: elem = 1, per_px = 4; break;
        case PixelFormat::rgb565: elem = 2, per_px = 1; break;
        case PixelFormat::l8: elem = 1, per_px = 1; break;
        case PixelFormat::rgba_f32: elem = 4, per_px = 4; break;
    }
    std::uint32_t crc = 0;
    for (std::int32_t y = 0; y < v.height; ++y) crc = crc_row(v.row(y), v.width, elem, per_px, crc);
    return crc;
}

std::uint32_t crc32_of(const DepthView& v) noexcept {
    if (validate(v) != Status::ok) return 0;
    const int elem = bytes_per_depth(v.format);
    std::uint32_t crc = 0;
    for (std::int32_t y = 0; y < v.height; ++y) crc = crc_row(v.row(y), v.width, elem, 1, crc);
    return crc;
}

GoldenTable::GoldenTable(const Golden* table, std::size_t count) noexcept {
    Registry& r = registry();
    if (r.n < sizeof r.entries / sizeof r.entries[0]) r.entries[r.n++] = {table, count};
}

bool regenerate_goldens() noexcept {
    const char* e = std::getenv("PIXLIT_REGENERATE_GOLDENS");
    return e != nullptr && std::strcmp(e, "1") == 0;
}

bool find_golden(const char* name, std::uint32_t* crc) noexcept {
    if (name == nullptr) return false;
    const Registry& r = registry();
    for (std::size_t i = 0; i < r.n; ++i) {
        for (std::size_t k = 0; k < r.entries[i].count; ++k) {
            if (std::strcmp(r.entries[i].table[k].name, name) == 0) {
                if (crc != nullptr) *crc = r.entries[i].table[k].crc;
                return true;
            }
        }
    }
    return false;
}

bool check_golden(const char* name, std::uint32_t actual_crc) {
    bool matched = false;
    return report(name, actual_crc, &matched);
}

bool check_golden(const char* name, const ColorView& v) {
    bool matched = false;
    const bool ok = report(name, crc32_of(v), &matched);
    if (!matched) write_image(name, "actual", v);
    return ok;
}

bool check_golden(const char* name, const DepthView& v) {
    bool matched = false;
    return report(name, crc32_of(v), &matched);
}

}  // namespace pixlit::test
