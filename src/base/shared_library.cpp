#include "tptdg/shared_library.hpp"

#include <dlfcn.h>

#include <utility>

#include "tptdg/error.hpp"

namespace tptdg {

namespace {
// dlerror() may be null (an interposed dlopen that fails without a reason) and its text long.
std::string last_dl_error() {
  const char* reason = dlerror();
  return reason != nullptr ? reason : "not found";
}
}  // namespace

SharedLibrary::SharedLibrary(std::string feature, const char* soname, const char* package)
    : feature_(std::move(feature)), soname_(soname), package_(package) {
  handle_ = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    throw Error(feature_ + ": cannot load " + soname_ + " (" + last_dl_error() +
                "); install Debian's " + package_ + " (scripts/install-deps.sh)");
  }
}

void* SharedLibrary::symbol(const char* name) const {
  dlerror();  // clear a stale error: a symbol's address may legitimately be looked up after one
  void* address = dlsym(handle_, name);
  if (address == nullptr) {
    throw Error(feature_ + ": " + soname_ + " has no " + name + "; install the " + package_ +
                " that tptdg was built with (scripts/install-deps.sh)");
  }
  return address;
}

}  // namespace tptdg
