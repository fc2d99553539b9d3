// Optional heavy dependencies (OpenCASCADE, OpenImageIO) live in shared
// modules opened on first use, so that `silimp --version` and commands that
// do not need them start fast (OCCT's readers cost ~0.1 s to load, OIIO ~0.4 s).
// Plumbing.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

// How a module exports an entry point (the modules hide everything else).
#define SILIMP_MODULE_EXPORT extern "C" __attribute__((visibility("default")))

namespace silimp {

// A module's contract, compiled into the program and into the module: its
// name (lib<name>.so) and ABI version. Entry points pass C++ objects, so
// the version goes up whenever an entry point's signature or the layout of
// anything passed through it changes.
struct ModuleAbi {
  const char* name;
  int version;
};

// Every module exports `int silimp_module_abi_version()`, returning the
// version it was built with; the program calls it before any other entry point.
inline constexpr const char* kModuleAbiVersionSymbol = "silimp_module_abi_version";

// A module that cannot be used: missing, not loadable, or built for another
// ABI version. Not the input's fault: the program exits with status 1.
class ModuleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The folder of the file this code was loaded from: the program, or
// libsilimp.so when another program links the library. Empty if unknown.
std::filesystem::path codeDirectory();

// Opens lib<name>.so from the module folder ($SILIMP_MODULE_DIR, else the
// installed lib/silimp/ beside libsilimp.so or the program, else next to the
// executable in ../lib or beside it, else the build tree) once,
// checks its exported ABI version against `abi.version` before anything else
// of it is used, and returns the address of `symbol`. Throws ModuleError
// naming the module file (and, on a mismatch, both versions).
void* moduleSymbol(const ModuleAbi& abi, const char* symbol);

// The same as a function pointer of type Fn; the ModuleError starts with
// what needs the module ("video files need FFmpeg's libraries").
template <typename Fn>
Fn moduleEntry(const ModuleAbi& abi, const char* symbol, const std::string& need) {
  try {
    return reinterpret_cast<Fn>(moduleSymbol(abi, symbol));
  } catch (const ModuleError& e) {
    throw ModuleError(need + ": " + e.what());
  }
}

}  // namespace silimp

SILIMP_MODULE_EXPORT int silimp_module_abi_version();
