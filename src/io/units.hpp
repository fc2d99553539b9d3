// Length units of files and scenes: the one table of unit names, read the
// same way (case-insensitive) by the scene and surface JSON and by the
// STEP/IGES code (io/cad/occt_units.hpp). A scene has one unit, and objects
// read from files in another unit are scaled into it. Plumbing.
#pragma once

#include <array>
#include <cctype>
#include <cmath>
#include <string>
#include <string_view>

// Header-only: the CAD library (io/cad) uses it without linking silimp_io.
namespace silimp {

struct LengthUnitRow {
  const char* name;      // the short name a scene and a CAD model keep
  double millimetres;    // one unit in millimetres (OCCT's working unit)
  const char* occtName;  // for OCCT's writers (write.step.unit, write.iges.unit)
  const char* aliases;   // every accepted name, lower case, "|"-separated
};

// Every unit a STEP or IGES file can declare (IGES unit flags 1-11) and a
// scene can name.
inline constexpr std::array<LengthUnitRow, 10> kLengthUnits{{
    {"mm", 1.0, "MM", "|mm|millimetre|millimeter|millimetres|millimeters|"},
    {"cm", 10.0, "CM", "|cm|centimetre|centimeter|centimetres|centimeters|"},
    {"m", 1000.0, "M", "|m|metre|meter|metres|meters|"},
    {"km", 1e6, "KM", "|km|kilometre|kilometer|kilometres|kilometers|"},
    {"um", 1e-3, "UM", "|um|micron|microns|micrometre|micrometer|micrometres|micrometers|"},
    {"in", 25.4, "INCH", "|in|inch|inches|"},
    {"ft", 304.8, "FT", "|ft|foot|feet|"},
    {"mi", 1609344.0, "MI", "|mi|mile|miles|"},
    {"mil", 0.0254, "MIL", "|mil|mils|"},
    {"uin", 2.54e-5, "UIN", "|uin|microinch|microinches|"},
}};

// The unit with this name or alias in any letter case ("MM", "Inch"), or
// nullptr.
inline const LengthUnitRow* findLengthUnit(std::string_view name) {
  if (name.empty() || name.find('|') != std::string_view::npos) return nullptr;
  std::string key = "|";
  for (char c : name) key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  key += '|';
  for (const LengthUnitRow& u : kLengthUnits)
    if (std::string_view(u.aliases).find(key) != std::string_view::npos) return &u;
  return nullptr;
}

// The unit of this many millimetres (to a relative 1e-9), or nullptr.
inline const LengthUnitRow* lengthUnitOfMillimetres(double mm) {
  for (const LengthUnitRow& u : kLengthUnits)
    if (std::abs(mm - u.millimetres) <= 1e-9 * u.millimetres) return &u;
  return nullptr;
}

// Metres per unit of a named unit; 0 for an empty or unknown name.
inline double metersPerUnit(std::string_view unit) {
  const LengthUnitRow* u = findLengthUnit(unit);
  return u ? u->millimetres * 1e-3 : 0.0;
}

// The short name of a unit given in metres, or nullptr when it has none.
inline const char* unitName(double metersPerUnit) {
  const LengthUnitRow* u = lengthUnitOfMillimetres(metersPerUnit * 1e3);
  return u ? u->name : nullptr;
}

// The message for a name the table does not know: unknown length unit "X" (mm, cm, ...).
inline std::string unknownLengthUnit(std::string_view name) {
  std::string s = "unknown length unit \"" + std::string(name) + "\" (";
  for (const LengthUnitRow& u : kLengthUnits) s += std::string(u.name) + (&u == &kLengthUnits.back() ? ")" : ", ");
  return s;
}

}  // namespace silimp
