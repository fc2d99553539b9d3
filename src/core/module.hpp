// Optional heavy dependencies (OpenCASCADE, OpenImageIO) live in shared
// modules opened on first use, so that `silimp --version` and commands that
// do not need them start fast (OCCT's readers cost ~0.1 s to load, OIIO ~0.4 s).
#pragma once

#include <string>

namespace silimp {

// Opens lib<name>.so from the module folder (next to the executable in
// ../lib, or $SILIMP_MODULE_DIR, or the build tree) once, and returns the
// address of `symbol`. Throws std::runtime_error naming what is missing.
void* moduleSymbol(const std::string& name, const char* symbol);

}  // namespace silimp
