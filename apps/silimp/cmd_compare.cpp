// `silimp compare FILE|builtin:NAME`: Theorem 1 (paper §2.1) on uniform grid
// tessellations of each surface against its analytic importance (§2.2):
// error, observed convergence order and time per level, optional Monte Carlo
// z-scores of Theorems 1 and 2, a log-log plot (docs/importance.md).
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "importance/compare.hpp"
#include "io/load.hpp"
#include "render/plot.hpp"

namespace silimp::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // keys in the documented order

struct CompareCliOptions {
  std::string input, plot, levels, reference = "across";
  bool jsonOut = false;
  int monteCarlo = 0;
  std::uint64_t seed = 1;
  CommonOptions common;
};

struct Named {
  std::string name;
  std::shared_ptr<const ParametricSurface> surface;
};

// "8,512": doubling from 8 to 512; three or more values: exactly those.
std::vector<int> parseLevels(const std::string& text) {
  std::vector<int> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const long n = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || n < 1 || n > 4096)
      throw InputError("--levels: \"" + item + "\" is not a cell count in 1..4096");
    v.push_back(static_cast<int>(n));
  }
  if (v.empty()) throw InputError("--levels: no levels given");
  if (v.size() == 2 && v[1] > 2 * v[0]) {
    std::vector<int> r;
    for (int n = v[0]; n <= v[1]; n *= 2) r.push_back(n);
    return r;
  }
  return v;
}

// Scene files that builtin:NAME may name: scenes/NAME/NAME.json, looked for
// under $SILIMP_SCENES, the working folder, and beside the program (install
// share/silimp/scenes, or the source tree above a build folder).
std::string findScene(const std::string& name) {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("SILIMP_SCENES")) roots.emplace_back(env);
  roots.emplace_back("scenes");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    roots.push_back(exe.parent_path() / ".." / "share" / "silimp" / "scenes");
    roots.push_back(exe.parent_path() / ".." / ".." / "scenes");
  }
  for (const fs::path& r : roots) {
    const fs::path p = r / name / (name + ".json");
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return {};
}

std::vector<Named> surfacesOf(const std::string& input) {
  std::vector<Named> out;
  if (input.rfind("builtin:", 0) == 0) {
    const std::string name = input.substr(8);
    if (name == "all") {
      for (const std::string& n : builtinSurfaceNames()) out.push_back({n, builtinSurface(n)});
      return out;
    }
    if (auto s = builtinSurface(name)) return {{name, s}};
    const std::string scene = findScene(name);
    if (scene.empty()) {
      std::string known = "all";
      for (const std::string& n : builtinSurfaceNames()) known += ", " + n;
      throw InputError(input + ": no such builtin (" + known + ", or a scene under scenes/NAME/NAME.json)");
    }
    return surfacesOf(scene);
  }
  const Scene scene = loadScene(input);
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& obj = scene.objects[o];
    for (const Face& f : obj.faces) {
      std::string name = (obj.name.empty() ? "object " + std::to_string(o) : obj.name) + " face " +
                         std::to_string(f.sourceIndex >= 0 ? f.sourceIndex : static_cast<int>(&f - obj.faces.data()));
      if (!f.name.empty()) name += " (" + f.name + ")";
      out.push_back({name, f.surface});
    }
  }
  if (out.empty()) throw InputError(input + ": has no surfaces to compare (meshes have no analytic importance)");
  return out;
}

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

void printTable(const CompareResult& r, bool monteCarlo, std::ostream& os) {
  os << r.name << "\n";
  os << "       N   triangles  mean error   max error  order        ms";
  if (monteCarlo) os << "   edge|z| max  mean   cell|z| max  mean";
  os << "\n";
  for (const CompareLevel& l : r.levels) {
    os << fmt("%8.0f", l.n) << fmt("%12.0f", double(l.triangles)) << fmt("%12.3e", l.meanError)
       << fmt("%12.3e", l.maxError) << (l.order ? fmt("%7.2f", *l.order) : std::string("      -"))
       << fmt("%10.1f", l.ms);
    if (l.edges && l.cells)
      os << fmt("%14.2f", l.edges->maxZ) << fmt("%6.2f", l.edges->meanZ) << fmt("%14.2f", l.cells->maxZ)
         << fmt("%6.2f", l.cells->meanZ);
    os << "\n";
  }
  if (!r.levels.empty() && r.levels.back().flat)
    os << "  note: flat (mean analytic triangle value below 1e-9): nothing to compare, errors shown as 0.\n";
  else if (!r.levels.empty() && r.levels.back().diagonalShare > 0.05)
    os << "  note: the cells' diagonals carry " << fmt("%.0f", 100 * r.levels.back().diagonalShare)
       << "% of Theorem 1's total: the grid does not follow conjugate directions (S_uv . N != 0), so the\n"
          "  tessellated importance depends on the triangulation and need not converge (docs/importance.md).\n";
}

