// The colour-coded importance picture (paper Fig. 5): the model shaded from
// the scene's camera with its silhouette importance mapped green -> blue ->
// red, and a legend bar with labelled values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "prepared/prepared_scene.hpp"
#include "render/drawing.hpp"

namespace silimp {

// The colour of a normalised importance t in [0, 1]: green at 0, blue at
// 1/2, red at 1 (linear in between; clamped outside).
Rgb importanceColour(double t);

// 8-bit RGB pixels, rows top to bottom.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel
};

// The shaded model alone, framed by the scene's camera in width x height
// pixels on white. Per pixel: faces sample their map (FaceImportance::sample
// at the pixel's (u,v)); meshes interpolate vertex values (or take the
// triangle's when the map has no vertex values); parts without importance
// are grey.
// Shading: 0.3 + 0.7 max(0, N.L) with N turned towards the viewer and L the
// scene's first light. Anti-aliased (2x2 samples per pixel). Deterministic.
RgbImage importanceImage(const PreparedScene& scene, int width, int height);

// The picture with a legend bar on the right (normalised importance 0 ... 1
// in five labelled steps), written as PNG, PDF or SVG by the path's
// extension, atomically. InputError for a bad size or extension.
void renderImportancePicture(const PreparedScene& scene, const std::string& path, int width, int height);

}  // namespace silimp
