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

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "core/error.hpp"

namespace silimp::occt {
namespace {

struct UnitRow {
  const char* name;
  double mm;
  const char* occt;  // write.step.unit, write.iges.unit
  const char* aliases;
};

constexpr std::array<UnitRow, 10> kUnits{{
    {"mm", 1.0, "MM", "|mm|millimetre|millimeter|millimetres|millimeters|"},
    {"cm", 10.0, "CM", "|cm|centimetre|centimeter|"},
    {"m", 1000.0, "M", "|m|metre|meter|metres|meters|"},
    {"km", 1e6, "KM", "|km|kilometre|kilometer|"},
    {"um", 1e-3, "UM", "|um|micron|micrometre|micrometer|"},
    {"in", 25.4, "INCH", "|in|inch|inches|"},
    {"ft", 304.8, "FT", "|ft|foot|feet|"},
    {"mi", 1609344.0, "MI", "|mi|mile|miles|"},
    {"mil", 0.0254, "MIL", "|mil|mils|"},
    {"uin", 2.54e-5, "UIN", "|uin|microinch|microinches|"},
}};

const UnitRow* row(const LengthUnit& u) {
  for (const UnitRow& r : kUnits)
    if (u.name == r.name) return &r;
  return nullptr;
}

}  // namespace

LengthUnit unitFromMillimetres(double mm) {
  for (const UnitRow& r : kUnits)
    if (std::abs(mm - r.mm) <= 1e-9 * r.mm) return {r.name, r.mm};
  return {"unit", mm};
}

LengthUnit unitByName(const std::string& name) {
  std::string key = name;
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const UnitRow& r : kUnits)
    if (std::string(r.aliases).find("|" + key + "|") != std::string::npos) return {r.name, r.mm};
  throw InputError("unknown length unit \"" + name + "\" (mm, cm, m, km, um, in, ft, mi, mil, uin)");
}

std::string occtUnitName(const LengthUnit& u) {
  const UnitRow* r = row(u);
  if (!r) throw InputError("files cannot declare a unit of " + std::to_string(u.millimetres) + " mm");
  return r->occt;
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
