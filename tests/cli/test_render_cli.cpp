// `silimp render` as a user meets it: the asked picture size in every
// format, --lines-json beside the picture, byte-identical output on 1 and 2
// threads, no output (nor temporary) after SIGINT/SIGTERM, and bad input
// answered with one line, exit status 2 and nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <thread>

#include "support/test_support.hpp"

extern char** environ;

namespace silimp::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string scenePath(const std::string& rel) { return sourcePath("scenes/" + rel); }

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// Everything in the folder except `keep`.
std::vector<std::string> othersIn(const std::string& dir, const std::vector<std::string>& keep = {}) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) out.push_back(name);
  }
  return out;
}

// The small dinner render used for determinism (a few hundred strokes).
std::vector<std::string> smallDinner(const std::string& out, const std::string& lines, int threads, int seed) {
  return {"render",
          scenePath("dinner/dinner.json"),
          "-o",
          out,
          "--lines-json",
          lines,
          "--width",
          "200",
          "--height",
          "160",
          "--isoclines",
          "250",
          "--orthoclines",
          "250",
          "--curvature",
          "60",
          "--seed",
          std::to_string(seed),
          "--threads",
          std::to_string(threads),
          "--quiet"};
}

TEST(RenderCli, EachFormatHasTheAskedSize) {
  TempDir t;
  for (const char* ext : {"svg", "pdf", "png"}) {
    SCOPED_TRACE(ext);
    const std::string out = t.file(std::string("glass.") + ext);
    const RunResult r = runSilimp({"render", scenePath("wineglass/wineglass.json"), "-o", out, "--width", "150",
                                   "--height", "110", "--isoclines", "100", "--orthoclines", "100", "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << "--quiet: " << r.err;
    const std::string bytes = slurp(out);
    if (std::string(ext) == "svg") {
      EXPECT_NE(bytes.find("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"150\" height=\"110\""),
                std::string::npos);
    } else if (std::string(ext) == "pdf") {
      EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u);
      EXPECT_NE(bytes.find("/MediaBox [ 0 0 150 110 ]"), std::string::npos);
    } else {
      EXPECT_EQ(pngSize(out), std::make_pair(150, 110));
    }
  }
  // Only the three pictures: no temporaries left.
  EXPECT_EQ(othersIn(t.path(), {"glass.svg", "glass.pdf", "glass.png"}), std::vector<std::string>{});
}

TEST(RenderCli, SummaryAndLinesJsonBesideThePicture) {
  TempDir t;
  const std::string svg = t.file("glass.svg"), js = t.file("glass.json");
  const RunResult r = runSilimp({"render", scenePath("wineglass/wineglass.json"), "-o", svg, "--lines-json", js,
                                 "--width", "160", "--height", "200", "--isoclines", "120", "--orthoclines", "120"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;  // not a terminal: no progress bar, one summary line
  EXPECT_NE(r.err.find("glass.svg (160x200)"), std::string::npos) << r.err;
  const json j = json::parse(slurp(js));
  EXPECT_EQ(j["view"]["projection"], "orthographic");  // the scene's camera
  ASSERT_GT(j["strokes"].size(), 10u);
  for (const json& s : j["strokes"]) {
    EXPECT_EQ(s["object"], 0);
    EXPECT_EQ(s["face"], 0);  // the glass is one surface
    for (const json& p : s["points2d"]) {
      EXPECT_GE(p[0].get<double>(), 0.0);
      EXPECT_LE(p[0].get<double>(), 160.0);
      EXPECT_GE(p[1].get<double>(), 0.0);
      EXPECT_LE(p[1].get<double>(), 200.0);
    }
  }
}

// --camera takes the scene JSON's words and their short forms, the same projection either way.
TEST(RenderCli, CameraTakesTheSceneWordsAndTheShortForms) {
  TempDir t;
  auto render = [&](const std::string& camera, const std::string& name) {
    return runSilimp({"render", scenePath("wineglass/wineglass.json"), "-o", t.file(name + ".svg"), "--lines-json",
                      t.file(name + ".json"), "--camera", camera, "--width", "80", "--height", "100", "--isoclines",
                      "40", "--orthoclines", "40", "--quiet"});
  };
  for (const auto& [word, shortForm] : {std::pair{"perspective", "persp"}, std::pair{"orthographic", "ortho"}}) {
    SCOPED_TRACE(word);
    ASSERT_EQ(render(word, word).status, 0);
    ASSERT_EQ(render(shortForm, shortForm).status, 0);
    EXPECT_EQ(json::parse(slurp(t.file(std::string(word) + ".json")))["view"]["projection"], word);
    EXPECT_TRUE(slurp(t.file(std::string(word) + ".svg")) == slurp(t.file(std::string(shortForm) + ".svg")));
  }
  const RunResult bad = render("fisheye", "bad");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--camera"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(t.file("bad.svg")));
}

// Kinds that are off write no group: every <g> holds a path.
TEST(RenderCli, NoEmptyGroups) {
  TempDir t;
  const std::string svg = t.file("outline.svg");
  const RunResult r = runSilimp({"render", scenePath("wineglass/wineglass.json"), "-o", svg, "--kinds", "silhouette",
                                 "--width", "80", "--height", "100", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string s = slurp(svg);
  int groups = 0;
  for (std::size_t at = s.find("<g "); at != std::string::npos; at = s.find("<g ", at + 1)) {
    ++groups;
    const std::size_t end = s.find("</g>", at);
    ASSERT_NE(end, std::string::npos);
    EXPECT_NE(s.substr(at, end - at).find("<path"), std::string::npos) << s.substr(at, 80);
  }
  EXPECT_EQ(groups, 1) << s.substr(0, 600);  // the silhouettes only
}

// The text of group `id` in an SVG ("" when it has none).
std::string svgGroup(const std::string& svg, const std::string& id) {
  const std::size_t at = svg.find("<g id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  return svg.substr(at, svg.find("</g>", at) - at);
}
int occurrences(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// Colours: the background (or none), a kind's colour, and with --colors
// file each object's colour from the scene JSON on its own lines only; a
// kind whose colour is given keeps it.
TEST(RenderCli, ColoursOfTheBackgroundKindsAndObjects) {
  TempDir t;
  const std::string scene = t.write("two.json", R"({"objects": [
      {"name": "ball", "surface": {"type": "sphere", "radius": 1}, "color": "#ff8000"},
      {"name": "ring", "surface": {"type": "torus", "center": [2.6, 0, 0], "major": 0.9, "minor": 0.3}}],
    "style": {"isoclines": 300, "orthoclines": 0, "color_source": "file"}})");
  const std::string svg = t.file("c.svg"), png = t.file("c.png");
  const RunResult r = runSilimp({"render", scene, "-o", svg, "--background", "none", "--color", "silhouette=#00ff00",
                                 "--width", "240", "--height", "120", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string s = slurp(svg);
  EXPECT_EQ(s.find("<rect"), std::string::npos);
  const std::string silhouettes = svgGroup(s, "silhouette"), isoclines = svgGroup(s, "isocline");
  EXPECT_NE(silhouettes.find("stroke=\"#00ff00\""), std::string::npos) << silhouettes.substr(0, 200);
  EXPECT_EQ(silhouettes.find("#ff8000"), std::string::npos);
  // The ball's isoclines in its colour, the ring's (no colour) in the group's.
  const int paths = occurrences(isoclines, "<path"), orange = occurrences(isoclines, "fill=\"#ff8000\"");
  EXPECT_GT(orange, 0);
  EXPECT_LT(orange, paths);

  const RunResult ink = runSilimp({"render", scene, "-o", svg, "--colors", "ink", "--background", "#102030", "--width",
                                   "240", "--height", "120", "--quiet"});
  ASSERT_EQ(ink.status, 0) << ink.err;
  const std::string s2 = slurp(svg);
  EXPECT_NE(s2.find("<rect width=\"240\" height=\"120\" fill=\"#102030\"/>"), std::string::npos);
  EXPECT_EQ(s2.find("#ff8000"), std::string::npos);

  for (const char* bad : {"--background=white", "--color=outline=#000000", "--color=crease=#12345", "--colors=paint"}) {
    const RunResult b = runSilimp({"render", scene, "-o", png, bad, "--quiet"});
    EXPECT_EQ(b.status, 2) << bad << ": " << b.err;
    EXPECT_EQ(lines(b.err), 1) << b.err;
    EXPECT_FALSE(fs::exists(png)) << bad;
  }
}

// --colors file on a STEP file: every line takes a colour the file's
// COLOUR_RGB entries give (read here from the text, not through OCCT).
TEST(RenderCli, FileColoursComeFromTheStepFile) {
  SILIMP_NEED_SHARED_DATA();
  const std::string step = sharedData("cad/step/trj2_io1-ca-214.stp");
  std::set<std::string> given;
  const std::string text = slurp(step);
  for (std::size_t at = text.find("COLOUR_RGB("); at != std::string::npos; at = text.find("COLOUR_RGB(", at + 1)) {
    double c[3];
    const std::size_t comma = text.find(',', at);
    ASSERT_EQ(std::sscanf(text.c_str() + comma + 1, "%lf,%lf,%lf", &c[0], &c[1], &c[2]), 3);
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x", int(std::lround(c[0] * 255)), int(std::lround(c[1] * 255)),
                  int(std::lround(c[2] * 255)));
    given.insert(hex);
  }
  ASSERT_FALSE(given.empty());
  TempDir t;
  const std::string svg = t.file("trj2.svg");
  const RunResult r = runSilimp({"render", step, "-o", svg, "--colors", "file", "--width", "200", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string s = slurp(svg);
  std::set<std::string> used;
  int paths = 0;
  for (std::size_t at = s.find("<path"); at != std::string::npos; at = s.find("<path", at + 1)) {
    ++paths;
    const std::string path = s.substr(at, s.find("/>", at) - at);
    for (const char* attr : {" fill=\"", " stroke=\""})
      if (const std::size_t c = path.find(attr); c != std::string::npos)
        used.insert(path.substr(c + std::strlen(attr), 7));
  }
  ASSERT_GT(paths, 0);
  EXPECT_GE(used.size(), 2u);
  for (const std::string& c : used) EXPECT_TRUE(given.count(c)) << c << " is not a colour of the file";
}

// One side alone: the other follows the framed scene, so the drawing keeps
// the camera's margin on all four sides and reaches it on one axis; either
// side alone gives the same proportions.
TEST(RenderCli, OneSideAloneKeepsTheFramedProportions) {
  TempDir t;
  const double margin = 0.05;  // CameraSpec's default, which the scene keeps
  auto render = [&](const char* side, const char* pixels, const std::string& name) {
    const RunResult r =
        runSilimp({"render", scenePath("wineglass/wineglass.json"), "-o", t.file(name + ".svg"), "--lines-json",
                   t.file(name + ".json"), side, pixels, "--isoclines", "0", "--orthoclines", "0", "--quiet"});
    EXPECT_EQ(r.status, 0) << r.err;
    return json::parse(slurp(t.file(name + ".json")));
  };
  const json byWidth = render("--width", "300", "w"), byHeight = render("--height", "300", "h");
  const double w1 = byWidth["view"]["width"], h1 = byWidth["view"]["height"];
  const double w2 = byHeight["view"]["width"], h2 = byHeight["view"]["height"];
  EXPECT_EQ(w1, 300);
  EXPECT_EQ(h2, 300);
  EXPECT_GT(h1, 1.2 * w1);             // a wine glass stands tall
  EXPECT_NEAR(w2, h2 * w1 / h1, 1.5);  // each side rounded to a pixel
  for (const json* j : {&byWidth, &byHeight}) {
    const double w = (*j)["view"]["width"], h = (*j)["view"]["height"];
    double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
    for (const json& s : (*j)["strokes"])
      for (const json& p : s["points2d"]) {
        x0 = std::min(x0, p[0].get<double>());
        x1 = std::max(x1, p[0].get<double>());
        y0 = std::min(y0, p[1].get<double>());
        y1 = std::max(y1, p[1].get<double>());
      }
    ASSERT_LT(x0, x1);
    EXPECT_GE(x0, margin * w - 1.0);
    EXPECT_LE(x1, (1 - margin) * w + 1.0);
    EXPECT_GE(y0, margin * h - 1.0);
    EXPECT_LE(y1, (1 - margin) * h + 1.0);
    // Filled to the margin on one axis or the other.
    EXPECT_LT(std::min(x0 - margin * w, y0 - margin * h), 0.02 * std::max(w, h)) << x0 << " " << y0;
  }
}

TEST(RenderCli, SameSeedSameBytesOnOneAndTwoThreads) {
  TempDir t;
  const RunResult a = runSilimp(smallDinner(t.file("a.svg"), t.file("a.json"), 1, 7));
  ASSERT_EQ(a.status, 0) << a.err;
  const RunResult b = runSilimp(smallDinner(t.file("b.svg"), t.file("b.json"), 2, 7));
  ASSERT_EQ(b.status, 0) << b.err;
  const std::string svgA = slurp(t.file("a.svg")), jsA = slurp(t.file("a.json"));
  ASSERT_GT(svgA.size(), 1000u);
  EXPECT_TRUE(svgA == slurp(t.file("b.svg"))) << "SVG differs between 1 and 2 threads";
  EXPECT_TRUE(jsA == slurp(t.file("b.json"))) << "lines JSON differs between 1 and 2 threads";
  // The seed matters (so equality above is not for want of randomness).
  const RunResult c = runSilimp(smallDinner(t.file("c.svg"), t.file("c.json"), 2, 8));
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_FALSE(jsA == slurp(t.file("c.json"))) << "--seed has no effect";
}

enum class When { Computing, Writing };
struct Kill {
  const char* name;
  int signal;
  When when;
};

class RenderKilled : public ::testing::TestWithParam<Kill> {};

// Killed while computing (after 0.3 s of a render that takes seconds) or
// as soon as the picture's temporary appears (the PDF of tens of thousands
// of strokes takes ~0.5 s to write): no output, no temporary, and an older
// picture of the same name is left as it was.
TEST_P(RenderKilled, LeavesNoOutputNorTemporary) {
  TempDir t;
  const std::string pdf = t.file("dinner.pdf"), js = t.file("dinner.json");
  const bool writing = GetParam().when == When::Writing;
  if (writing) std::ofstream(pdf) << "older picture";
  const std::string err = t.file("err.txt");
  Spawned s = spawnSilimp({"render", scenePath("dinner/dinner.json"), "-o", pdf, "--lines-json", js, "--isoclines",
                           writing ? "30000" : "60000", "--orthoclines", writing ? "30000" : "60000", "--width", "512",
                           "--height", "512", "--threads", "2", "--quiet"},
                          err);
  ASSERT_GT(s.pid, 0);
  const auto start = std::chrono::steady_clock::now();
  bool sawTemporary = false;
  while (stillRunning(s)) {
    if (writing) {
      for (const std::string& name : othersIn(t.path()))
        if (name.rfind(".dinner.tmp-", 0) == 0 && name.size() > 4 && name.substr(name.size() - 4) == ".pdf")
          sawTemporary = true;
      if (sawTemporary) break;
    } else if (std::chrono::steady_clock::now() - start > std::chrono::milliseconds(300)) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_FALSE(s.finishedEarly) << "the render ended (status " << s.status
                                << ") before it could be interrupted: " << slurp(err);
  signalAndWait(s, GetParam().signal);
  EXPECT_EQ(s.status, 128 + GetParam().signal) << slurp(err);
  EXPECT_FALSE(fs::exists(js));
  if (writing) {
    EXPECT_TRUE(sawTemporary);
    EXPECT_EQ(slurp(pdf), "older picture");
    EXPECT_EQ(othersIn(t.path(), {"dinner.pdf", "err.txt"}), std::vector<std::string>{});
  } else {
    EXPECT_EQ(othersIn(t.path(), {"err.txt"}), std::vector<std::string>{});
  }
}

INSTANTIATE_TEST_SUITE_P(All, RenderKilled,
                         ::testing::Values(Kill{"sigint_computing", SIGINT, When::Computing},
                                           Kill{"sigterm_computing", SIGTERM, When::Computing},
                                           Kill{"sigint_writing", SIGINT, When::Writing},
                                           Kill{"sigterm_writing", SIGTERM, When::Writing}),
                         [](const auto& info) { return std::string(info.param.name); });

struct BadRender {
  const char* name;
  std::vector<std::string> args;  // "@x": the temp file x; "%scene": the wine glass scene
  const char* expect;             // in the one line on stderr
  const char* output;             // the picture the command was asked for
};

class RenderBadInput : public ::testing::TestWithParam<BadRender> {};

TEST_P(RenderBadInput, OneLineStatusTwoNothingWritten) {
  TempDir t;
  t.write("broken.json", "{\"objects\": [{\"file\": ");
  t.write("noobjects.json", "{\"objects\": []}");
  std::vector<std::string> args{"render"};
  for (const std::string& a : GetParam().args)
    args.push_back(a == "%scene" ? scenePath("wineglass/wineglass.json") : a[0] == '@' ? t.file(a.substr(1)) : a);
  if (std::find(args.begin(), args.end(), "--lines-json") == args.end())
    args.insert(args.end(), {"--lines-json", t.file("lines.json")});
  args.insert(args.end(), {"--width", "64", "--height", "64", "--quiet"});
  const std::vector<std::string> before = othersIn(t.path());
  const RunResult r = runSilimp(args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("silimp: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(GetParam().expect), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(t.file(GetParam().output)));
  EXPECT_EQ(othersIn(t.path()), before) << "files appeared";
}

INSTANTIATE_TEST_SUITE_P(
    All, RenderBadInput,
    ::testing::Values(
        BadRender{"missing", {"@nothing.json", "-o", "@a.svg"}, "nothing.json", "a.svg"},
        BadRender{"brokenjson", {"@broken.json", "-o", "@a.svg"}, "broken.json", "a.svg"},
        BadRender{"noobjects", {"@noobjects.json", "-o", "@a.png"}, "noobjects.json", "a.png"},
        BadRender{"camera", {"%scene", "-o", "@a.svg", "--camera", "foo"}, "--camera", "a.svg"},
        BadRender{"zerodir", {"%scene", "-o", "@a.svg", "--dir", "0,0,0"}, "--dir", "a.svg"},
        BadRender{"shortdir", {"%scene", "-o", "@a.svg", "--dir", "1,2"}, "--dir", "a.svg"},
        BadRender{"bmp", {"%scene", "-o", "@a.bmp"}, "a.bmp", "a.bmp"},
        BadRender{"kinds", {"%scene", "-o", "@a.svg", "--kinds", "silhouette,hatching"}, "hatching", "a.svg"},
        BadRender{"threads", {"%scene", "-o", "@a.svg", "--threads", "-1"}, "--threads", "a.svg"},
        BadRender{"samepath", {"%scene", "-o", "@a.svg", "--lines-json", "@a.svg"}, "picture's own file", "a.svg"},
        BadRender{
            "samepathdots", {"%scene", "-o", "@a.svg", "--lines-json", "@sub/../a.svg"}, "picture's own file", "a.svg"},
        BadRender{
            "lengthword", {"%scene", "-o", "@a.svg", "--length", "abc"}, "--length: \"abc\" is not a number", "a.svg"},
        BadRender{"seedminus", {"%scene", "-o", "@a.svg", "--seed", "-3"}, "--seed: -3 is not in the range", "a.svg"},
        // The picture could be written, the lines JSON cannot: neither is.
        BadRender{"linesdir",
                  {"%scene", "-o", "@a.svg", "--lines-json", "/nonexistent/l.json"},
                  "/nonexistent/l.json",
                  "a.svg"}),
    [](const auto& info) { return std::string(info.param.name); });

// A failed render leaves an existing picture (and lines JSON) untouched.
TEST(RenderCli, FailureKeepsTheExistingOutput) {
  TempDir t;
  const std::string svg = t.write("a.svg", "old picture"), js = t.write("a.json", "old lines");
  t.write("broken.json", "{\"objects\": [");
  const RunResult r = runSilimp({"render", t.file("broken.json"), "-o", svg, "--lines-json", js, "--quiet"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(slurp(svg), "old picture");
  EXPECT_EQ(slurp(js), "old lines");
  // The picture's folder is fine but the lines JSON's is not.
  const RunResult q = runSilimp({"render", scenePath("wineglass/wineglass.json"), "-o", svg, "--lines-json",
                                 t.file("no/such/dir/l.json"), "--width", "64", "--height", "64", "--quiet"});
  EXPECT_EQ(q.status, 2) << q.err;
  EXPECT_EQ(slurp(svg), "old picture");
  EXPECT_EQ(othersIn(t.path(), {"a.svg", "a.json", "broken.json"}), std::vector<std::string>{});
}

}  // namespace
}  // namespace silimp::test

namespace silimp::test {
namespace {

// A file read only in part (hammer.iges cut at 90%: the file says 651
// entities and 45 faces) says so in one warning line, in info --json and in
// the render summary; --strict makes it exit status 2 with nothing written.
TEST(RenderCli, PartialReadWarnsAndStrictRefuses) {
  SILIMP_NEED_SHARED_DATA();
  TempDir t;
  const std::string whole = slurp(sharedData("cad/iges/hammer.iges"));
  const std::string cut = t.write("cut.iges", whole.substr(0, whole.size() * 9 / 10));
  const RunResult full = runSilimp({"info", sharedData("cad/iges/hammer.iges"), "--json"});
  ASSERT_EQ(full.status, 0) << full.err;
  EXPECT_TRUE(full.err.empty()) << full.err;
  EXPECT_TRUE(json::parse(full.out)["read_in_part"].empty());

  const RunResult info = runSilimp({"info", cut, "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(lines(info.err), 1) << info.err;
  EXPECT_EQ(info.err.rfind("silimp: warning: " + cut + ": read only in part: the file ends early", 0), 0u) << info.err;
  const json j = json::parse(info.out);
  ASSERT_EQ(j["read_in_part"].size(), 1u);
  EXPECT_NE(j["read_in_part"][0].get<std::string>().find(" of 45 faces could not be read"), std::string::npos) << j;
  EXPECT_LT(j["faces"].get<int>(), 45);

  const std::string svg = t.file("cut.svg");
  const RunResult render = runSilimp({"render", cut, "-o", svg, "--width", "64", "--height", "64"});
  ASSERT_EQ(render.status, 0) << render.err;
  EXPECT_NE(render.err.find("silimp: warning: " + cut + ": read only in part"), std::string::npos) << render.err;
  EXPECT_NE(render.err.find("input read only in part"), std::string::npos) << render.err;
  EXPECT_TRUE(fs::exists(svg));

  const std::string strictSvg = t.file("strict.svg");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"info", cut, "--strict"}, {"render", cut, "-o", strictSvg, "--strict", "--quiet"}}) {
    const RunResult r = runSilimp(args);
    EXPECT_EQ(r.status, 2) << args[0];
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("silimp: " + cut + ": read only in part: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("(--strict)"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(strictSvg));
}

// A mesh with a face that repeats a vertex reads in part the same way.
TEST(RenderCli, MeshReadInPartWarnsAndStrictRefuses) {
  TempDir t;
  const std::string obj = t.write("deg.obj",
                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 0 0\n"
                                  "f 1 2 3\nf 1 2 4\nf 2 5 4\nf 1 3 4\nf 2 3 4\n");
  const std::string line = obj + ": read only in part: dropped 1 of 5 faces (1 repeats a vertex)";
  const RunResult info = runSilimp({"info", obj, "--json"});
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(info.err, "silimp: warning: " + line + "\n");
  EXPECT_EQ(json::parse(info.out)["read_in_part"], json::array({line}));
  const std::string svg = t.file("deg.svg");
  const RunResult render = runSilimp({"render", obj, "-o", svg, "--width", "64", "--height", "64"});
  ASSERT_EQ(render.status, 0) << render.err;
  EXPECT_NE(render.err.find("input read only in part"), std::string::npos) << render.err;
  const std::string strictSvg = t.file("strict.svg");
  const RunResult strict = runSilimp({"render", obj, "-o", strictSvg, "--strict", "--quiet"});
  EXPECT_EQ(strict.status, 2);
  EXPECT_EQ(strict.err, "silimp: " + line + " (--strict)\n");
  EXPECT_FALSE(fs::exists(strictSvg));
}

// SIGKILL cannot be caught: it leaves the hidden temporary (named with the
// process's id) but never a partial picture under the target name; the next
// run writing that name removes the leftover. A live writer's temporary is
// not touched.
TEST(RenderCli, KilledRunsTemporaryIsRemovedByTheNextRun) {
  TempDir t;
  const std::string pdf = t.file("dinner.pdf"), err = t.file("err.txt");
  std::ofstream(pdf) << "older picture";
  const std::string live = ".dinner.tmp-" + std::to_string(::getpid()) + "-0.pdf";
  std::ofstream(t.file(live)) << "a live writer's";
  Spawned s = spawnSilimp({"render", scenePath("dinner/dinner.json"), "-o", pdf, "--isoclines", "30000",
                           "--orthoclines", "30000", "--width", "512", "--height", "512", "--quiet"},
                          err);
  ASSERT_GT(s.pid, 0);
  const std::string mine = ".dinner.tmp-" + std::to_string(s.pid) + "-";
  bool sawTemporary = false;
  while (!sawTemporary && stillRunning(s)) {
    for (const std::string& name : othersIn(t.path())) sawTemporary = sawTemporary || name.rfind(mine, 0) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_FALSE(s.finishedEarly) << "the render ended before it could be killed: " << slurp(err);
  signalAndWait(s, SIGKILL);
  EXPECT_EQ(s.status, 128 + SIGKILL);
  EXPECT_EQ(slurp(pdf), "older picture");
  std::vector<std::string> left = othersIn(t.path(), {"dinner.pdf", "err.txt", live});
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].rfind(mine, 0), 0u) << left[0];

  const RunResult again = runSilimp(
      {"render", scenePath("wineglass/wineglass.json"), "-o", pdf, "--width", "64", "--height", "64", "--quiet"});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(pdf).rfind("%PDF", 0), 0u);
  EXPECT_EQ(othersIn(t.path(), {"dinner.pdf", "err.txt", live}), std::vector<std::string>{});
  EXPECT_EQ(slurp(t.file(live)), "a live writer's");
}

// Two renders to one picture at once: it ends as the whole of one of them.
TEST(RenderCli, ConcurrentRendersLeaveOneCompleteFile) {
  TempDir t;
  const auto args = [&](const std::string& out, int seed) {
    return std::vector<std::string>{"render",      scenePath("dinner/dinner.json"),
                                    "-o",          out,
                                    "--width",     "300",
                                    "--height",    "240",
                                    "--isoclines", "3000",
                                    "--seed",      std::to_string(seed),
                                    "--threads",   "1",
                                    "--quiet"};
  };
  std::vector<std::string> alone;
  for (int seed : {1, 2}) {
    const std::string out = t.file("alone" + std::to_string(seed) + ".svg");
    ASSERT_EQ(runSilimp(args(out, seed)).status, 0);
    alone.push_back(slurp(out));
  }
  ASSERT_NE(alone[0], alone[1]);
  const std::string shared = t.file("shared.svg");
  for (int round = 0; round < 3; ++round) {
    Spawned a = spawnSilimp(args(shared, 1), t.file("a.txt")), b = spawnSilimp(args(shared, 2), t.file("b.txt"));
    ASSERT_GT(a.pid, 0);
    ASSERT_GT(b.pid, 0);
    while (stillRunning(a)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    while (stillRunning(b)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(a.status, 0) << slurp(t.file("a.txt"));
    EXPECT_EQ(b.status, 0) << slurp(t.file("b.txt"));
    const std::string got = slurp(shared);
    EXPECT_TRUE(got == alone[0] || got == alone[1]) << "round " << round << ": a mix of " << got.size() << " bytes";
    EXPECT_EQ(othersIn(t.path(), {"alone1.svg", "alone2.svg", "shared.svg", "a.txt", "b.txt"}),
              std::vector<std::string>{});
  }
}

// Requests too large for --max-memory end with one line and status 2, and
// write nothing: 2x10^7 seeds, a 16384^2 picture with a 32768^2 depth buffer.
TEST(RenderCli, RequestsOverTheMemoryBoundEndWithAnError) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "sanitizer builds set no address-space bound (their shadow memory needs terabytes)";
#endif
  TempDir t;
  const std::string svg = t.file("a.svg");
  const RunResult seeds =
      runSilimp({"render", scenePath("wineglass/wineglass.json"), "-o", svg, "--isoclines", "10000000", "--orthoclines",
                 "10000000", "--width", "256", "--height", "256", "--max-memory", "1G", "--quiet"});
  EXPECT_EQ(seeds.status, 2) << seeds.err;
  EXPECT_EQ(lines(seeds.err), 1) << seeds.err;
  EXPECT_NE(seeds.err.find("out of memory: this needs more than --max-memory allows (1.0 GiB)"), std::string::npos)
      << seeds.err;
  const RunResult big = runSilimp(
      {"render", scenePath("wineglass/wineglass.json"), "-o", svg, "--width", "16384", "--height", "16384", "--quiet"});
  EXPECT_EQ(big.status, 2) << big.err;
  EXPECT_NE(big.err.find("lower --buffer-scale"), std::string::npos) << big.err;
  EXPECT_EQ(othersIn(t.path()), std::vector<std::string>{});
  const RunResult word =
      runSilimp({"render", scenePath("wineglass/wineglass.json"), "-o", svg, "--max-memory", "lots"});
  EXPECT_EQ(word.status, 2);
  EXPECT_NE(word.err.find("\"lots\" is not a size"), std::string::npos) << word.err;
}
// A face trimmed by a polygon of 10^7 points (a 220 MB surface file): under a
// 2 GiB bound it ends with the one out-of-memory line and writes nothing, or,
// should it ever fit, draws the trim's outline. Either way no crash and no
// OOM killer.
TEST(RenderCli, ATrimOfTenMillionPointsStaysWithinTheMemoryBound) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "sanitizer builds set no address-space bound (their shadow memory needs terabytes)";
#endif
  TempDir t;
  const std::string input = t.file("trim.surfaces.json"), svg = t.file("trim.svg");
  {
    std::FILE* f = std::fopen(input.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(
        "{\"format\": \"silimp-surfaces\", \"version\": 1, \"faces\": [{\"degree\": [1, 1], "
        "\"knots\": [[0, 0, 1, 1], [0, 0, 1, 1]], \"poles\": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]], "
        "\"trim\": [{\"polygon\": [",
        f);
    const int n = 10000000;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, r = 0.4 + 0.05 * std::sin(50 * a);
      std::fprintf(f, "%s[%.7f, %.7f]", i ? ", " : "", 0.5 + r * std::cos(a), 0.5 + r * std::sin(a));
    }
    std::fputs("]}]}]}\n", f);
    ASSERT_EQ(std::fclose(f), 0);
  }
  const RunResult r = runSilimp({"render", input, "-o", svg, "--max-memory", "2G", "--quiet"});
  if (r.status == 0) {
    EXPECT_NE(slurp(svg).find("<g id=\"boundary\""), std::string::npos);
  } else {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("out of memory: this needs more than --max-memory allows (2.0 GiB)"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(svg));
  }
  fs::remove(input);
  EXPECT_EQ(othersIn(t.path()), std::vector<std::string>{});
}

// Feature lines reach every output: an ellipsoid (semi-axes 3, 2, 1) has a
// ridge along its sharpest principal ellipse, and valleys seen from inside
// (reversed); a torus seen obliquely has suggestive contours by its hole.
TEST(RenderCli, FeatureLinesInEveryOutput) {
  TempDir t;
  t.write("ellipsoid.json", R"({"faces": [{"type": "sphere", "radius": 1}]})");
  t.write("inside.json", R"({"faces": [{"type": "sphere", "radius": 1, "reversed": true}]})");
  t.write("torus.json", R"({"faces": [{"type": "torus", "center": [0, 0, 0], "major": 1.5, "minor": 0.5}]})");
  const std::string scene = t.write("scene.json", R"({"objects": [
    {"file": "ellipsoid.json", "transform": {"scale": [3, 2, 1]}},
    {"file": "inside.json", "transform": {"scale": [3, 2, 1], "translate": [0, -6, 0]}},
    {"file": "torus.json", "transform": {"translate": [0, 5, 0]}}],
    "camera": {"projection": "orthographic", "direction": [0.3, 1.0, -0.6], "up": [0, 0, 1]}})");
  const std::set<std::string> kinds{"suggestive", "ridge", "valley"};
  for (const char* ext : {"svg", "pdf", "png"}) {
    SCOPED_TRACE(ext);
    const std::string out = t.file(std::string("features.") + ext),
                      js = t.file(std::string("features-") + ext + ".json");
    const RunResult r =
        runSilimp({"render", scene, "-o", out, "--lines-json", js, "--kinds", "silhouette,suggestive,ridge,valley",
                   "--hidden", "dashed", "--width", "300", "--height", "200", "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::set<std::string> types;
    const json lines = json::parse(slurp(js));
    for (const json& s : lines["strokes"]) types.insert(s["type"].get<std::string>());
    for (const std::string& k : kinds) EXPECT_TRUE(types.count(k)) << k;
    const std::string bytes = slurp(out);
    if (std::string(ext) == "svg") {
      for (const std::string& k : kinds) EXPECT_NE(bytes.find("<g id=\"" + k + "\""), std::string::npos) << k;
    } else if (std::string(ext) == "pdf") {
      EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u);
    } else {
      EXPECT_EQ(pngSize(out), std::make_pair(300, 200));
    }
  }
  // The same bytes on one and two threads.
  std::string svg[2];
  for (int threads : {1, 2}) {
    const std::string out = t.file("threads-" + std::to_string(threads) + ".svg");
    const RunResult r =
        runSilimp({"render", scene, "-o", out, "--kinds", "silhouette,suggestive,ridge,valley", "--threads",
                   std::to_string(threads), "--width", "300", "--height", "200", "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
    svg[threads - 1] = slurp(out);
  }
  EXPECT_EQ(svg[0], svg[1]);
}

}  // namespace
}  // namespace silimp::test
