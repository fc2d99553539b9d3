// check-outlines: silimp's outlines of a STEP or IGES file against
// OpenCASCADE's hidden-line removal, from several views.
//
//   check-outlines FILE [--views N] [--size PX] [--tolerance PX] [--exact]
//                  [--svg DIR] [--json]
//
// Per orthographic view: recall (the share of OCCT's visible sharp edges and outlines
// that silimp draws within the tolerance) and precision (the share of
// silimp's visible silhouettes, boundaries and creases near OCCT's lines,
// its smooth joins included). Exit status 0, 2 for bad input.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "io/load.hpp"
#include "outline_check.hpp"

using namespace silimp;

int main(int argc, char** argv) {
  CLI::App app{"silimp's outlines against OpenCASCADE's hidden-line removal"};
  std::string file, svgDir;
  int views = 6;
  bool json = false;
  OutlineOptions o;
  app.add_option("FILE", file, "STEP or IGES file")->required();
  app.add_option("--views", views, "Number of views")->check(CLI::Range(1, 100));
  app.add_option("--size", o.size, "Picture size in pixels")->check(CLI::Range(64, 8192));
  app.add_option("--tolerance", o.tolerance, "Distance in pixels within which lines agree")->check(CLI::Range(0.1, 50.0));
  app.add_option("--sew", o.sewFraction, "OCCT's sewing tolerance, a fraction of the scene's diagonal")
      ->check(CLI::Range(0.0, 0.1));
  app.add_flag("--exact", o.exact, "OCCT's exact hidden-line removal (slow) instead of the polygonal one");
  app.add_option("--svg", svgDir, "Write an overlay picture per view into this folder");
  app.add_flag("--json", json, "One JSON object per view");
  CLI11_PARSE(app, argc, argv);
  try {
    const SceneRenderer renderer = outlineRenderer(loadScene(file));
    if (!svgDir.empty()) std::filesystem::create_directories(svgDir);
    const std::vector<Vec3> dirs = outlineViews(views);
    for (int k = 0; k < views; ++k) {
      const OutlineCheck c = checkOutlines(file, renderer, dirs[k], o);
      const LineAgreement& a = c.agreement;
      if (json) {
        std::cout << nlohmann::json{{"file", file}, {"view", k},
                                    {"direction", {dirs[k].x(), dirs[k].y(), dirs[k].z()}},
                                    {"recall", a.recall}, {"precision", a.precision},
                                    {"occt_length", a.referenceLength}, {"silimp_length", a.candidateLength},
                                    {"silimp_ms", c.msSilimp}, {"occt_ms", c.msOcct}}
                         .dump()
                  << "\n";
      } else {
        std::printf("%s view %d (%+.2f %+.2f %+.2f): recall %.3f precision %.3f (OCCT %.0f px, silimp %.0f px)\n",
                    file.c_str(), k, dirs[k].x(), dirs[k].y(), dirs[k].z(), a.recall, a.precision, a.referenceLength,
                    a.candidateLength);
      }
      if (!svgDir.empty())
        writeOutlineOverlay(c, o.size, (std::filesystem::path(svgDir) / ("view" + std::to_string(k) + ".svg")).string());
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "check-outlines: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check-outlines: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}
