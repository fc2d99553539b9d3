// Animation speed (docs/animation.md): the dinner scene orbited at 1024 x 1024,
// per frame after the first, against a fresh render of the same view in the
// same run (targets: a frame at most 30 % of a fresh render; at least 8
// frames a second on 2 cores, SVG out; the first frame no dearer than a
// render).
//
//   bench_animate [--scene=FILE] [benchmark flags]
//
//   Animate/Frame...     one frame of a kept orbit (silhouettes, visibility,
//                        style, the file's bytes), frames drawn one at a time
//   Animate/InFlight...  four frames at once, as `silimp animate` draws them
//                        (per frame: items_per_second is frames a second)
//   Animate/FirstFrame   preparing the scene and its view-free strokes, then frame 0
//   Render/Fresh...      the baseline: a whole render of one orbit view (importance,
//                        strokes, everything) from the loaded scene
//   Process/...          `silimp render` of one view, and `silimp animate` of
//                        24 frames, as child processes
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <memory>
#include <string>

#include "bench_support.hpp"
#include "core/parallel.hpp"
#include "io/load.hpp"
#include "render/animation.hpp"
#include "render/cairo_output.hpp"
#include "render/camera.hpp"
#include "render/svg_writer.hpp"

extern char** environ;

namespace silimp {
namespace {

constexpr int kFrames = 120, kSize = 1024;

std::string g_scenePath;

std::string scenePath() {
  static const std::string p = g_scenePath.empty() ? bench::sceneFile("dinner") : g_scenePath;
  if (p.empty()) throw std::runtime_error("bench_animate: scenes/dinner/dinner.json not found (use --scene=FILE)");
  return p;
}

// The scene as `silimp animate` draws it: importance strokes along isoclines
// of its own view direction (world-fixed).
const Scene& scene() {
  static const Scene s = [] {
    Scene s = loadScene(scenePath());
    s.style.isoclineDirection = sceneViewDirection(s, s.camera);
    return s;
  }();
  return s;
}

struct Orbiting {
  std::unique_ptr<SceneRenderer> renderer;
  std::vector<ViewRequest> views;
};

Orbiting makeOrbit() {
  Orbiting o;
  o.renderer = std::make_unique<SceneRenderer>(scene());
  Orbit orbit;
  orbit.frames = kFrames;
  const AnimationFrames f = orbitFrames(o.renderer->prepared(), ViewRequest{scene().camera, kSize, kSize}, orbit, 30.0);
  if (!o.renderer->keepsFixedStrokes()) o.renderer->keepDensityOf(ViewRequest{f.cameras[0], f.width, f.height});
  for (const CameraSpec& c : f.cameras) o.views.push_back(ViewRequest{c, f.width, f.height});
  return o;
}

const Orbiting& orbit() {
  static const Orbiting o = makeOrbit();
  return o;
}

std::string frameBytes(const RenderResult& r, PictureFormat f) {
  return f == PictureFormat::Svg ? svgDocument(r.drawing) : drawingBytes(r.drawing, f);
}

void BM_Frame(benchmark::State& state, PictureFormat format) {
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const Orbiting& o = orbit();
  std::size_t k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(frameBytes(o.renderer->render(o.views[k]), format).size());
    k = k % (kFrames - 1) + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_InFlight(benchmark::State& state, PictureFormat format) {
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const Orbiting& o = orbit();
  std::size_t k = 1;
  for (auto _ : state) {
    std::size_t bytes[4] = {};
    parallelFor(4, 1, [&](std::size_t a, std::size_t b) {
      for (std::size_t i = a; i < b; ++i)
        bytes[i] = frameBytes(o.renderer->render(o.views[(k + i - 1) % (kFrames - 1) + 1]), format).size();
    });
    benchmark::DoNotOptimize(bytes);
    k = (k + 3) % (kFrames - 1) + 1;
  }
  state.SetItemsProcessed(4 * state.iterations());
}

void BM_FirstFrame(benchmark::State& state) {
  ThreadLimit limit(static_cast<int>(state.range(0)));
  const ViewRequest first = orbit().views[0];
  for (auto _ : state) {
    SceneRenderer r(scene());
    if (!r.keepsFixedStrokes()) r.keepDensityOf(first);
    benchmark::DoNotOptimize(svgDocument(r.render(first).drawing).size());
  }
}

void BM_Fresh(benchmark::State& state, PictureFormat format) {
  ThreadLimit limit(static_cast<int>(state.range(0)));
  std::size_t k = 1;
  for (auto _ : state) {
    Scene s = scene();
    s.camera = orbit().views[k].camera;
    s.width = s.height = kSize;
    benchmark::DoNotOptimize(frameBytes(renderScene(s), format).size());
    k = k % (kFrames - 1) + 1;
  }
}

void spawnAndWait(std::vector<std::string> args) {
  std::error_code ec;
  const std::string exe = (std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / "silimp").string();
  args.insert(args.begin(), exe);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + exe);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(exe + " failed");
}

std::string outDir() {
  static const std::string d = [] {
    const std::filesystem::path p = std::filesystem::temp_directory_path() / "silimp_bench_animate";
    std::filesystem::create_directories(p);
    return p.string();
  }();
  return d;
}

void BM_ProcessRender(benchmark::State& state) {
  for (auto _ : state)
    spawnAndWait(
        {"render", scenePath(), "-o", outDir() + "/one.svg", "--width", "1024", "--height", "1024", "--quiet"});
}

void BM_ProcessAnimate(benchmark::State& state) {
  for (auto _ : state)
    spawnAndWait({"animate", scenePath(), "-o", outDir() + "/f%03d.svg", "--frames", "24", "--width", "1024",
                  "--height", "1024", "--quiet"});
  state.SetItemsProcessed(24 * state.iterations());
}

}  // namespace
}  // namespace silimp

int main(int argc, char** argv) {
  using namespace silimp;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--scene=", 0) == 0)
      g_scenePath = a.substr(8);
    else
      rest.push_back(argv[i]);
  }
  int n = static_cast<int>(rest.size());
  auto ms = [](benchmark::internal::Benchmark* b) { b->Unit(benchmark::kMillisecond)->UseRealTime(); };
  ms(benchmark::RegisterBenchmark("Animate/FrameSvg", BM_Frame, PictureFormat::Svg)->Arg(1)->Arg(2));
  ms(benchmark::RegisterBenchmark("Animate/FramePng", BM_Frame, PictureFormat::Png)->Arg(2));
  ms(benchmark::RegisterBenchmark("Animate/InFlightSvg", BM_InFlight, PictureFormat::Svg)->Arg(2));
  ms(benchmark::RegisterBenchmark("Animate/InFlightPng", BM_InFlight, PictureFormat::Png)->Arg(2));
  ms(benchmark::RegisterBenchmark("Animate/FirstFrame", BM_FirstFrame)->Arg(2));
  ms(benchmark::RegisterBenchmark("Render/FreshSvg", BM_Fresh, PictureFormat::Svg)->Arg(1)->Arg(2));
  ms(benchmark::RegisterBenchmark("Render/FreshPng", BM_Fresh, PictureFormat::Png)->Arg(2));
  ms(benchmark::RegisterBenchmark("Process/SilimpRender", BM_ProcessRender));
  ms(benchmark::RegisterBenchmark("Process/SilimpAnimate24", BM_ProcessAnimate));
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
