// `silimp animate INPUT -o OUT`: the frames of an orbit or a camera path as
// numbered pictures or a video (docs/animation.md). The scene is prepared
// once and the strokes that do not depend on the view (importance strokes
// along isoclines of a fixed direction, shading, lines of curvature) are
// made once and stay on the surface; each frame draws only its silhouettes
// and visibility. Frame k is byte for byte `silimp render` of that frame's
// camera with the same options (--cameras lists them).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/clock_text.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/camera_path_json.hpp"
#include "io/load.hpp"
#include "io/video_file.hpp"
#include "render/animation.hpp"
#include "render/cairo_output.hpp"
#include "render/camera.hpp"
#include "render/coherence.hpp"
#include "render_options.hpp"

namespace silimp::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

struct AnimateCliOptions {
  RenderCliOptions r;
  std::optional<double> orbit, elevation, fps;
  std::string path, cameras, coherence;
  std::optional<int> frames;
  int quality = 75;
};

constexpr double kDefaultFps = 30.0;
constexpr int kDefaultOrbitFrames = 120;

// A frame pattern: one %d (or %0Nd) in the file name, and no other %.
bool isFramePattern(const std::string& out) {
  static const std::regex one(R"(^[^%]*%0?[0-9]*d[^%]*$)");
  return std::regex_match(out, one);
}

std::string frameName(const std::string& pattern, int k) {
  std::vector<char> buf(pattern.size() + 32);
  std::snprintf(buf.data(), buf.size(), pattern.c_str(), k);
  return buf.data();
}

