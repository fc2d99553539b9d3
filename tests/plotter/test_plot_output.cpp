// `silimp render --plot` end to end on the dinner scene, against what the
// renderer says it drew (the lines JSON of the same run, placed on the page
// by the fit worked out here), rsvg-convert's rendering of the SVG, and the
// HPGL read back by an independent parser.
#include <gtest/gtest.h>

#include <cairo.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "duplicate_reference.hpp"
#include "plot_readers.hpp"
#include "render/render_files.hpp"

namespace silimp::test {
namespace {

using nlohmann::json;

constexpr double kMargin = 15, kPageW = 210, kPageH = 297;
constexpr int kPx = 1024;  // the dinner scene's picture

// Where the picture lands on portrait A4 with 15 mm margins: 180 mm wide, centred.
Vec2 toPage(double x, double y) {
  const double s = (kPageW - 2 * kMargin) / kPx;
  return Vec2(kMargin + s * x, kMargin + 0.5 * (kPageH - 2 * kMargin - s * kPx) + s * y);
}

struct PlotRun {
  std::string svg, hpgl, svgRaw, linesJson, statsJson, svg2;
};

class PlotOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Its own folder: CTest runs each test of the suite as a process of its own, in parallel.
    tmp_ = new TempDir;
    dir_ = new std::filesystem::path(tmp_->path());
    const std::string scene = sourcePath("scenes/dinner/dinner.json"), d = dir_->string();
    const std::vector<std::string> common{"render", scene, "--plot", "--page", "a4", "--quiet"};
    auto render = [&](std::vector<std::string> extra) {
      std::vector<std::string> args = common;
      args.insert(args.end(), extra.begin(), extra.end());
      const RunResult r = runSilimp(args);
      EXPECT_EQ(r.status, 0) << r.err;
    };
    render({"-o", d + "/d.svg", "--lines-json", d + "/lines.json", "--plot-stats-json", d + "/stats.json", "--threads",
            "1"});
    render({"-o", d + "/d2.svg", "--threads", "2"});
    render({"-o", d + "/d.hpgl"});
    render({"-o", d + "/raw.svg", "--no-plot-optimise"});
    run_ = new PlotRun{readFile(d + "/d.svg"),      readFile(d + "/d.hpgl"),     readFile(d + "/raw.svg"),
                       readFile(d + "/lines.json"), readFile(d + "/stats.json"), readFile(d + "/d2.svg")};
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
    delete tmp_;
  }
  static TempDir* tmp_;
  static std::filesystem::path* dir_;
  static PlotRun* run_;
};
TempDir* PlotOutput::tmp_ = nullptr;
std::filesystem::path* PlotOutput::dir_ = nullptr;
PlotRun* PlotOutput::run_ = nullptr;

TEST_F(PlotOutput, EveryPathStaysInsideTheMargins) {
  const PlotFile svg = readSvgPlot(run_->svg);
  EXPECT_DOUBLE_EQ(svg.widthMm, kPageW);
  EXPECT_DOUBLE_EQ(svg.heightMm, kPageH);
  std::size_t points = 0;
  for (const PlotLayer& l : svg.layers)
    for (const Polyline& p : l.paths)
      for (const Vec2& q : p) {
        ++points;
        ASSERT_GE(q.minCoeff(), kMargin - 1e-3);
        ASSERT_LE(q.x(), kPageW - kMargin + 1e-3);
        ASSERT_LE(q.y(), kPageH - kMargin + 1e-3);
      }
  EXPECT_GT(points, 10000u);
  const HpglPlot h = readHpgl(run_->hpgl, kPageH);
  for (const auto& [pen, paths] : h.byPen)
    for (const Polyline& p : paths)
      for (const Vec2& q : p) {
        ASSERT_GE(q.minCoeff(), kMargin - 0.0125);
        ASSERT_LE(q.x(), kPageW - kMargin + 0.0125);
        ASSERT_LE(q.y(), kPageH - kMargin + 0.0125);
      }
}

