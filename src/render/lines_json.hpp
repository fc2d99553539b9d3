// The final visible strokes as JSON, for tools and tests that check the
// drawing against the geometry (paper §3 strokes after §4 visibility). Plumbing.
#pragma once

#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/visibility.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

// {"view": {"projection": "orthographic"|"perspective", "direction": [x,y,z],
//   "eye": [x,y,z]},
//  "strokes": [{"type": kind name, "part": index, "object": index, "line": n,
//   surface parts: "face": index, "uv": [[u,v]...];
//   mesh parts: "triangle": [t...], "barycentric": [[b1,b2]...];
//   "points3d": [[x,y,z]...], "points2d": [[x,y]...]}]}
// One entry per visible piece, in the pieces' order: the part (PartId) it
// lies on, that part's object and face (the object's face index) or, per
// point, the mesh triangle and barycentrics; "line" (only for strokes that
// run on across parts, Stroke::line) numbers the line among the strokes of
// its type; points2d in output pixels (y down). Hidden pieces are left out.
std::string linesJson(const Camera& camera, const PreparedScene& scene, const std::vector<Stroke>& strokes,
                      const std::vector<StrokePiece>& pieces);

// Writes linesJson(...) atomically.
void writeLinesJson(const std::string& path, const Camera& camera, const PreparedScene& scene,
                    const std::vector<Stroke>& strokes, const std::vector<StrokePiece>& pieces);

}  // namespace silimp