std::string numbers(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g", v.x(), v.y(), v.z());
  return buf;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

json cameraJson(const CameraSpec& c) {
  json j{{"projection", c.projection == Projection::Perspective ? "perspective" : "orthographic"},
         {"eye", {c.eye->x(), c.eye->y(), c.eye->z()}},
         {"target", {c.target->x(), c.target->y(), c.target->z()}},
         {"up", {c.up->x(), c.up->y(), c.up->z()}},
         {"fov", c.fovDegrees},
         {"margin", c.margin}};
  if (c.viewHeight) j["view_height"] = *c.viewHeight;
  return j;
}

// The options `render` takes for a frame's camera, beyond the animation's own.
std::vector<std::string> cameraArgs(const CameraSpec& c, int width, int height) {
  std::vector<std::string> a{"--camera", c.projection == Projection::Perspective ? "perspective" : "orthographic",
                             "--eye",    numbers(*c.eye),
                             "--target", numbers(*c.target),
                             "--up",     numbers(*c.up),
                             "--fov",    number(c.fovDegrees),
                             "--margin", number(c.margin),
                             "--width",  std::to_string(width),
                             "--height", std::to_string(height)};
  if (c.viewHeight) a.insert(a.end(), {"--view-height", number(*c.viewHeight)});
  return a;
}

// The same options set on a copy of the animation's.
RenderCliOptions withCamera(RenderCliOptions o, const CameraSpec& c, int width, int height) {
  o.camera = c.projection == Projection::Perspective ? "perspective" : "orthographic";
  o.eye = numbers(*c.eye);
  o.target = numbers(*c.target);
  o.up = numbers(*c.up);
  o.fov = std::stod(number(c.fovDegrees));
  o.margin = std::stod(number(c.margin));
  o.width = width;
  o.height = height;
  o.viewHeight.reset();
  if (c.viewHeight) o.viewHeight = std::stod(number(*c.viewHeight));
  return o;
}

// What a frame leaves once drawn: a video's pixels, and the visibility of
// the interior strokes for the coherence report.
struct FrameOut {
  std::vector<std::uint8_t> rgb;
  std::optional<FrameVisibility> visibility;
};

// Draws every frame: frames in batches, each batch's frames in parallel (a
// prepared scene renders from several threads), each made into a FrameOut
// by `make(k, result)` there, then handed to `take(k, out)` in order.
void drawFrames(const SceneRenderer& renderer, const std::vector<ViewRequest>& views, bool bar,
                const std::function<FrameOut(std::size_t, const RenderResult&)>& make,
                const std::function<void(std::size_t, FrameOut&&)>& take) {
  constexpr std::size_t batch = 4;  // frames in flight: output does not depend on it
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<FrameOut> done(batch);
  for (std::size_t first = 0; first < views.size(); first += batch) {
    const std::size_t n = std::min(batch, views.size() - first);
    parallelFor(n, 1, [&](std::size_t a, std::size_t b) {
      for (std::size_t i = a; i < b; ++i) done[i] = make(first + i, renderer.render(views[first + i]));
    });
    for (std::size_t i = 0; i < n; ++i) take(first + i, std::move(done[i]));
    if (bar) {
      const std::size_t k = first + n;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\r[animate] %zu/%zu frames, %.1f frames/s, %s left\033[K", k, views.size(),
                   k / std::max(s, 1e-9), clockText(s / double(k) * double(views.size() - k)).c_str());
      std::fflush(stderr);
    }
  }
  if (bar) std::fputs("\r\033[K", stderr);
}

// Whether the drawing needs colour: inks or a background that are not grey.
bool colourDrawing(const Style& s) {
  auto grey = [](const Vec3& c) { return c.x() == c.y() && c.y() == c.z(); };
  if (s.colors == ColorSource::File || !grey(s.background)) return true;
  for (const auto& c : s.kindColors)
    if (c && !grey(*c)) return true;
  return false;
}

int runAnimate(AnimateCliOptions& a) {
  RenderCliOptions& o = a.r;
  const std::optional<VideoFormat> video = videoFormatOf(o.output);
  if (!video) {
    if (!isFramePattern(o.output))
      throw InputError(o.output +
                       ": expected a video (.mp4, .webm, .gif or .webp) or a frame pattern with one %d, such as "
                       "frames/f%04d.svg");
    pictureFormatOf(o.output);
  }
  if (a.orbit && !a.path.empty()) throw InputError("--orbit and --path: give one or the other");
  if (a.elevation && !a.path.empty()) throw InputError("--elevation: only for --orbit");
  const double fps = a.fps.value_or(kDefaultFps);
  ThreadLimit threads(o.common.threads);
  Scene scene = loadScene(o.input);
  reportReadingLosses(scene, o.strict);
  const ViewRequest base = viewOf(o, scene);
  // World-fixed isoclines, so that the importance strokes are made once.
  if (o.isoclineDirection.empty()) o.isoclineDirection = numbers(sceneViewDirection(scene, base.camera));
  applyStyleOptions(o, scene);
  const bool colour = colourDrawing(scene.style);
  const Vec3 up = cameraSpecFor(scene, scene.camera).up.value_or(scene.up());
  const std::optional<CameraPath> path =
      a.path.empty() ? std::nullopt : std::optional<CameraPath>(readCameraPath(a.path, up));

  const auto t0 = std::chrono::steady_clock::now();
  RenderOptions ro;
  ro.bufferScale = o.scale;
  SceneRenderer renderer(std::move(scene), ro);
  AnimationFrames frames;
  if (path) {
    const int n =
        a.frames.value_or(std::max(2, static_cast<int>(std::lround((path->end() - path->begin()) * fps)) + 1));
    frames = pathFrames(renderer.prepared(), base, *path, n);
  } else {
    Orbit orbit;
    orbit.degrees = a.orbit.value_or(360.0);
    orbit.elevationDegrees = a.elevation;
    orbit.frames = a.frames.value_or(kDefaultOrbitFrames);
    frames = orbitFrames(renderer.prepared(), base, orbit, fps);
  }
  // The first frame's view settles the seed counts that follow the tone.
  if (renderer.prepared().scene().style.followsTone()) o.densityCamera = cameraJson(frames.cameras.front()).dump();
  settleDensity(o, renderer, frames.width, frames.height);

  std::vector<ViewRequest> views;
  for (const CameraSpec& c : frames.cameras)
    views.push_back(viewOf(withCamera(o, c, frames.width, frames.height), renderer.prepared().scene()));

  if (!a.cameras.empty()) {
    json list = json::array();
    for (std::size_t k = 0; k < frames.cameras.size(); ++k) {
      json args = cameraArgs(frames.cameras[k], frames.width, frames.height);
      args.push_back("--isocline-direction");
      args.push_back(o.isoclineDirection);
      if (!o.densityCamera.empty()) {
        args.push_back("--density-camera");
        args.push_back(o.densityCamera);
      }
      list.push_back(
          {{"frame", k}, {"time", frames.times[k]}, {"camera", cameraJson(frames.cameras[k])}, {"args", args}});
    }
    const json doc{{"input", o.input},
                   {"fps", fps},
                   {"width", frames.width},
                   {"height", frames.height},
                   {"about", "each frame is `silimp render INPUT -o FILE` with this animation's options and its args"},
                   {"frames", list}};
    writeFileAtomically(a.cameras, doc.dump(1) + "\n");
  }

  const bool bar = !o.common.quiet && ::isatty(STDERR_FILENO);
  std::optional<CoherenceMeter> meter;
  if (!a.coherence.empty()) meter.emplace(renderer.prepared(), renderer.fixedStrokes());
  json pairs = json::array();
  double drawnSum = 0.0, tracedSum = 0.0;
  std::optional<FrameVisibility> previous;
  auto measure = [&](std::size_t k, const RenderResult& r, FrameOut& out) {
    if (meter) out.visibility = meter->frame(prepareView(renderer.prepared(), views[k], ro), r);
  };
  auto tally = [&](std::size_t k, FrameOut& out) {
    if (!meter) return;
    if (previous) {
      const CoherenceMeter::Flips f = meter->flips(*previous, *out.visibility);
      pairs.push_back({{"from", k - 1}, {"to", k}, {"drawn", f.drawn}, {"traced", f.traced}});
      drawnSum += f.drawn;
      tracedSum += f.traced;
    }
    previous = std::move(out.visibility);
  };
  fs::path dir = fs::path(o.output).parent_path();
  if (!dir.empty()) fs::create_directories(dir);
  if (video) {
    writeAtomically(o.output, [&](const std::string& tmp) {
      VideoWriter writer(tmp, *video, frames.width, frames.height, fps, a.quality, colour);
      drawFrames(
          renderer, views, bar,
          [&](std::size_t k, const RenderResult& r) {
            FrameOut out{drawingRgb(r.drawing), std::nullopt};
            measure(k, r, out);
            return out;
          },
          [&](std::size_t k, FrameOut&& out) {
            writer.add(out.rgb);
            tally(k, out);
          });
      writer.finish();
    });
  } else {
    drawFrames(
        renderer, views, bar,
        [&](std::size_t k, const RenderResult& r) {
          writeDrawing(r.drawing, frameName(o.output, static_cast<int>(k)));
          FrameOut out;
          measure(k, r, out);
          return out;
        },
        [&](std::size_t k, FrameOut&& out) { tally(k, out); });
  }
  if (meter) {
    const double n = std::max<double>(1.0, static_cast<double>(pairs.size()));
    const json report{{"input", o.input},
                      {"frames", views.size()},
                      {"width", frames.width},
                      {"height", frames.height},
                      {"samples", meter->samples()},
                      {"about",
                       "per frame pair, the share of the interior (seeded) strokes' length whose visibility flips: "
                       "as drawn, and as a ray cast of the same points; flicker is drawn less traced"},
                      {"mean_drawn", drawnSum / n},
                      {"mean_traced", tracedSum / n},
                      {"flicker", (drawnSum - tracedSum) / n},
                      {"ratio", tracedSum > 0.0 ? drawnSum / tracedSum : (drawnSum > 0.0 ? HUGE_VAL : 1.0)},
                      {"pairs", pairs}};
    writeFileAtomically(a.coherence, report.dump(1) + "\n");
  }
  if (!o.common.quiet) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "silimp: wrote %s: %zu frames (%dx%d) in %.1f s, %.1f frames/s\n", o.output.c_str(),
                 views.size(), frames.width, frames.height, s, views.size() / std::max(s, 1e-9));
  }
  return kExitOk;
}

