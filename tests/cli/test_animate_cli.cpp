// `silimp animate` as a user meets it: each frame is byte for byte the
// `render` of its camera (the --cameras file gives the options), on 1 and 2
// threads alike; a video read back with FFmpeg's own demuxer and decoders
// has the frames, size and pictures asked for; an interrupted run leaves
// whole frames and no partial file; bad input gets one line and status 2.
#include <gtest/gtest.h>

#include <cairo.h>
#include <signal.h>

#include <nlohmann/json.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libswscale/swscale.h>
}
#include <webp/demux.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "support/test_support.hpp"

namespace silimp::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string dinner() { return sourcePath("scenes/dinner/dinner.json"); }

// The picture options of the small, quick dinner animations: also `render`'s.
const std::vector<std::string> kCounts{"--width",     "240", "--height",      "200",
                                       "--isoclines", "300", "--orthoclines", "300"};

std::vector<std::string> small(const std::string& out, std::vector<std::string> more = {},
                               const std::vector<std::string>& picture = kCounts) {
  std::vector<std::string> a{"animate", dinner(), "-o", out, "--quiet"};
  a.insert(a.end(), picture.begin(), picture.end());
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// `render` with the animation's picture options and frame k's own, from --cameras.
RunResult renderFrame(const json& cams, int k, const std::string& out, std::vector<std::string> options) {
  std::vector<std::string> a{"render", dinner(), "-o", out, "--quiet"};
  a.insert(a.end(), options.begin(), options.end());
  for (const auto& arg : cams.at("frames").at(k).at("args")) a.push_back(arg.get<std::string>());
  return runSilimp(a);
}

struct FramesCase {
  const char* name;
  std::vector<std::string> picture;  // options render takes too
  std::vector<std::string> motion;   // the animation's own
};

class AnimateFrames : public ::testing::TestWithParam<FramesCase> {};

TEST_P(AnimateFrames, EachIsTheRenderOfItsCamera) {
  TempDir t;
  std::vector<std::string> motion = GetParam().motion;
  motion.insert(motion.end(), {"--frames", "6", "--cameras", t.file("cams.json")});
  const RunResult a = runSilimp(small(t.file("f/f%03d.svg"), motion, GetParam().picture));
  ASSERT_EQ(a.status, 0) << a.err;
  const json cams = json::parse(slurp(t.file("cams.json")));
  ASSERT_EQ(cams.at("frames").size(), 6u);
  for (int k : {0, 2, 5}) {
    char name[32];
    std::snprintf(name, sizeof name, "f/f%03d.svg", k);
    const std::string frame = slurp(t.file(name));
    ASSERT_GT(frame.size(), 2000u) << name;
    const RunResult r = renderFrame(cams, k, t.file("r.svg"), GetParam().picture);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(frame == slurp(t.file("r.svg"))) << "frame " << k << " differs from its render";
  }
  EXPECT_FALSE(slurp(t.file("f/f000.svg")) == slurp(t.file("f/f002.svg"))) << "the camera did not move";
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

INSTANTIATE_TEST_SUITE_P(
    All, AnimateFrames,
    ::testing::Values(FramesCase{"perspective_orbit", kCounts, {}},
                      FramesCase{"orthographic_part_turn",
                                 plus(kCounts, {"--camera", "ortho"}),
                                 {"--orbit", "60", "--elevation", "25"}},
                      // Seed counts that follow the tone: the first frame settles them (--density-camera).
                      FramesCase{"tone_following", {"--width", "240", "--height", "200"}, {}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(AnimateCli, SameBytesOnOneAndTwoThreads) {
  TempDir t;
  auto run = [&](const std::string& dir, const char* threads) {
    std::vector<std::string> a = small(t.file(dir + "/f%d.png"), {"--frames", "4", "--threads", threads});
    const RunResult r = runSilimp(a);
    ASSERT_EQ(r.status, 0) << r.err;
  };
  run("one", "1");
  run("two", "2");
  for (int k = 0; k < 4; ++k) {
    const std::string a = slurp(t.file("one/f" + std::to_string(k) + ".png"));
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == slurp(t.file("two/f" + std::to_string(k) + ".png"))) << "frame " << k;
  }
  // Videos whose encoders are deterministic (not libx264: docs/animation.md).
  for (const char* ext : {"webm", "gif", "webp"}) {
    for (const char* threads : {"1", "2"}) {
      const RunResult r =
          runSilimp(small(t.file(std::string("v") + threads + "." + ext), {"--frames", "4", "--threads", threads}));
      ASSERT_EQ(r.status, 0) << r.err;
    }
    const std::string one = slurp(t.file(std::string("v1.") + ext));
    ASSERT_GT(one.size(), 1000u);
    EXPECT_TRUE(one == slurp(t.file(std::string("v2.") + ext))) << ext;
  }
}

// A video as FFmpeg reads it: codec, size, and each frame as RGB.
struct Decoded {
  std::string codec;
  int width = 0, height = 0;
  std::vector<std::vector<std::uint8_t>> frames;
};

Decoded decode(const std::string& path) {
  Decoded d;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(fmt, nullptr);
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) {
    avformat_close_input(&fmt);
    return d;
  }
  const AVCodec* codec = avcodec_find_decoder(fmt->streams[s]->codecpar->codec_id);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, fmt->streams[s]->codecpar);
  avcodec_open2(dec, codec, nullptr);
  d.codec = codec->name;
  d.width = dec->width;
  d.height = dec->height;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto take = [&] {
    while (avcodec_receive_frame(dec, frame) >= 0) {
      sws = sws_getCachedContext(sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                                 frame->width, frame->height, AV_PIX_FMT_RGB24, SWS_BICUBIC, nullptr, nullptr, nullptr);
      std::vector<std::uint8_t> rgb(static_cast<std::size_t>(frame->width) * frame->height * 3);
      std::uint8_t* dst[1] = {rgb.data()};
      const int stride[1] = {frame->width * 3};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
      d.frames.push_back(std::move(rgb));
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s && avcodec_send_packet(dec, pkt) >= 0) take();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(dec, nullptr);
  take();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  return d;
}

// An animated WebP through libwebp's own decoder (what FFmpeg's encoder
// uses; FFmpeg 5.1 decodes no animated WebP): each frame as RGB.
Decoded decodeWebp(const std::string& path) {
  Decoded d;
  const std::string bytes = slurp(path);
  WebPData data{reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
  WebPAnimDecoderOptions opt;
  if (!WebPAnimDecoderOptionsInit(&opt)) return d;
  opt.color_mode = MODE_RGBA;
  WebPAnimDecoder* dec = WebPAnimDecoderNew(&data, &opt);
  if (!dec) return d;
  WebPAnimInfo info;
  WebPAnimDecoderGetInfo(dec, &info);
  d.codec = "webp";
  d.width = static_cast<int>(info.canvas_width);
  d.height = static_cast<int>(info.canvas_height);
  while (WebPAnimDecoderHasMoreFrames(dec)) {
    std::uint8_t* rgba = nullptr;
    int timestamp = 0;
    if (!WebPAnimDecoderGetNext(dec, &rgba, &timestamp)) break;
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(d.width) * d.height * 3);
    for (std::size_t i = 0; i < rgb.size() / 3; ++i)
      for (int c = 0; c < 3; ++c) rgb[3 * i + c] = rgba[4 * i + c];
    d.frames.push_back(std::move(rgb));
  }
  WebPAnimDecoderDelete(dec);
  return d;
}

// A PNG's pixels as RGB (Cairo reads it).
std::vector<std::uint8_t> pngRgb(const std::string& path, int& w, int& h) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  w = cairo_image_surface_get_width(s);
  h = cairo_image_surface_get_height(s);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < h && data; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(data + y * stride)[x];
      const double a = (p >> 24) / 255.0;  // over white, as the video's frames are painted
      for (int c = 0; c < 3; ++c) {
        const double v = (p >> (16 - 8 * c)) & 0xff;  // premultiplied
        rgb[(y * w + x) * 3 + c] = static_cast<std::uint8_t>(std::lround(v + 255.0 * (1.0 - a)));
      }
    }
  cairo_surface_destroy(s);
  return rgb;
}

struct VideoCase {
  const char* ext;
  const char* codec;
  double meanError;  // mean absolute difference from the frame's PNG, in 8-bit levels
};

class AnimateVideo : public ::testing::TestWithParam<VideoCase> {};

TEST_P(AnimateVideo, ReadsBackWithItsFramesSizeAndPictures) {
  TempDir t;
  const std::string video = t.file(std::string("dinner.") + GetParam().ext);
  const RunResult a = runSilimp(small(video, {"--frames", "8", "--fps", "12"}));
  ASSERT_EQ(a.status, 0) << a.err;
  const RunResult p = runSilimp(small(t.file("f%d.png"), {"--frames", "8", "--fps", "12"}));
  ASSERT_EQ(p.status, 0) << p.err;
  const Decoded d = std::string(GetParam().ext) == "webp" ? decodeWebp(video) : decode(video);
  EXPECT_EQ(d.codec, GetParam().codec);
  EXPECT_EQ(d.width, 240);
  EXPECT_EQ(d.height, 200);
  ASSERT_EQ(d.frames.size(), 8u);
  for (int k : {0, 5}) {
    int w = 0, h = 0;
    const std::vector<std::uint8_t> png = pngRgb(t.file("f" + std::to_string(k) + ".png"), w, h);
    ASSERT_EQ(w, 240);
    ASSERT_EQ(h, 200);
    double sum = 0.0, ink = 0.0;
    for (std::size_t i = 0; i < png.size(); ++i) {
      sum += std::abs(int(png[i]) - int(d.frames[k][i]));
      ink += 255 - png[i];
    }
    EXPECT_LT(sum / png.size(), GetParam().meanError) << "frame " << k;
    EXPECT_GT(ink / png.size(), 5.0) << "frame " << k << " has almost no ink";
    // Against the other frames: the video's frame k is frame k.
    double other = 0.0;
    for (std::size_t i = 0; i < png.size(); ++i) other += std::abs(int(png[i]) - int(d.frames[(k + 3) % 8][i]));
    EXPECT_GT(other, 2.0 * sum) << "frame " << k << " is no nearer its PNG than another frame";
  }
}

INSTANTIATE_TEST_SUITE_P(All, AnimateVideo,
                         ::testing::Values(VideoCase{"mp4", "h264", 6.0}, VideoCase{"webm", "vp9", 6.0},
                                           VideoCase{"gif", "gif", 3.0}, VideoCase{"webp", "webp", 6.0}),
                         [](const auto& info) { return std::string(info.param.ext); });

TEST(AnimateCli, InterruptedLeavesWholeFramesAndNoPartialFile) {
  for (const bool toVideo : {false, true}) {
    TempDir t;
    const std::string out = toVideo ? t.file("a.mp4") : t.file("f%03d.png");
    const std::string err = t.file("err.txt");
    std::vector<std::string> args = small(out, {"--frames", "2000", "--width", "320", "--height", "320"});
    Spawned s = spawnSilimp(args, err);
    ASSERT_GT(s.pid, 0);
    const auto start = std::chrono::steady_clock::now();
    auto frames = [&] {
      int n = 0;
      for (const auto& e : fs::directory_iterator(t.path()))  // not the hidden temporaries
        n += e.path().extension() == ".png" && e.path().filename().string()[0] != '.';
      return n;
    };
    // Until a few frames are done (or a video's temporary has grown), then Ctrl-C.
    while (stillRunning(s) && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
      if (!toVideo && frames() >= 3) break;
      if (toVideo && std::chrono::steady_clock::now() - start > std::chrono::seconds(3)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_FALSE(s.finishedEarly) << slurp(err);
    signalAndWait(s, SIGINT);
    EXPECT_EQ(s.status, 128 + SIGINT) << slurp(err);
    int whole = 0;
    for (const auto& e : fs::directory_iterator(t.path())) {
      const std::string name = e.path().filename().string();
      if (name == "err.txt") continue;
      EXPECT_FALSE(toVideo) << "a video run left " << name;
      EXPECT_EQ(name.find(".tmp-"), std::string::npos) << "a temporary was left: " << name;
      EXPECT_EQ(pngSize(e.path().string()), std::make_pair(320, 320)) << name << " is not a whole frame";
      ++whole;
    }
    if (!toVideo) {
      EXPECT_GE(whole, 3);
    }
  }
}

TEST(AnimateCli, BadInputGetsOneLineAndStatusTwo) {
  TempDir t;
  const std::string badPath = t.write("path.json", R"({"keys": [{"time": 0, "eye": [1, 2, 3]}, {"time": 1}]})");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"animate", dinner(), "-o", t.file("out.txt")}, "out.txt"},
      {{"animate", dinner(), "-o", t.file("f%d%d.svg")}, "frame pattern"},
      {{"animate", dinner(), "-o", t.file("a.mp4"), "--orbit", "90", "--path", badPath}, "--orbit and --path"},
      {{"animate", dinner(), "-o", t.file("a.mp4"), "--path", badPath}, "path.json"},
      {{"animate", dinner(), "-o", t.file("a.mp4"), "--path", t.file("missing.json")}, "missing.json"},
  };
  for (const auto& [args, says] : cases) {
    const RunResult r = runSilimp(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  }
  for (const auto& e : fs::directory_iterator(t.path()))
    EXPECT_EQ(e.path().filename().string(), "path.json") << "bad input wrote " << e.path();
}

TEST(AnimateCli, PathFramesFollowTheKeysAndRenderAsTheirCameras) {
  TempDir t;
  const std::string path = t.write("path.json", R"({"keys": [
    {"time": 0, "eye": [3000, -2000, 1500], "target": [0, 0, 500], "fov": 40},
    {"time": 1, "eye": [0, -3500, 1200], "target": [0, 0, 600], "fov": 35},
    {"time": 2.5, "eye": [-2500, -2500, 2000], "target": [0, 100, 500], "fov": 45}]})");
  const RunResult a =
      runSilimp(small(t.file("p%d.svg"), {"--path", path, "--fps", "2", "--cameras", t.file("c.json")}));
  ASSERT_EQ(a.status, 0) << a.err;
  const json cams = json::parse(slurp(t.file("c.json")));
  ASSERT_EQ(cams.at("frames").size(), 6u);  // 2.5 s at 2 frames/s, and the last key
  const auto& last = cams.at("frames").at(5).at("camera");
  EXPECT_NEAR(last.at("eye")[0].get<double>(), -2500.0, 1e-9);
  EXPECT_NEAR(last.at("fov").get<double>(), 45.0, 1e-9);
  EXPECT_NEAR(cams.at("frames").at(2).at("time").get<double>(), 1.0, 1e-12);
  const RunResult r = renderFrame(cams, 3, t.file("r.svg"), kCounts);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(slurp(t.file("p3.svg")) == slurp(t.file("r.svg")));
}

