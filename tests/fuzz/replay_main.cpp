// Replays files through a fuzz harness without libFuzzer (any compiler): every regular file
// of every directory (or file) named on the command line goes through
// LLVMFuzzerTestOneInput once. A harness abort()s on a violated property, so a non-zero exit
// or a sanitizer report is a failure. Missing directories are skipped (crashers/<h> only
// exists once something was found).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

int run_file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "replay: cannot read %s\n", p.string().c_str());
        return 1;
    }
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    // A heap copy of exactly the file's size, so ASan sees reads past the end.
    std::vector<std::uint8_t> exact(bytes.begin(), bytes.end());
    LLVMFuzzerTestOneInput(exact.empty() ? nullptr : exact.data(), exact.size());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    int files = 0, errors = 0;
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path arg(argv[i]);
        std::error_code ec;
        if (std::filesystem::is_regular_file(arg, ec)) {
            errors += run_file(arg);
            ++files;
            continue;
        }
        if (!std::filesystem::is_directory(arg, ec)) continue;
        std::vector<std::filesystem::path> paths;
        for (const auto& e : std::filesystem::directory_iterator(arg, ec))
            if (e.is_regular_file()) paths.push_back(e.path());
        std::sort(paths.begin(), paths.end());
        for (const auto& p : paths) {
            std::fprintf(stderr, "replay: %s\n", p.string().c_str());
            errors += run_file(p);
            ++files;
        }
    }
    std::printf("replay: %d files, %d unreadable\n", files, errors);
    if (files == 0) {
        std::fprintf(stderr, "replay: no input files\n");
        return 1;
    }
    return errors == 0 ? 0 : 1;
}
