// The length unit of a STEP or IGES file (the scene keeps the file's unit)
// and the names OCCT's writers take. Plumbing.
#pragma once

#include <IGESData_IGESModel.hxx>
#include <StepData_StepModel.hxx>

#include <string>

namespace silimp::occt {

struct LengthUnit {
  std::string name = "mm";  // "mm", "cm", "m", "km", "um", "in", "ft", "mi", "mil", "uin" or "unit"
  double millimetres = 1.0;
};

// The unit with this many millimetres ("unit" when it has no usual name).
LengthUnit unitFromMillimetres(double mm);
// "mm", "inch", "in", "metre", ... (case-insensitive). Throws InputError.
LengthUnit unitByName(const std::string& name);
// OCCT's name for the writers ("write.step.unit", "write.iges.unit").
std::string occtUnitName(const LengthUnit& u);

// The length unit of the first representation context that has one
// (millimetres when the file names none, as OCCT assumes).
LengthUnit stepFileUnit(const Handle(StepData_StepModel)& model);
// The global section's unit flag (or unit name when the flag is 3).
LengthUnit igesFileUnit(const Handle(IGESData_IGESModel)& model);

}  // namespace silimp::occt
