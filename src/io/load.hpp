// One entry point for every input the program takes: STEP, IGES, IRIT text
// (.itd), native surface JSON, scene JSON, meshes (OBJ/PLY/STL/OFF),
// subdivision control meshes and Newell's teapot format, recognised by
// content first.
#pragma once

#include <optional>
#include <string>

#include "io/file_format.hpp"
#include "mesh/subdivision.hpp"
#include "scene/scene.hpp"

namespace silimp {

// Looks at the first bytes (and, only when they are ambiguous, the
// extension). Throws InputError when the file cannot be opened.
FileFormat detectFileFormat(const std::string& path);

struct LoadOptions {
  // Treat a mesh as the control mesh of this subdivision surface.
  std::optional<SubdivisionScheme> subdivision;
};

// Reads one geometry file into a scene object (faces and/or a mesh).
// Throws InputError "<file>: <problem>".
SceneObject loadGeometry(const std::string& path, const LoadOptions& options = {});

// A scene file, or a single geometry file with default camera, light and style.
Scene loadScene(const std::string& path);

}  // namespace silimp
