// The generated scenes of scenes/ (paper Fig. 4 and Fig. 12 analogues).
#pragma once

#include "builder.hpp"
#include "nurbs/curve.hpp"

namespace silimp::scenegen {

// About forty NURBS surfaces: a table, two chairs, plates, wine glasses,
// tumblers, a bottle, a fruit bowl, cutlery, napkins, a candle and shakers.
// Units: mm; z up; the table top at z = 750.
SceneBuilder dinnerScene();

// One trimmed bicubic surface with 50 x 50 control points shaped like a
// face, trimmed by an oval outline with two eye holes. Units: mm.
SceneBuilder maskScene();

// Foot, stem and bowl of a wine glass as one cubic (r, z) profile, in mm.
NurbsCurve3 wineGlassProfile();

// A wine glass (foot, stem and bowl in one cubic profile) revolved about z.
SceneBuilder wineGlassScene();

}  // namespace silimp::scenegen
