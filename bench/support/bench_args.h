// The command line every pixlit-bench-<area> without options of its own accepts: --quick and
// --json. Anything else prints the usage line and is an error (exit status 2), so that a
// misspelt option is not silently a full-length run.
#ifndef PIXLIT_BENCH_SUPPORT_BENCH_ARGS_H
#define PIXLIT_BENCH_SUPPORT_BENCH_ARGS_H

#include <cstdio>
#include <cstring>

namespace pixlit::bench {

struct BenchArgs {
    bool quick = false;
    bool json = false;
};

// Returns false (after printing the usage line) on an unknown argument.
inline bool parse_bench_args(int argc, char** argv, BenchArgs* out) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--json") == 0) out->json = true;
        else if (std::strcmp(argv[i], "--quick") == 0) out->quick = true;
        else {
            std::fprintf(stderr, "usage: %s [--quick] [--json]\n", argv[0]);
            return false;
        }
    }
    return true;
}

}  // namespace pixlit::bench

#endif
