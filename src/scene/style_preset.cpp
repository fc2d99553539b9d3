#include "scene/style_preset.hpp"

#include "core/error.hpp"

namespace silimp {

void applyStylePreset(std::string_view name, Style& s) {
  const Style defaults;
  if (name == "illustration") {
    s.silhouettes = s.boundaries = s.creases = true;
    s.suggestive = false;
    s.isoclines = s.orthoclines = Style::kFollowTone;
    s.curvedShading = true;
    s.hidden = HiddenStyle::Drop;
    s.strokeLength = defaults.strokeLength;
    s.lineWidth = defaults.lineWidth;
    s.silhouetteWidth = defaults.silhouetteWidth;
    s.jitter = 0.0;
  } else if (name == "technical") {
    s.silhouettes = s.boundaries = s.creases = true;
    s.suggestive = false;
    s.isoclines = 0;
    s.orthoclines = Style::kFollowTone;
    s.curvedShading = false;
    s.hidden = HiddenStyle::Dashed;
    s.jitter = 0.0;
  } else if (name == "sketch") {
    s.silhouettes = s.boundaries = s.creases = true;
    s.suggestive = true;
    s.isoclines = s.orthoclines = Style::kFollowTone;
    s.curvedShading = true;
    s.hidden = HiddenStyle::Drop;
    s.strokeLength = 1.6 * defaults.strokeLength;
    s.lineWidth = 0.8 * defaults.lineWidth;
    s.silhouetteWidth = 0.75 * defaults.silhouetteWidth;
    s.jitter = 1.2;
  } else {
    throw InputError("style: unknown preset \"" + std::string(name) + "\" (expected " + stylePresetNames() + ")");
  }
}

std::string stylePresetNames() { return "illustration, technical, sketch"; }

}  // namespace silimp
