// The independent reference for the Python tests' probe: OpenCASCADE reads
// a STEP or IGES file itself, converts each face to its B-spline as the
// native reader's (u, v) follows it (BRepBuilderAPI_NurbsConvert), and
// prints S, S_u, S_v of every face at each "u v" line of stdin:
//   {"u": u, "v": v, "faces": [[px,py,pz, sux,suy,suz, svx,svy,svz], ...]}
// in UNIT (a short name: mm, cm, m, in, ft; default mm), as silimp keeps
// the file's own unit.
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRep_Tool.hxx>
#include <Geom_Surface.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: occt_probe FILE [UNIT] < uv-lines\n");
    return 2;
  }
  const std::map<std::string, const char*> occtUnits{{"mm", "MM"},   {"cm", "CM"}, {"m", "M"},
                                                     {"in", "INCH"}, {"ft", "FT"}, {"", "MM"}};
  const auto unit = occtUnits.find(argc == 3 ? argv[2] : "mm");
  if (unit == occtUnits.end()) {
    std::fprintf(stderr, "occt_probe: unknown unit %s\n", argv[2]);
    return 2;
  }
  // The readers' reports would go to stdout, among the numbers.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  const std::string path = argv[1];
  const bool iges = path.size() > 4 && (path.ends_with(".igs") || path.ends_with(".iges") || path.ends_with(".IGS"));
  TopoDS_Shape shape;
  if (iges) {
    IGESControl_Reader r;  // registers the parameters below
    Interface_Static::SetCVal("xstep.cascade.unit", unit->second);
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone) return 2;
    r.TransferRoots();
    shape = r.OneShape();
  } else {
    STEPControl_Reader r;
    Interface_Static::SetCVal("xstep.cascade.unit", unit->second);
    if (r.ReadFile(path.c_str()) != IFSelect_RetDone) return 2;
    r.TransferRoots();
    shape = r.OneShape();
  }
  std::vector<Handle(Geom_Surface)> surfaces;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    BRepBuilderAPI_NurbsConvert conv(TopoDS::Face(ex.Current()).Oriented(TopAbs_FORWARD), Standard_True);
    surfaces.push_back(BRep_Tool::Surface(TopoDS::Face(conv.Shape())));
  }
  double u, v;
  while (std::cin >> u >> v) {
    std::printf("{\"u\": %.17g, \"v\": %.17g, \"faces\": [", u, v);
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
      gp_Pnt p;
      gp_Vec su, sv;
      surfaces[k]->D1(u, v, p, su, sv);
      std::printf("%s[%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g]", k ? "," : "", p.X(), p.Y(), p.Z(),
                  su.X(), su.Y(), su.Z(), sv.X(), sv.Y(), sv.Z());
    }
    std::printf("]}\n");
  }
  return 0;
}
