// Stack high-water measurement and a tiny semihosting print for the footprint apps (board
// code, not pixlit). paint_stack() fills the stack below the caller's frame with a pattern;
// stack_used() reports how deep anything since then has written into it; report() prints
// "name=value" through semihosting SYS_WRITE0 without pulling printf into the app.
#ifndef PIXLIT_FOOTPRINT_PROBE_H
#define PIXLIT_FOOTPRINT_PROBE_H

#include <cstddef>
#include <cstdint>

namespace footprint {

// The reserved stack is 256 KiB (mps2.ld); 64 KiB below the caller's frame is measured.
constexpr std::size_t kPaintBytes = 64 * 1024;
constexpr std::uint32_t kPattern = 0xA5C3A5C3u;

inline std::uint32_t* stack_pointer() {
    std::uint32_t* sp;
    __asm volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

inline volatile std::uint32_t*& painted_top() {
    static volatile std::uint32_t* top = nullptr;
    return top;
}

__attribute__((noinline)) inline void paint_stack() {
    volatile std::uint32_t* top = stack_pointer() - 64;   // leave this frame alone
    painted_top() = top;
    for (std::size_t i = 0; i < kPaintBytes / 4; ++i) top[-static_cast<std::ptrdiff_t>(i)] = kPattern;
}

// Bytes written below the painted top since paint_stack(): the lowest word that lost the
// pattern, scanning up from the bottom of the painted area.
__attribute__((noinline)) inline std::size_t stack_used() {
    const volatile std::uint32_t* top = painted_top();
    for (std::size_t i = kPaintBytes / 4 - 1; i > 0; --i) {
        if (top[-static_cast<std::ptrdiff_t>(i)] != kPattern) return i * 4;
    }
    return 0;
}

inline void report(const char* name, std::size_t value) {
    char buf[64];
    std::size_t n = 0;
    while (*name && n < 40) buf[n++] = *name++;
    buf[n++] = '=';
    char digits[12];
    std::size_t d = 0;
    do {
        digits[d++] = static_cast<char>('0' + value % 10);
        value /= 10;
    } while (value != 0 && d < sizeof digits);
    while (d > 0) buf[n++] = digits[--d];
    buf[n++] = '\n';
    buf[n] = 0;
    register std::uint32_t r0 __asm("r0") = 0x04;   // SYS_WRITE0
    register const char* r1 __asm("r1") = buf;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
}

}  // namespace footprint

#endif
