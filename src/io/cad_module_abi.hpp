// The CAD module's contract (libsilimp_cad.so, io/cad/module/cad_module.cpp),
// compiled into the program and the module alike: ABI version and entry
// point. Plumbing.
#pragma once

#include <string>

#include "core/module.hpp"
#include "io/cad_model.hpp"

namespace silimp {

// Up by one whenever silimp_cad_read's signature or the layout of what it
// fills changes: CadModel, Face, the nurbs surfaces (their virtual tables
// too), trims and curves.
inline constexpr ModuleAbi kCadModuleAbi{"silimp_cad", 2};

}  // namespace silimp

// Reads a STEP or IGES file into *out. No exception leaves it: kExitOk,
// kExitBadInput or kExitFailure (core/error.hpp), with the message in *error.
SILIMP_MODULE_EXPORT int silimp_cad_read(const char* path, silimp::CadModel* out, std::string* error);
