// STEP and IGES through OpenCASCADE into native faces (the only place, with
// the rest of io/cad, where OCCT is used). Paper §2.2 input; Fig. 12 scenes.
#pragma once

#include <string>
#include <vector>

#include "io/cad_model.hpp"

namespace silimp::occt {

// The real reader behind silimp::loadCad (which goes through the module).
// Throws InputError naming the file and the problem.
CadModel readCad(const std::string& path);

// Writes faces (NURBS surfaces with their trims; reversed faces reversed) as
// a STEP AP214 (FileFormat::Step) or IGES 5.3 (FileFormat::Iges) file,
// atomically, in the named length unit. Used by the scene generator.
void writeCad(const std::string& path, const std::vector<Face>& faces, FileFormat format,
              const std::string& unit = "mm");

}  // namespace silimp::occt
