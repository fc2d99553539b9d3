// Scene files: objects, transforms, selections, camera, lights, style and
// output are read as written; mistakes are refused with the key named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/scene_json.hpp"

namespace silimp {
namespace {

namespace fs = std::filesystem;

class SceneJson : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("silimp-scene-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    write("two.surfaces.json",
          R"({"faces": [{"name": "ball", "type": "sphere", "radius": 1},
                        {"name": "pipe", "type": "cylinder", "radius": 0.5, "height": 3}]})");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  Scene parse(const std::string& text) { return parseScene(text, (dir_ / "scene.json").string()); }
  std::string errorOf(const std::string& text) {
    try {
      parse(text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(SceneJson, FilesAreResolvedBesideTheSceneAndSelected) {
  const Scene s = parse(R"({"objects": [
      {"name": "a", "file": "two.surfaces.json", "select": ["pi*"]},
      {"name": "b", "file": "two.surfaces.json", "select": [0], "transparent": true, "importance": false}]})");
  ASSERT_EQ(s.objects.size(), 2u);
  ASSERT_EQ(s.objects[0].faces.size(), 1u);
  EXPECT_EQ(s.objects[0].faces[0].name, "pipe");
  EXPECT_EQ(s.objects[1].faces[0].name, "ball");
  EXPECT_TRUE(s.objects[1].transparent);
  EXPECT_FALSE(s.objects[1].importance);
  EXPECT_FALSE(s.objects[0].transparent);
  EXPECT_EQ(s.faceCount(), 2);
}

TEST_F(SceneJson, TransformsMoveGeometryAndMirrorsFlipOrientation) {
  const Scene s = parse(R"({"objects": [
      {"surface": {"type": "sphere", "radius": 1}, "transform": {"scale": 2, "translate": [10, 0, 0]}},
      {"surface": {"type": "sphere", "radius": 1}, "transform": {"scale": [-1, 1, 1]}}]})");
  const auto& moved = *s.objects[0].faces[0].surface;
  const Domain d = moved.domain();
  const Vec3 p = moved.point(d.center().x(), d.center().y() + 0.3);
  EXPECT_NEAR((p - Vec3(10, 0, 0)).norm(), 2.0, 1e-12);
  EXPECT_FALSE(s.objects[0].faces[0].reversed);
  EXPECT_TRUE(s.objects[1].faces[0].reversed);
  // Outward stays outward after the mirror.
  const Face& m = s.objects[1].faces[0];
  const SurfacePoint sp = m.surface->evaluate(d.center().x(), d.center().y() + 0.3);
  EXPECT_GT(m.outward(sp.f.n).dot(sp.d.p), 0.0);
}

TEST_F(SceneJson, CameraLightsStyleOutput) {
  const Scene s = parse(R"({"objects": [{"surface": {"type": "torus"}}],
      "camera": {"projection": "perspective", "eye": [0, -10, 5], "target": [0, 0, 0], "fov": 30},
      "lights": [{"direction": [0, 0, 2], "intensity": 0.5}, {"direction": [1, 0, 0]}],
      "style": {"isoclines": 10, "orthoclines": 0, "threshold": 0.25, "placement": "blue-noise",
                "hidden": "dashed", "seed": 7, "silhouettes": false},
      "output": {"width": 320, "height": 200}})");
  EXPECT_EQ(s.camera.projection, Projection::Perspective);
  ASSERT_TRUE(s.camera.eye);
  EXPECT_EQ(*s.camera.eye, Vec3(0, -10, 5));
  EXPECT_DOUBLE_EQ(s.camera.fovDegrees, 30.0);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_NEAR((s.lights[0].direction - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.lights[0].intensity, 0.5);
  EXPECT_EQ(s.style.isoclines, 10);
  EXPECT_EQ(s.style.orthoclines, 0);
  EXPECT_DOUBLE_EQ(s.style.threshold, 0.25);
  EXPECT_EQ(s.style.placement, SeedPlacement::BlueNoise);
  EXPECT_EQ(s.style.hidden, HiddenStyle::Dashed);
  EXPECT_EQ(s.style.seed, 7u);
  EXPECT_FALSE(s.style.silhouettes);
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 200);
}

