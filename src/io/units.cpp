#include "io/units.hpp"

#include <cmath>
#include <initializer_list>

namespace silimp {
namespace {

struct Unit {
  const char* name;
  double meters;
  std::initializer_list<const char*> aliases;
};
const Unit kUnits[] = {
    {"mm", 0.001, {"millimeter", "millimetre", "millimeters", "millimetres"}},
    {"cm", 0.01, {"centimeter", "centimetre", "centimeters", "centimetres"}},
    {"m", 1.0, {"meter", "metre", "meters", "metres"}},
    {"um", 1e-6, {"micrometer", "micrometre", "micron"}},
    {"km", 1000.0, {"kilometer", "kilometre"}},
    {"in", 0.0254, {"inch", "inches"}},
    {"ft", 0.3048, {"foot", "feet"}},
};

}  // namespace

double metersPerUnit(const std::string& unit) {
  for (const Unit& u : kUnits) {
    if (unit == u.name) return u.meters;
    for (const char* a : u.aliases)
      if (unit == a) return u.meters;
  }
  return 0.0;
}

const char* unitName(double meters) {
  for (const Unit& u : kUnits)
    if (meters > 0.0 && std::abs(meters / u.meters - 1.0) < 1e-9) return u.name;
  return nullptr;
}

}  // namespace silimp
