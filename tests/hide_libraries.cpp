// Preloaded (LD_PRELOAD) by test_startup: dlopen fails for every library whose file name contains
// one of the comma-separated words in TPTDG_TEST_HIDE_LIBRARIES, as if it were not installed.
#include <dlfcn.h>

#include <cstdlib>
#include <string_view>

extern "C" void* dlopen(const char* file, int mode) {
  using Dlopen = void* (*)(const char*, int);
  static const auto real_dlopen = reinterpret_cast<Dlopen>(dlsym(RTLD_NEXT, "dlopen"));
  const char* hidden = std::getenv("TPTDG_TEST_HIDE_LIBRARIES");
  if (file != nullptr && hidden != nullptr) {
    const std::string_view name(file);
    std::string_view words(hidden);
    while (!words.empty()) {
      const std::size_t comma = words.find(',');
      const std::string_view word = words.substr(0, comma);
      if (!word.empty() && name.find(word) != std::string_view::npos) return nullptr;
      words = comma == std::string_view::npos ? std::string_view() : words.substr(comma + 1);
    }
  }
  return real_dlopen(file, mode);
}
