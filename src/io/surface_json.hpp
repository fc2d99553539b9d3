// The native surface file: NURBS faces with optional trimming loops as JSON
// (documented in docs/formats.md, schema docs/surfaces.schema.json). The
// input format of `silimp probe` and of inline surfaces in scene files.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

#include "nurbs/face.hpp"

namespace silimp {

struct SurfaceFile {
  std::string unit = "mm";
  std::vector<Face> faces;
};

// Parses a whole surface file. Throws InputError "<path>: <problem>"
// (JSON syntax errors give the byte offset; data errors name the face).
SurfaceFile readSurfaceFile(const std::string& path);
SurfaceFile parseSurfaceFile(const std::string& text, const std::string& path);

// One face from its JSON object: either a NURBS surface
//   {"degree":[p,q], "knots":[[..],[..]], "poles":[[[x,y,z],..],..], "weights":[[..],..],
//    "periodic":[bu,bv], "reversed":b, "name":s, "trim":[loop,..]}
// or a built-in exact shape {"type":"sphere"|"torus"|"cylinder"|"cone"|"saddle"|"plane", ...}.
// `where` names it in errors (e.g. "face 3").
Face parseFace(const nlohmann::json& j, const std::string& where);

// Writes faces in the same format (full double precision).
nlohmann::json faceToJson(const Face& face);
std::string surfaceFileToJson(const SurfaceFile& file);

}  // namespace silimp
