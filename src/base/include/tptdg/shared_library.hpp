#pragma once
/// \file
/// A shared library opened on first use (dlopen) rather than linked: a process pays for loading a
/// library, and everything the library pulls in, only when a command needs it. FFmpeg alone brings
/// 130 libraries (x265, aom, gnutls, zmq...) that would otherwise load with every `solve`; CBC
/// (team assignment) a dozen; OSMesa pulls in LLVM.

#include <string>

namespace tptdg {

class SharedLibrary {
 public:
  /// Opens `soname` (RTLD_LOCAL: its symbols stay its own). `feature` names what needs it ("MP4
  /// output") and `package` the Debian package that installs it; a failure throws tptdg::Error
  /// "FEATURE: cannot load SONAME (REASON); install PACKAGE (scripts/install-deps.sh)". The library
  /// stays loaded for the life of the process.
  SharedLibrary(std::string feature, const char* soname, const char* package);

  /// The address of `name`; throws tptdg::Error if the library has no such symbol.
  void* symbol(const char* name) const;

  /// Sets `function` to the symbol `name`, typed as the header declares it.
  template <class Function>
  void bind(Function*& function, const char* name) const {
    function = reinterpret_cast<Function*>(symbol(name));
  }

 private:
  void* handle_ = nullptr;
  std::string feature_, soname_, package_;
};

}  // namespace tptdg
