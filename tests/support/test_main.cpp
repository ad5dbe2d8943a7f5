// The one main() of every pixlit test binary. On bare-metal targets argv arrives through
// semihosting, so filters such as -tc= work there too.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

int main(int argc, char** argv) {
    doctest::Context context(argc, argv);
    return context.run();
}
