// Colours as the scene JSON and the command line write them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/vec.hpp"

namespace silimp {

// "#rrggbb" (hex digits, either case) as RGB in [0, 1]; none for any other text.
std::optional<Vec3> parseColour(std::string_view text);
// The "#rrggbb" of an RGB colour (components clamped to [0, 1]).
std::string colourText(const Vec3& rgb);

}  // namespace silimp
