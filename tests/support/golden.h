// Golden checksums: CRC-32 of rendered pixels, kept in source so they hold on targets without
// a filesystem. A suite declares its table and registers it once:
//
//   const pixlit::test::Golden kRasterGoldens[] = {
//       {"triangle_top_left", 0x1A2B3C4Du},
//   };
//   static const pixlit::test::GoldenTable kTable(kRasterGoldens);
//
// and checks with CHECK(pixlit::test::check_golden("triangle_top_left", view)). With
// PIXLIT_REGENERATE_GOLDENS=1 in the environment every check passes and prints its line,
// ready to paste into the table:   {"triangle_top_left", 0x1A2B3C4Du},
// A name checked several times (one scene at several ISAs or thread counts) prints once; if
// its checks in that run give different values, the check fails and says so.
#ifndef PIXLIT_TESTS_GOLDEN_H
#define PIXLIT_TESTS_GOLDEN_H

#include <cstddef>
#include <cstdint>

#include "pixlit/core/view.h"

namespace pixlit::test {

// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320, init and final xor 0xFFFFFFFF):
// crc32("123456789") = 0xCBF43926. Continue a running crc by passing the previous result.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0) noexcept;

// CRC-32 of the pixels of a view, row by row, ignoring the row padding. Multi-byte elements
// (rgb565, rgba_f32, d16, d32, f32) are hashed as little-endian bytes so a checksum does
// not depend on the host's byte order. An invalid view hashes to 0.
std::uint32_t crc32_of(const ColorView& v) noexcept;
std::uint32_t crc32_of(const DepthView& v) noexcept;

struct Golden {
    const char* name;
    std::uint32_t crc;
};

// Registers a table for the life of the program (declare it at namespace scope).
class GoldenTable {
public:
    template <std::size_t N>
    explicit GoldenTable(const Golden (&table)[N]) noexcept : GoldenTable(table, N) {}
    GoldenTable(const Golden* table, std::size_t count) noexcept;
};

// True when PIXLIT_REGENERATE_GOLDENS=1.
bool regenerate_goldens() noexcept;

// Looks name up in every registered table. Returns true when the checksum matches, or in
// regenerate mode (after printing the table line). On a mismatch or an unknown name it
// prints what was expected, what was found and how to regenerate, and returns false. The
// view overloads also write the image on a mismatch (host builds, see image_compare.h).
bool check_golden(const char* name, std::uint32_t actual_crc);
bool check_golden(const char* name, const ColorView& v);
bool check_golden(const char* name, const DepthView& v);

// The registered value, if any (for tests of the registry itself).
bool find_golden(const char* name, std::uint32_t* crc) noexcept;

}  // namespace pixlit::test

#endif
