// Prints the ISA that runtime dispatch picks on this machine and exits non-zero unless it is
// the one named on the command line (ctest entry best_isa, see tests/CMakeLists.txt). Proves
// that hiding AVX2 (qemu-x86_64 -cpu Nehalem) really falls back to SSE2, and that each cross
// target uses the kernels its preset promises.
#include <cstdio>
#include <cstring>

#include "pixlit/platform/cpu.h"

int main(int argc, char** argv) {
    const char* found = pixlit::isa_name(pixlit::best_isa());
    std::printf("best_isa=%s", found);
    for (int i = 0; i < pixlit::kIsaCount; ++i) {
        const auto isa = static_cast<pixlit::Isa>(i);
        std::printf(" %s:%s", pixlit::isa_name(isa),
                    pixlit::isa_supported(isa) ? "yes" : (pixlit::isa_compiled(isa) ? "no-cpu" : "not-built"));
    }
    std::printf("\n");
    if (argc < 2) return 0;
    if (std::strcmp(found, argv[1]) != 0) {
        std::printf("FAIL: expected best_isa=%s\n", argv[1]);
        return 1;
    }
    return 0;
}
