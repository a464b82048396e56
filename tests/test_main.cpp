// The doctest main of every suite, which also fails a run in which no test case passed the filters:
// CTest runs each TEST_CASE as `--test-case=NAME`, and a name that CTest cuts (at a ';') or that no
// longer matches would otherwise run nothing and pass. A test case skipped by its decorator
// (doctest::skip, e.g. in the sanitizer build) counts as selected when the filter names it.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstring>
#include <iostream>
#include <string>

namespace {

unsigned g_selected = 0;  // test cases that passed the filters, from test_run_end
std::string g_named;      // the --test-case= filter, commas unescaped; empty without one
bool g_named_skipped = false;  // a test case of exactly that name is skipped by its decorator

struct SelectedCount : doctest::IReporter {
  explicit SelectedCount(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats& stats) override { g_selected = stats.numTestCasesPassingFilters; }
  void test_case_start(const doctest::TestCaseData&) override {}
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData& tc) override {
    if (tc.m_skip && !g_named.empty() && g_named == tc.m_name) g_named_skipped = true;
  }
};

}  // namespace

DOCTEST_REGISTER_LISTENER("selected_count", 1, SelectedCount);

static std::string test_case_filter(int argc, char** argv) {
  constexpr const char* k_flag = "--test-case=";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], k_flag, std::strlen(k_flag)) != 0) continue;
    std::string name;
    for (const char* c = argv[i] + std::strlen(k_flag); *c != '\0'; ++c) {
      if (*c == '\\' && c[1] == ',') ++c;
      name += *c;
    }
    return name;
  }
  return {};
}

int main(int argc, char** argv) {
  g_named = test_case_filter(argc, argv);
  doctest::Context context(argc, argv);
  const int result = context.run();
  if (context.shouldExit()) return result;  // --help, --list-test-cases, --count and the like
  if (result == 0 && g_selected == 0 && !g_named_skipped) {
    std::cerr << argv[0] << ": no test case passed the filters, so nothing ran; check the -tc name (a ';' in a "
                            "TEST_CASE name cuts it in CTest)\n";
    return 1;
  }
  return result;
}