// Pen per stroke kind by default (docs/plotting.md).
int defaultPen(const std::string& kind) {
  if (kind == "silhouette" || kind == "boundary" || kind == "crease") return 1;
  if (kind == "orthocline") return 3;
  return 2;
}

TEST_F(PlotOutput, LayersArePensAndHoldTheirKindsLines) {
  const PlotFile svg = readSvgPlot(run_->svg);
  const json lines = json::parse(run_->linesJson);
  // The visible lines of each pen, on the page.
  std::map<int, SegmentIndex> lineIndex;
  std::map<int, std::vector<Polyline>> linesOf;
  for (const json& s : lines["strokes"]) {
    Polyline p;
    for (const json& q : s["points2d"]) p.push_back(toPage(q[0], q[1]));
    const int pen = defaultPen(s["type"]);
    lineIndex.try_emplace(pen, 0.5).first->second.add(p);
    linesOf[pen].push_back(p);
  }
  ASSERT_GE(svg.layers.size(), 3u);
  const std::map<int, std::pair<std::string, double>> pens{
      {1, {"#000000", 0.5}}, {2, {"#000000", 0.3}}, {3, {"#4d4d4d", 0.3}}};
  std::map<int, SegmentIndex> inkOf;  // per pen: its ink and that of every pen at least as wide
  for (const PlotLayer& l : svg.layers) {
    ASSERT_TRUE(pens.count(l.pen)) << "pen " << l.pen;
    EXPECT_EQ(l.groupmode, "layer");
    EXPECT_EQ(l.stroke, pens.at(l.pen).first);
    EXPECT_DOUBLE_EQ(l.strokeWidth, pens.at(l.pen).second);
    EXPECT_EQ(l.label.rfind(std::to_string(l.pen) + " pen ", 0), 0u) << l.label;
    // Every stretch of this pen's ink is one of its kinds' lines (within
    // the simplification tolerance and half the pen, for joins).
    std::size_t samples = 0, off = 0;
    for (const Polyline& p : l.paths) {
      for (const Vec2& q : samplePolyline(p, 0.2)) {
        ++samples;
        off += !(lineIndex.at(l.pen).distance(q) <= 0.5 * l.strokeWidth + 0.02 + 1e-3);
      }
      for (const auto& [other, spec] : pens)
        if (spec.second <= pens.at(l.pen).second) inkOf.try_emplace(other, 0.5).first->second.add(p);
    }
    EXPECT_EQ(off, 0u) << "of " << samples << " samples of pen " << l.pen;
  }
  // Every visible line is drawn by its pen, or lies under the ink of a pen
  // as wide or wider (duplicates removed, within twice their tolerance as above);
  // tapered tips, where the pen width falls to nothing, runs shorter than a
  // quarter pixel and specks are not.
  for (const auto& [pen, polylines] : linesOf) {
    double total = 0, missing = 0;
    for (const Polyline& p : polylines)
      for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        const double len = (p[i + 1] - p[i]).norm();
        const Vec2 mid = 0.5 * (p[i] + p[i + 1]);
        total += len;
        if (!(inkOf.at(pen).distance(mid) <= 0.222)) missing += len;
      }
    EXPECT_LT(missing, 0.02 * total) << "pen " << pen << ": " << missing << " of " << total << " mm not drawn";
  }
}

