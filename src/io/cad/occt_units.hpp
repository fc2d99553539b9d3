// The length unit of a STEP or IGES file (the scene keeps the file's unit)
// and the names OCCT's writers take, from io/units.hpp's table. Plumbing.
#pragma once

#include <IGESData_IGESModel.hxx>
#include <StepData_StepModel.hxx>

#include <string>

namespace silimp::occt {

struct LengthUnit {
  std::string name = "mm";  // a short name from io/units.hpp, or "unit" when the table has none
  double millimetres = 1.0;
};

// The unit with this many millimetres ("unit" when it has no usual name).
LengthUnit unitFromMillimetres(double mm);
// Any name or alias io/units.hpp knows, in any letter case. Throws InputError.
LengthUnit unitByName(const std::string& name);
// OCCT's name for the writers ("write.step.unit", "write.iges.unit").
std::string occtUnitName(const LengthUnit& u);

// The length unit of the first representation context that has one
// (millimetres when the file names none, as OCCT assumes).
LengthUnit stepFileUnit(const Handle(StepData_StepModel)& model);
// The global section's unit flag (or unit name when the flag is 3).
LengthUnit igesFileUnit(const Handle(IGESData_IGESModel)& model);

}  // namespace silimp::occt
