// How strokes look: pen width from importance (importance strokes) or tone
// (shading strokes), tapered ends, colour and width per kind, importance
// thresholds, the hidden-line style (paper §3–4, Figs. 6–8, 12).
#pragma once

#include <array>
#include <vector>

#include "render/drawing.hpp"
#include "render/visibility.hpp"
#include "scene/scene.hpp"
#include "strokes/stroke.hpp"

namespace silimp {

struct KindStyle {
  Rgb color;
  double width = 1.0;       // pen width in pixels at full importance / tone
  double floor = 1.0;       // fraction of the width at zero importance / tone
  bool variable = false;    // width follows importance or tone, ends tapered (drawn as filled outlines)
  bool dashHidden = false;  // with HiddenStyle::Dashed, its hidden parts are drawn dashed
  bool colorGiven = false;  // the style names this kind's colour: the faces' colours do not replace it
};

struct StrokeStyle {
  std::array<KindStyle, kStrokeKindCount> kinds;
  HiddenStyle hidden = HiddenStyle::Drop;
  Rgb hiddenColor{0.55, 0.55, 0.55};
  double hiddenWidth = 0.6;  // fraction of the kind's width
  std::vector<double> hiddenDash{4.0, 3.0};
  double threshold = 0.0;         // importance strokes: parts below this normalised importance are not drawn
  double taper = 0.2;             // fraction of a stroke's length over which each end tapers
  double minWidth = 0.08;         // thinnest pen (pixels): tapered tips end at it
  double simplify = 0.1;          // Douglas-Peucker tolerance in pixels
  double jitter = 0.0;            // > 0: lines wobble across by up to this many pixels (stroke-keyed)
  double jitterWavelength = 0.0;  // of the wobble, in 3-D units along the line
  Rgb background{1.0, 1.0, 1.0};
  bool clearBackground = false;
  // Per part (PartId index): the colour its visible lines take, unless their
  // kind's colour is given; empty, or none for a part: the kind's ink.
  std::vector<std::optional<Rgb>> partColors;
  const KindStyle& of(StrokeKind k) const { return kinds[static_cast<int>(k)]; }
};

// Line art defaults: black silhouettes (Style::silhouetteWidth), dark
// boundaries and creases, importance strokes (isoclines, curvature lines)
// by importance and shading strokes (orthoclines) by tone, at
// Style::lineWidth, tapered.
StrokeStyle strokeStyleFor(const Style& style);
// Widths are for pictures of 1024 pixels or more (their geometric mean
// side). A smaller picture is the 1024 one scaled down, its widths too, so
// that lines do not swamp it and the tone stays: seeded strokes to an eighth
// at most, outlines (silhouettes, boundaries, creases, feature lines) to a quarter (at 256
// px, half a pixel: a thin part's outlines at 1 px would ink more than the
// tone by themselves).
double pictureWidthScale(StrokeKind kind, int width, int height);
// The sketch style's wobble repeats every this fraction of the scene's diagonal.
inline constexpr double kJitterWavelength = 0.03;
// The style of a width x height picture of the scene (pictureWidthScale),
// with the parts' colours when the style takes colours from the files
// (Style::colors): a face's own colour, else its object's.
StrokeStyle strokeStyleFor(const PreparedScene& scene, int width, int height);

// Pen width of a stroke of kind k at a vertex lying at fraction `arc` of
// the whole stroke's length; 0 where the stroke is not drawn (importance
// below the threshold).
double penWidth(const StrokeStyle& style, StrokeKind k, const StrokeVertex& v, double arc);

// The picture: one group per stroke kind (all of them, in drawing order:
// shading and importance strokes below, then feature lines, creases,
// boundaries, silhouettes on top), preceded by "hidden-<kind>" groups for the dashed
// style. Paths are simplified within StrokeStyle::simplify pixels
// (variable-width strokes in (x, y, half-width), so widths keep that
// accuracy too).
Drawing drawStrokes(const std::vector<StrokePiece>& pieces, const std::vector<Stroke>& strokes,
                    const StrokeStyle& style, int width, int height);

}  // namespace silimp
