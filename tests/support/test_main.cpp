// The one main() of every pixlit test binary. On bare-metal targets argv arrives through
// semihosting, so filters such as -tc= work there too.
//
// A listener names each test case as it starts, so that a failure doctest cannot report
// itself still names the test: the line "[pixlit] test case: <name>" goes to stderr (flushed)
// before the test runs, so a hang killed by the CI timeout shows where it hung in the log, and
// the Cortex-M fault handler (cmake/boards/mps2/startup.c) prints pixlit_current_test after its
// register dump.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>

#include "golden.h"

extern "C" {
// Read by the bare-metal fault handler (a weak reference there). Points at doctest's static
// test-case name, so it stays valid for the whole run.
const char* volatile pixlit_current_test = nullptr;
}

namespace {

struct CurrentTestListener : doctest::IReporter {
    // Quiet while regenerating goldens: stdout then carries table lines to paste, and a
    // trace line on stderr would interleave with them when both go to one file.
    explicit CurrentTestListener(const doctest::ContextOptions&) : quiet_(pixlit::test::regenerate_goldens()) {}
    void report_query(const doctest::QueryData&) override {}
    void test_run_start() override {}
    void test_run_end(const doctest::TestRunStats&) override {}
    void test_case_start(const doctest::TestCaseData& tc) override {
        pixlit_current_test = tc.m_name;
        if (quiet_) return;
        std::fprintf(stderr, "[pixlit] test case: %s\n", tc.m_name);
        std::fflush(stderr);
    }
    void test_case_reenter(const doctest::TestCaseData&) override {}
    void test_case_end(const doctest::CurrentTestCaseStats&) override {}
    void test_case_exception(const doctest::TestCaseException&) override {}
    void subcase_start(const doctest::SubcaseSignature&) override {}
    void subcase_end() override {}
    void log_assert(const doctest::AssertData&) override {}
    void log_message(const doctest::MessageData&) override {}
    void test_case_skipped(const doctest::TestCaseData&) override {}

private:
    bool quiet_ = false;
};

}  // namespace

REGISTER_LISTENER("pixlit_current_test", 1, CurrentTestListener);

int main(int argc, char** argv) {
    doctest::Context context(argc, argv);
    return context.run();
}
