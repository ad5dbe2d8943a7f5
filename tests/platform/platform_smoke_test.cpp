#include <doctest/doctest.h>

#include "pixlit/platform/cpu.h"

TEST_CASE("the best ISA is compiled and supported") {
    const pixlit::Isa best = pixlit::best_isa();
    CHECK(pixlit::isa_compiled(best));
    CHECK(pixlit::isa_supported(best));
    CHECK(pixlit::isa_supported(pixlit::Isa::scalar));
}
