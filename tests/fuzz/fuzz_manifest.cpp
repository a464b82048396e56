// libFuzzer target: the figure-manifest loader (which also loads the scenario files it names;
// the examples are next to the input). Any file must load or throw tptdg::Error.
#include <cstdint>

#include "fuzz_support.hpp"
#include "manifest.hpp"
#include "tptdg/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input(data, size, "input.manifest.yaml");
  try {
    (void)tptdg::figures::load_manifest(path);
  } catch (const tptdg::Error&) {
  }
  return 0;
}
