// The one list of input file formats: what sniffing returns (io/load.hpp,
// io/cad_sniff.hpp) and what the CAD readers and writers are told. Plumbing.
#pragma once

#include <string>

#include "core/path_names.hpp"  // lowerExtension, for the readers that pick by extension

// Header-only: the CAD library (io/cad) uses it without linking silimp_io.
namespace silimp {

enum class FileFormat { Step, Iges, Irit, SurfaceJson, SceneJson, Teapot, Mesh, Unknown };

// "STEP", "IGES", "IRIT", "surface JSON", "scene JSON", "Bezier teapot", "mesh", "unknown".
inline const char* fileFormatName(FileFormat f) {
  switch (f) {
    case FileFormat::Step: return "STEP";
    case FileFormat::Iges: return "IGES";
    case FileFormat::Irit: return "IRIT";
    case FileFormat::SurfaceJson: return "surface JSON";
    case FileFormat::SceneJson: return "scene JSON";
    case FileFormat::Teapot: return "Bezier teapot";
    case FileFormat::Mesh: return "mesh";
    case FileFormat::Unknown: break;
  }
  return "unknown";
}

}  // namespace silimp