const CommandRegistration reg(
    35, "animate", "Frames of an orbit or a camera path as numbered pictures or a video (MP4, WebM, GIF, WebP)",
    [](CLI::App& sub) {
      auto a = std::make_shared<AnimateCliOptions>();
      RenderCliOptions& o = a->r;
      sub.add_option("INPUT", o.input, "Scene JSON, or a STEP, IGES, IRIT (.itd), surface JSON, mesh or teapot file")
          ->required();
      sub.add_option("-o,--output", o.output,
                     "A video (.mp4: H.264, .webm: VP9, .gif, .webp: animated WebP), or numbered pictures: a pattern "
                     "with one %d "
                     "such as frames/f%04d.svg (.svg, .pdf or .png)")
          ->required();
      addPictureOptions(sub, o);
      sub.add_option("--orbit", a->orbit,
                     "Turn this many degrees about the scene's up axis through the view's target (default 360)")
          ->check(numberIn(-36000.0, 36000.0));
      sub.add_option("--elevation", a->elevation,
                     "Orbit: the view's angle down from the horizontal in degrees (default: the view's own)")
          ->check(numberIn(-89.0, 89.0));
      sub.add_option("--path", a->path,
                     "Camera keyframes JSON {\"keys\": [{\"time\", \"eye\", \"target\", \"up\", \"fov\"}, ...]}, "
                     "interpolated C1 (docs/animation.md)");
      sub.add_option("--frames", a->frames,
                     "Frames to draw (default: 120 for an orbit; a path's duration times --fps, plus one)")
          ->check(numberIn(1, 1000000));
      sub.add_option("--fps", a->fps, "Frames per second (default 30)")->check(numberIn(0.01, 1000.0));
      sub.add_option("--quality", a->quality, "Video quality, 0 to 100 (the encoder's constant-quality level)")
          ->check(numberIn(0, 100));
      sub.add_option("--cameras", a->cameras,
                     "Also write each frame's camera, and the `render` options that draw that frame alone, as JSON");
      sub.add_option("--coherence-report", a->coherence,
                     "Also write how much the frames flicker as JSON: per frame pair, the share of the interior "
                     "strokes' length whose visibility flips, drawn and ray-cast (docs/animation.md)");
      addThreadsOption(sub, o.common);
      addStrictOption(sub, o.strict);
      sub.add_flag("--quiet", o.common.quiet, "No progress line or summary on stderr (warnings still)");
      sub.footer(
          "Exit status: 0 success, 1 failure, 2 bad input. Each frame, and a video, is written to a hidden\n"
          "temporary file and renamed when complete: an interrupted run leaves the frames done so far and\n"
          "no partial file (docs/animation.md).");
      return [a] { return runAnimate(*a); };
    });

}  // namespace
}  // namespace silimp::cli
