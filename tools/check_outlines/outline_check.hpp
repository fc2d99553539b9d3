// silimp's visible silhouettes, boundaries and creases of a CAD file against
// OpenCASCADE's hidden-line removal of the same view, on the same picture:
// recall and precision within a distance in pixels (paper §4's outlines,
// checked against an independent renderer). Used by check-outlines and the
// outline tests.
#pragma once

#include <string>
#include <vector>

#include "io/cad/occt_hlr.hpp"
#include "render/line_agreement.hpp"
#include "render/render_scene.hpp"

namespace silimp {

struct OutlineOptions {
  int size = 900;           // picture width and height
  double tolerance = 2.0;   // pixels
  bool exact = false;       // OCCT's exact HLR instead of the polygonal one on a fine mesh
  // Sewing tolerance for OCCT, a fraction of the scene's diagonal (files
  // without shared edges get OCCT's sharp/smooth classification from it).
  double sewFraction = 1e-4;
};

struct OutlineCheck {
  Vec3 direction = Vec3::Zero();
  LineAgreement agreement;
  std::vector<Polyline2> occt, occtSmooth, silimp;  // picture pixels
  double msSilimp = 0.0, msOcct = 0.0;
};

// n view directions (from the viewer into the scene) spread over the
// sphere, none along an axis: the fixed set the checks use.
std::vector<Vec3> outlineViews(int n);

// A renderer for outline checks of a scene: silhouettes, boundaries and
// creases only.
SceneRenderer outlineRenderer(Scene scene);

// One orthographic view of `path` (the file the renderer's scene was loaded from).
OutlineCheck checkOutlines(const std::string& path, const SceneRenderer& renderer, const Vec3& direction,
                           const OutlineOptions& options);

// OCCT's two algorithms each go wrong on some views (the polygonal one drops
// the hidden end of a fold's outline and mis-draws boundaries of surfaces
// with tripled knots; the exact one drops whole faces' lines and misplaces
// outlines under wild weights). The polygonal reference first; where silimp
// falls short of `target` against it, the exact one too, and the closer of
// the two (by the lower of recall and precision).
OutlineCheck checkOutlinesEitherReference(const std::string& path, const SceneRenderer& renderer,
                                          const Vec3& direction, const OutlineOptions& options, double target);

// An SVG of both drawings: OpenCASCADE's in red (smooth joins light blue),
// silimp's in black on top.
void writeOutlineOverlay(const OutlineCheck& check, int size, const std::string& path);

}  // namespace silimp
