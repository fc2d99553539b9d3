// Length units of files and scenes: a scene has one unit, and objects read
// from files in another unit are scaled into it. Plumbing.
#pragma once

#include <string>

namespace silimp {

// Metres per unit for "mm", "cm", "m", "in", "ft" (and long names); 0 for
// an empty or unknown name.
double metersPerUnit(const std::string& unit);
// The short name of a unit given in metres, or nullptr when it is not one
// of the above.
const char* unitName(double metersPerUnit);

}  // namespace silimp