TEST_F(PlotOutput, OptimisationKeepsTheInkAndShortensTravel) {
  const PlotFile raw = readSvgPlot(run_->svgRaw), opt = readSvgPlot(run_->svg);
  // The union of the drawn segments is the same both ways, within the
  // simplification and duplicate tolerances.
  SegmentIndex rawInk(0.5), optInk(0.5);
  for (const PlotLayer& l : raw.layers)
    for (const Polyline& p : l.paths) rawInk.add(p);
  for (const PlotLayer& l : opt.layers)
    for (const Polyline& p : l.paths) optInk.add(p);
  // Cut duplicates lie within their tolerance of kept ink (leftovers
  // shorter than it are dropped too: twice the tolerance), joins (ends
  // closer than the pen's width) within half the pen of the ends they join;
  // specks (paths shorter than the pen is wide after merging) are dropped.
  const json stats = json::parse(run_->statsJson);
  const double simplify = 0.02, duplicate = 0.1, eps = 2e-3;
  double lostMm = 0, rawMm = 0;
  std::size_t added = 0;
  for (const PlotLayer& l : raw.layers)
    for (const Polyline& p : l.paths)
      for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        const double len = (p[i + 1] - p[i]).norm();
        const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
        rawMm += len;
        for (int k = 0; k < n; ++k)
          if (!(optInk.distance(p[i] + ((k + 0.5) / n) * (p[i + 1] - p[i])) <= simplify + 2 * duplicate + eps))
            lostMm += len / n;
      }
  EXPECT_GT(stats["optimisation"]["specks"].get<int>(), 0);
  EXPECT_LE(lostMm, stats["optimisation"]["speck_mm"].get<double>() + 1e-3 * rawMm) << "mm of ink lost";
  for (const PlotLayer& l : opt.layers)
    for (const Polyline& p : l.paths)
      for (const Vec2& q : samplePolyline(p, 0.1))
        added += !(rawInk.distance(q) <= simplify + std::max(duplicate, 0.5 * l.strokeWidth) + eps);
  EXPECT_EQ(added, 0u);

  // The report agrees with the files, and the targets of docs/plotting.md hold.
  auto measure = [](const PlotFile& f, double& down, double& up, std::size_t& paths) {
    down = up = 0;
    paths = 0;
    for (const PlotLayer& l : f.layers) {
      Vec2 at(0, 0);
      for (const Polyline& p : l.paths) {
        down += polylineLength(p);
        up += (p.front() - at).norm();
        at = p.back();
        ++paths;
      }
      up += at.norm();
    }
  };
  double down, up;
  std::size_t paths;
  measure(opt, down, up, paths);
  EXPECT_EQ(stats["after"]["total"]["paths"], paths);
  EXPECT_NEAR(stats["after"]["total"]["down_mm"].get<double>(), down, 1e-3 * down);
  EXPECT_NEAR(stats["after"]["total"]["up_mm"].get<double>(), up, 1e-3 * up);
  double rawDown, rawUp;
  std::size_t rawPaths;
  measure(raw, rawDown, rawUp, rawPaths);
  EXPECT_EQ(stats["before"]["total"]["paths"], rawPaths);
  EXPECT_NEAR(stats["before"]["total"]["up_mm"].get<double>(), rawUp, 1e-3 * rawUp);
  EXPECT_LT(up * 5, rawUp) << "pen-up travel at least 5x shorter";
  EXPECT_LT(paths * 2, rawPaths) << "at least 2x fewer pen lifts";
  EXPECT_LE(down, rawDown + 1e-6) << "no ink added";
}

// The file as the pen draws it: its layers as pens of their width.
std::vector<PenLayer> asPens(const PlotFile& f) {
  std::vector<PenLayer> pens;
  for (const PlotLayer& l : f.layers) {
    PenLayer p;
    p.pen.widthMm = l.strokeWidth;
    p.paths.assign(l.paths.begin(), l.paths.end());
    pens.push_back(std::move(p));
  }
  return pens;
}

TEST_F(PlotOutput, NoStretchIsDrawnOverInkDrawnBefore) {
  // The target: no stretch longer than 0.1 mm within 0.1 mm of ink drawn
  // before it running the same way (docs/plotting.md), in the file's own
  // order. SVG coordinates are rounded to 0.001 mm, which moves a point by
  // up to 0.0007 mm and turns a segment of 0.01 mm or more by up to 4°: a
  // hair of slack in distance, a hair more length, 26° for 30° (a stretch
  // at 30.0° to the ink beside it came out at 29.99° in the file).
  const double tol = 0.1, slack = 0.002;
  EXPECT_LE(test::longestDuplicate(asPens(readSvgPlot(run_->svg)), tol, tol / 20, 26.0, slack), tol + 0.005);
  // The check itself: the drawing as the renderer made it has long ones.
  EXPECT_GT(test::longestDuplicate(asPens(readSvgPlot(run_->svgRaw)), tol, tol / 20, 26.0, slack), 2.0);
}