// The report over 1 degree steps: one entry per frame pair, shares of the
// sampled length, and the means they give (the closed-form check of the
// figures themselves is test_render's SphereOrbit).
TEST(AnimateCli, CoherenceReportGivesEachFramePair) {
  TempDir t;
  const RunResult a = runSilimp(
      small(t.file("f%d.svg"), {"--orbit", "5", "--frames", "6", "--coherence-report", t.file("coherence.json")}));
  ASSERT_EQ(a.status, 0) << a.err;
  const json r = json::parse(slurp(t.file("coherence.json")));
  ASSERT_EQ(r.at("pairs").size(), 5u);
  EXPECT_GT(r.at("samples").get<int>(), 1000);
  double drawn = 0.0, traced = 0.0;
  for (const json& p : r.at("pairs")) {
    EXPECT_EQ(p.at("to").get<int>(), p.at("from").get<int>() + 1);
    for (const char* k : {"drawn", "traced"}) {
      EXPECT_GE(p.at(k).get<double>(), 0.0);
      EXPECT_LE(p.at(k).get<double>(), 1.0);
    }
    drawn += p.at("drawn").get<double>();
    traced += p.at("traced").get<double>();
  }
  EXPECT_NEAR(r.at("mean_drawn").get<double>(), drawn / 5, 1e-12);
  EXPECT_NEAR(r.at("mean_traced").get<double>(), traced / 5, 1e-12);
  EXPECT_NEAR(r.at("flicker").get<double>(), (drawn - traced) / 5, 1e-12);
  // The camera moves, so some visibility changes; a frame pair flips far
  // less than all of it at 1 degree.
  EXPECT_GT(traced, 0.0);
  EXPECT_LT(drawn / 5, 0.1);
}

}  // namespace
}  // namespace silimp::test