TEST_F(SceneJson, ColoursOfTheBackgroundKindsAndObjects) {
  const Scene s = parse(R"({"objects": [{"surface": {"type": "torus"}, "color": "#FF8000"},
                                        {"surface": {"type": "sphere"}}],
      "style": {"background": "#102030", "colors": {"silhouette": "#00ff00", "isocline": "#000080"},
                "color_source": "file"}})");
  EXPECT_NEAR((s.style.background - Vec3(16, 32, 48) / 255.0).norm(), 0.0, 1e-15);
  EXPECT_FALSE(s.style.clearBackground);
  ASSERT_TRUE(s.style.kindColors[static_cast<int>(StrokeKind::Silhouette)]);
  EXPECT_EQ(*s.style.kindColors[static_cast<int>(StrokeKind::Silhouette)], Vec3(0, 1, 0));
  ASSERT_TRUE(s.style.kindColors[static_cast<int>(StrokeKind::Isocline)]);
  EXPECT_EQ(*s.style.kindColors[static_cast<int>(StrokeKind::Isocline)], Vec3(0, 0, 128 / 255.0));
  EXPECT_FALSE(s.style.kindColors[static_cast<int>(StrokeKind::Boundary)]);
  EXPECT_EQ(s.style.colors, ColorSource::File);
  ASSERT_TRUE(s.objects[0].color);
  EXPECT_EQ(*s.objects[0].color, Vec3(1, 128 / 255.0, 0));
  EXPECT_FALSE(s.objects[1].color);
  const Scene clear = parse(R"({"objects": [{"surface": {"type": "torus"}}], "style": {"background": "none"}})");
  EXPECT_TRUE(clear.style.clearBackground);
  EXPECT_EQ(clear.style.colors, ColorSource::Ink);
}

struct Bad {
  const char* name;
  const char* text;
  const char* expect;
};

TEST_F(SceneJson, SeedCountsFollowTheToneUnlessGiven) {
  const Scene bare = parse(R"({"objects": [{"surface": {"type": "torus"}}]})");
  EXPECT_EQ(bare.style.isoclines, Style::kFollowTone);
  EXPECT_EQ(bare.style.orthoclines, Style::kFollowTone);
  EXPECT_TRUE(bare.style.followsTone());
  const Scene s = parse(R"({"objects": [{"surface": {"type": "torus"}}],
      "style": {"isoclines": 500, "orthoclines": "auto", "tone": 0.2}})");
  EXPECT_EQ(s.style.isoclines, 500);
  EXPECT_EQ(s.style.orthoclines, Style::kFollowTone);
  EXPECT_DOUBLE_EQ(s.style.tone, 0.2);
  const Scene given = parse(R"({"objects": [{"surface": {"type": "torus"}}],
      "style": {"isoclines": 500, "orthoclines": 0}})");
  EXPECT_FALSE(given.style.followsTone());
}

TEST_F(SceneJson, APresetIsAppliedFirstAndTheOtherKeysOverrideIt) {
  const Scene s = parse(R"({"objects": [{"surface": {"type": "torus"}}],
      "style": {"isoclines": 100, "preset": "technical"}})");
  EXPECT_EQ(s.style.isoclines, 100);
  EXPECT_EQ(s.style.hidden, HiddenStyle::Dashed);
  EXPECT_FALSE(s.style.curvedShading);
  const Scene sketch =
      parse(R"({"objects": [{"surface": {"type": "torus"}}], "style": {"preset": "sketch", "jitter": 2}})");
  EXPECT_DOUBLE_EQ(sketch.style.jitter, 2.0);
}

TEST_F(SceneJson, NormalSmoothingIsReadAndDefaultsToCalm) {
  EXPECT_GT(parse(R"({"objects": [{"surface": {"type": "torus"}}]})").style.normalSmoothing, 0.0);
  const Scene raw = parse(R"({"objects": [{"surface": {"type": "torus"}}], "style": {"normal_smoothing": 0}})");
  EXPECT_EQ(raw.style.normalSmoothing, 0.0);
  const Scene s = parse(R"({"objects": [{"surface": {"type": "torus"}}], "style": {"normal_smoothing": 1.5}})");
  EXPECT_DOUBLE_EQ(s.style.normalSmoothing, 1.5);
}