TEST_F(PlotOutput, SameBytesOnOneAndTwoThreads) { EXPECT_EQ(run_->svg, run_->svg2); }

// HPGL pen-down segments drawn with Cairo at 5 px/mm, as rsvg-convert draws the SVG.
GrayImage rasteriseHpgl(const HpglPlot& h, const PlotFile& svg, int w, int ht) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, ht);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_scale(cr, 5, 5);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const auto& [pen, paths] : h.byPen) {
    double width = 0.3;
    for (const PlotLayer& l : svg.layers)
      if (l.pen == pen) width = l.strokeWidth;
    cairo_set_line_width(cr, width);
    for (const Polyline& p : paths) {
      cairo_move_to(cr, p[0].x(), p[0].y());
      for (std::size_t i = 1; i < p.size(); ++i) cairo_line_to(cr, p[i].x(), p[i].y());
      cairo_stroke(cr);
    }
  }
  cairo_surface_flush(s);
  GrayImage img;
  img.width = w;
  img.height = ht;
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < ht; ++y)
    for (int x = 0; x < w; ++x) img.v.push_back(data[y * stride + 4 * x + 1]);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return img;
}

TEST_F(PlotOutput, HpglParsesAndDrawsTheSvgsPicture) {
  SILIMP_NEED_TOOL("rsvg-convert");
  const HpglPlot h = readHpgl(run_->hpgl, kPageH);
  EXPECT_TRUE(h.initialised);
  EXPECT_TRUE(h.parked);
  const PlotFile svg = readSvgPlot(run_->svg);
  ASSERT_EQ(h.byPen.size(), svg.layers.size());
  for (const PlotLayer& l : svg.layers) EXPECT_EQ(h.byPen.at(l.pen).size(), l.paths.size()) << "pen " << l.pen;

  const std::string png = (*dir_ / "svg.png").string();
  ASSERT_EQ(run("rsvg-convert -d 127 -p 127 '" + (*dir_ / "d.svg").string() + "' -o '" + png + "'"), 0);
  const GrayImage a = readPng(png);
  ASSERT_EQ(a.width, 1050);
  ASSERT_EQ(a.height, 1485);
  const GrayImage b = rasteriseHpgl(h, svg, a.width, a.height);
  std::size_t inkA = 0, inkB = 0, differ = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool pa = a.at(x, y) < 250, pb = b.at(x, y) < 250;
      inkA += pa;
      inkB += pb;
      differ += pa != pb;
    }
  EXPECT_GT(inkA, 50000u);
  EXPECT_LT(differ, 0.03 * inkA) << inkA << " vs " << inkB << " ink pixels";
}

TEST(PlotCli, BadPlotOptionsAreOneLineAndWriteNothing) {
  const std::string scene = sourcePath("scenes/dinner/dinner.json");
  const std::filesystem::path d = scratchDir("plot_cli");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  for (const Case& c : {Case{{"--page", "a9"}, "unknown page"}, Case{{"--pen", "9:0.3"}, "1 to 8"},
                        Case{{"--pen-map", "outline=1"}, "unknown stroke kind"},
                        Case{{"--page-margin", "150"}, "leave no room"}, Case{{"-o", (d / "x.png").string()}, ".hpgl"},
                        Case{{"--plot-stats-json", (d / "p.svg").string()}, "own file"}}) {
    std::vector<std::string> args{"render", scene, "--plot"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    if (std::find(args.begin(), args.end(), "-o") == args.end())
      args.insert(args.end(), {"-o", (d / "p.svg").string()});
    const RunResult r = runSilimp(args);
    EXPECT_EQ(r.status, 2) << c.says;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(d)) << c.says;
  }
}

}  // namespace
}  // namespace silimp::test
