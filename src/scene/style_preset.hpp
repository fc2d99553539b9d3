// Named styles: starting points that a scene's or the command line's own
// settings then override.
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.hpp"

namespace silimp {

// - illustration: the paper's look (the defaults): silhouettes, boundaries
//   and creases, importance isoclines and shading orthoclines following the
//   tone, flat faces hatched, hidden lines dropped;
// - technical: outlines, creases and the hatching of flat faces, hidden lines
//   dashed; no importance strokes, no shading of curved faces;
// - sketch: the illustration's strokes, longer, thinner and wobbling by a
//   pixel, the wobble keyed to each stroke so that it stays put in animation.
// InputError for another name.
void applyStylePreset(std::string_view name, Style& style);
// "illustration, technical, sketch", for messages and help.
std::string stylePresetNames();

}  // namespace silimp