json levelJson(const CompareLevel& l) {
  json j{{"n", l.n},
         {"triangles", l.triangles},
         {"mean_error", l.meanError},
         {"max_error", l.maxError},
         {"order", l.order ? json(*l.order) : json(nullptr)},
         {"ms", l.ms}};
  if (l.edges && l.cells) {
    j["edge_z_max"] = l.edges->maxZ;
    j["edge_z_mean"] = l.edges->meanZ;
    j["cell_z_max"] = l.cells->maxZ;
    j["cell_z_mean"] = l.cells->meanZ;
  }
  return j;
}

void writePlot(const std::string& path, const std::vector<CompareResult>& results) {
  LogLogPlot p;
  p.title = "Theorem 1 on grid tessellations vs analytic importance";
  p.xLabel = "N (N x N cells, two triangles each)";
  p.yLabel = "error relative to the mean triangle value";
  p.referenceSlope = -2.0;
  p.referenceLabel = "order 2";
  for (std::size_t k = 0; k < results.size(); ++k) {
    PlotSeries mean{results[k].name + " mean", {}, {}, false, static_cast<int>(k)};
    PlotSeries max{results[k].name + " max", {}, {}, true, static_cast<int>(k)};
    for (const CompareLevel& l : results[k].levels) {
      mean.x.push_back(l.n);
      mean.y.push_back(l.meanError);
      max.x.push_back(l.n);
      max.y.push_back(l.maxError);
    }
    p.series.push_back(std::move(mean));
    p.series.push_back(std::move(max));
  }
  writeLogLogPlot(path, p);
}

int runCompare(const CompareCliOptions& o) {
  ThreadLimit limit(o.common.threads);
  CompareOptions co;
  if (!o.levels.empty()) co.levels = parseLevels(o.levels);
  if (o.reference == "along")
    co.reference = CompareReference::Along;
  else if (o.reference != "across")
    throw InputError("--reference: expected \"across\" or \"along\"");
  co.monteCarlo = o.monteCarlo;
  co.seed = o.seed;
  std::vector<CompareResult> results;
  for (const Named& s : surfacesOf(o.input)) results.push_back(compareSurface(s.name, *s.surface, co));
  if (!o.plot.empty()) {
    writePlot(o.plot, results);
    if (!o.common.quiet) std::cerr << "silimp: wrote " << o.plot << "\n";
  }
  if (o.jsonOut) {
    json surfaces = json::array();
    for (const CompareResult& r : results) {
      json levels = json::array();
      for (const CompareLevel& l : r.levels) levels.push_back(levelJson(l));
      surfaces.push_back({{"name", r.name}, {"levels", levels}});
    }
    std::cout << json{{"surfaces", surfaces}}.dump() << "\n";
  } else if (!o.common.quiet) {
    std::ostringstream os;
    for (std::size_t k = 0; k < results.size(); ++k) {
      if (k) os << "\n";
      printTable(results[k], o.monteCarlo > 0, os);
    }
    std::cout << os.str();
  }
  return kExitOk;
}

const CommandRegistration reg(
    60, "compare", "Analytic against tessellated importance: error and convergence order per level", [](CLI::App& sub) {
      auto o = std::make_shared<CompareCliOptions>();
      sub.add_option("INPUT", o->input,
                     "A surface or scene file, or builtin:NAME (sphere, torus, cylinder, cone, saddle, all, or a "
                     "scene name under scenes/)")
          ->required();
      sub.add_flag("--json", o->jsonOut, "Print {\"surfaces\": [{\"name\", \"levels\": [...]}]} instead of tables");
      sub.add_option("--plot", o->plot, "Also draw the convergence (log-log, with an order-2 slope) as .svg/.pdf/.png");
      sub.add_option("--montecarlo", o->monteCarlo,
                     "K random view directions per level: z-scores of Theorem 1 per edge and of the exact "
                     "Theorem 2 per cell")
          ->check(numberIn(0, 100000000));
      sub.add_option("--levels", o->levels, "Cells per side: \"a,b\" doubles from a to b; three or more: exactly those")
          ->default_str("8,512");
      sub.add_option("--reference", o->reference,
                     "Analytic edge value: across (the normal's turn between the edge's two cells, default) or along "
                     "(along the edge itself; does not converge, for illustration)");
      sub.add_option("--seed", o->seed, "Seed of the Monte Carlo directions")
          ->check(seedNumber());
      addThreadsOption(sub, o->common);
      sub.add_flag("--quiet", o->common.quiet, "Print nothing: no table, no line saying the plot was written");
      sub.footer(
          "Per level: N, triangles, mean and max error per triangle (|mesh - analytic| / mean analytic triangle\n"
          "value; a triangle's value is the average of its edges), observed order log(e_prev/e)/log(N/N_prev),\n"
          "and the time in ms. Mesh edges carry alpha/pi from flat triangle normals; seams are joined and\n"
          "poles welded; domain-boundary edges (one triangle) are left out on both sides. Trims are ignored:\n"
          "the underlying surface is compared. With --json, order is null on the first level.");
      return [o] { return runCompare(*o); };
    });

}  // namespace
}  // namespace silimp::cli
