// `silimp probe FILE --points PTS`: the native evaluator's differential data
// (paper §2.2: S, its derivatives, N, N_u, N_v, principal curvatures) at
// given (face, u, v), one JSON object per line.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "io/face_lines.hpp"
#include "core/error.hpp"
#include "io/load.hpp"

namespace silimp::cli {
namespace {

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

struct ProbeOptions {
  std::string file, points;
};

int runProbe(const ProbeOptions& o) {
  const SceneObject obj = loadGeometry(o.file);
  if (obj.faces.empty()) throw InputError(o.file + ": has no surfaces to probe");
  // Faces are addressed by their number in the file; the pieces of a face
  // that was split share it (and the file's (u, v)).
  std::multimap<int, const Face*> byIndex;
  for (const Face& f : obj.faces) byIndex.emplace(f.sourceIndex, &f);

  std::string out;
  for (const FaceLine& entry : readFaceLines(o.points, 2, "face u v")) {
    const long long face = entry.face;
    const double u = entry.values[0], v = entry.values[1];
    const int lineNo = entry.line;
    const auto [first, last] = byIndex.equal_range(static_cast<int>(face));
    if (face < 0 || face > 1 << 30 || first == last)
      throw InputError(o.points + ":" + std::to_string(lineNo) + ": no face " + std::to_string(face) + " in " + o.file);
    const Face* hit = nullptr;
    double pu = u, pv = v;
    for (auto it = first; it != last && !(hit && hit->inside(pu, pv)); ++it) {
      const auto q = withinDomain(*it->second->surface, u, v);
      if (q && (!hit || it->second->inside(q->x(), q->y()))) {
        hit = it->second;
        pu = q->x();
        pv = q->y();
      }
    }
    if (!hit) {
      const Domain d = first->second->surface->domain();
      std::ostringstream msg;
      msg.precision(17);
      msg << o.points << ":" << lineNo << ": (" << u << ", " << v << ") outside face " << face << "'s domain ["
          << d.u0 << ", " << d.u1 << "] x [" << d.v0 << ", " << d.v1 << "]";
      throw InputError(msg.str());
    }
    const ParametricSurface& s = *hit->surface;
    const SurfacePoint sp = s.evaluate(pu, pv);
    const Curvature c = s.curvatureAt(pu, pv);
    nlohmann::json j{{"face", face}, {"u", u}, {"v", v}, {"p", vec(sp.d.p)}, {"su", vec(sp.d.su)},
                     {"sv", vec(sp.d.sv)}, {"suu", vec(sp.d.suu)}, {"suv", vec(sp.d.suv)}, {"svv", vec(sp.d.svv)},
                     {"n", vec(sp.f.n)}, {"nu", vec(sp.f.nu)}, {"nv", vec(sp.f.nv)}, {"k1", c.k1}, {"k2", c.k2}};
    if (sp.f.degenerate) j["degenerate"] = true;
    out += j.dump() + "\n";
  }
  std::cout << out;
  return kExitOk;
}

const CommandRegistration reg(
    20, "probe", "Differential data of faces at given parameters (one JSON object per line)", [](CLI::App& sub) {
      auto o = std::make_shared<ProbeOptions>();
      sub.add_option("FILE", o->file, "Surface file: native JSON, STEP, IGES or teapot")->required();
      sub.add_option("--points", o->points, "Text file with one \"face u v\" per line ('#' comments)")->required();
      sub.footer(
          "Output keys: face, u, v, p, su, sv, suu, suv, svv, n, nu, nv, k1, k2 (vectors as [x,y,z]).\n"
          "n = S_u x S_v / |S_u x S_v| (not flipped by face orientation); nu, nv its analytic partials;\n"
          "k1 >= k2 the principal curvatures with respect to n. Faces are numbered from 0 in file order\n"
          "(STEP/IGES: TopExp_Explorer order over the reader's shape; a skipped face keeps its number, and\n"
          "the pieces of a split face share it: (u, v) picks the piece that holds it). In periodic directions\n"
          "u and v are taken modulo the period. \"degenerate\": true marks points where S_u x S_v = 0 (n is\n"
          "then the limit from inside the domain).");
      return [o] { return runProbe(*o); };
    });

}  // namespace
}  // namespace silimp::cli
