#include "silimp/library.hpp"

#include <unistd.h>

#include <cstdlib>

#include "core/error.hpp"
#include "core/module.hpp"
#include "silimp/error.hpp"

namespace silimp::api {

const char* version() { return SILIMP_VERSION; }

std::string program() {
  if (const char* env = std::getenv("SILIMP_PROGRAM"); env && *env) return env;
  const std::filesystem::path lib = codeDirectory();
  // Installed: bin/ as seen from lib/ (cmake/SilimpInstall.cmake); built: build/bin beside build/lib.
  for (const std::filesystem::path& p : {lib / SILIMP_LIB_TO_BIN / "silimp", lib / ".." / "bin" / "silimp"})
    if (!lib.empty() && ::access(p.c_str(), X_OK) == 0) return p.lexically_normal().string();
  throw Error(
      "no silimp program beside " + (lib.empty() ? std::string("the library") : lib.string()) + " (set SILIMP_PROGRAM)",
      kExitFailure);
}

}  // namespace silimp::api
