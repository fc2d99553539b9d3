#include "io/cad/occt_units.hpp"

#include <IGESData_BasicEditor.hxx>
#include <IGESData_GlobalSection.hxx>
#include <STEPConstruct_UnitContext.hxx>
#include <StepData_GlobalFactors.hxx>
#include <StepGeom_GeomRepContextAndGlobUnitAssCtxAndGlobUncertaintyAssCtx.hxx>
#include <StepGeom_GeometricRepresentationContextAndGlobalUnitAssignedContext.hxx>
#include <StepRepr_GlobalUnitAssignedContext.hxx>
#include <TCollection_HAsciiString.hxx>
#include <UnitsMethods.hxx>

#include <cmath>

#include "core/error.hpp"
#include "io/units.hpp"

namespace silimp::occt {

LengthUnit unitFromMillimetres(double mm) {
  if (const LengthUnitRow* u = lengthUnitOfMillimetres(mm)) return {u->name, u->millimetres};
  return {"unit", mm};
}

LengthUnit unitByName(const std::string& name) {
  if (const LengthUnitRow* u = findLengthUnit(name)) return {u->name, u->millimetres};
  throw InputError(unknownLengthUnit(name));
}

std::string occtUnitName(const LengthUnit& u) {
  const LengthUnitRow* r = findLengthUnit(u.name);
  if (!r) throw InputError("files cannot declare a unit of " + std::to_string(u.millimetres) + " mm");
  return r->occtName;
}

LengthUnit stepFileUnit(const Handle(StepData_StepModel)& model) {
  for (int k = 1; k <= model->NbEntities(); ++k) {
    const Handle(Standard_Transient)& e = model->Value(k);
    Handle(StepRepr_GlobalUnitAssignedContext) ctx = Handle(StepRepr_GlobalUnitAssignedContext)::DownCast(e);
    if (auto c = Handle(StepGeom_GeomRepContextAndGlobUnitAssCtxAndGlobUncertaintyAssCtx)::DownCast(e))
      ctx = c->GlobalUnitAssignedContext();
    else if (auto c2 = Handle(StepGeom_GeometricRepresentationContextAndGlobalUnitAssignedContext)::DownCast(e))
      ctx = c2->GlobalUnitAssignedContext();
    if (ctx.IsNull()) continue;
    STEPConstruct_UnitContext uc;
    uc.ComputeFactors(ctx);
    if (!uc.LengthDone()) continue;
    // LengthFactor is relative to OCCT's current working unit (global
    // state that the previous transfer left behind).
    const double mm = uc.LengthFactor() * StepData_GlobalFactors::Intance().CascadeUnit();
    if (std::isfinite(mm) && mm > 0.0) return unitFromMillimetres(mm);
  }
  return {};
}

LengthUnit igesFileUnit(const Handle(IGESData_IGESModel)& model) {
  const IGESData_GlobalSection& g = model->GlobalSection();
  int flag = g.UnitFlag();
  if (flag == 3 && !g.UnitName().IsNull()) flag = IGESData_BasicEditor::UnitNameFlag(g.UnitName()->ToCString());
  const double mm = flag >= 1 && flag <= 11 ? UnitsMethods::GetLengthFactorValue(flag) : 0.0;
  if (!(mm > 0.0)) return {};
  return unitFromMillimetres(mm);
}

}  // namespace silimp::occt