TEST_F(SceneJson, FeatureLinesAndTheirThresholds) {
  // Off unless asked; the sketch style draws suggestive contours.
  const Scene plain = parse(R"({"objects": [{"surface": {"type": "torus"}}]})");
  EXPECT_FALSE(plain.style.suggestive || plain.style.ridges || plain.style.valleys);
  EXPECT_TRUE(
      parse(R"({"objects": [{"surface": {"type": "torus"}}], "style": {"preset": "sketch"}})").style.suggestive);
  EXPECT_FALSE(plain.style.suggestiveThreshold || plain.style.ridgeThreshold);
  const Scene s = parse(R"({"objects": [{"surface": {"type": "torus"}}], "style": {"suggestive": true,
      "ridges": true, "valleys": true, "suggestive_threshold": 0.5, "ridge_threshold": 2}})");
  EXPECT_TRUE(s.style.suggestive && s.style.ridges && s.style.valleys);
  EXPECT_EQ(s.style.suggestiveThreshold, 0.5);
  EXPECT_EQ(s.style.ridgeThreshold, 2.0);
}

class SceneJsonErrors : public SceneJson, public ::testing::WithParamInterface<Bad> {};

TEST_P(SceneJsonErrors, NameTheKey) {
  const std::string msg = errorOf(GetParam().text);
  EXPECT_NE(msg.find("scene.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find(GetParam().expect), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    All, SceneJsonErrors,
    ::testing::Values(
        Bad{"syntax", R"({"objects": [})", "invalid JSON"}, Bad{"noobjects", R"({"camera": {}})", "objects"},
        Bad{"typo", R"({"objects": [{"surface": {"type": "torus"}}], "stlye": {}})", "unknown key \"stlye\""},
        Bad{"twosources", R"({"objects": [{"file": "a", "surface": {"type": "torus"}}]})", "exactly one"},
        Bad{"missingfile", R"({"objects": [{"file": "nowhere.step"}]})", "nowhere.step"},
        Bad{"selectnone", R"({"objects": [{"file": "two.surfaces.json", "select": [9]}]})", "selects no face"},
        Bad{"zerodir", R"({"objects": [{"surface": {"type": "torus"}}], "camera": {"direction": [0, 0, 0]}})",
            "camera.direction"},
        Bad{"fov", R"({"objects": [{"surface": {"type": "torus"}}], "camera": {"fov": 200}})", "camera.fov"},
        Bad{"threshold", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"threshold": 2}})",
            "style.threshold"},
        Bad{"ridgethreshold", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"ridge_threshold": -1}})",
            "style.ridge_threshold"},
        Bad{"smoothing", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"normal_smoothing": 11}})",
            "style.normal_smoothing"},
        Bad{"placement", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"placement": "grid"}})",
            "style.placement"},
        Bad{"size", R"({"objects": [{"surface": {"type": "torus"}}], "output": {"width": 100000}})", "output.width"},
        Bad{"background", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"background": "white"}})",
            "style.background"},
        Bad{"kindcolour",
            R"({"objects": [{"surface": {"type": "torus"}}], "style": {"colors": {"outline": "#000000"}}})",
            "style.colors.outline"},
        Bad{"colourtext", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"colors": {"crease": "#12345"}}})",
            "style.colors.crease"},
        Bad{"seedword", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"isoclines": "many"}})",
            "style.isoclines"},
        Bad{"tone", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"tone": 0}})", "style.tone"},
        Bad{"preset", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"preset": "oil"}})", "style.preset"},
        Bad{"colorsource", R"({"objects": [{"surface": {"type": "torus"}}], "style": {"color_source": "paint"}})",
            "style.color_source"},
        Bad{"objectcolour", R"({"objects": [{"surface": {"type": "torus"}, "color": [1, 0, 0]}]})", ".color"},
        Bad{"singular", R"({"objects": [{"surface": {"type": "torus"}, "transform": {"scale": 0}}]})", "scale"},
        Bad{"affine", R"({"objects": [{"surface": {"type": "torus"}, "transform": {"matrix":
            [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}}]})",
            "affine"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace silimp
