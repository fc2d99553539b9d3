// The colour-coded importance picture (paper Fig. 5): colours follow the
// map, the files are written and have the asked size.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "importance/importance_map.hpp"
#include "render/camera.hpp"
#include "render/importance_view.hpp"
#include "render/render_scene.hpp"
#include "render_fixtures.hpp"
#include "render_files.hpp"

namespace silimp::test {
namespace {

// A sphere whose map is 0 for u < pi and 1 beyond (8 x 8 texels).
SceneImportance halfAndHalf(const Scene& scene) {
  SceneImportance si;
  si.objects.resize(scene.objects.size());
  FaceImportance f = standaloneFaceMap(8, 8, scene.objects[0].faces[0].surface->domain());
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * 8 + c;
      f.normalized[k] = c < 4 ? 0.0f : 1.0f;
      f.value[k] = f.normalized[k];
      f.coverage[k] = 1.0f;
    }
  si.objects[0].faces.push_back(f);
  return si;
}

TEST(ImportanceColour, GreenBlueRed) {
  const Rgb a = importanceColour(0.0), b = importanceColour(0.5), c = importanceColour(1.0);
  EXPECT_GT(a.g, a.r + 0.5);
  EXPECT_GT(a.g, a.b + 0.5);
  EXPECT_GT(b.b, b.r + 0.9);
  EXPECT_GT(b.b, b.g + 0.9);
  EXPECT_GT(c.r, c.g + 0.9);
  EXPECT_GT(c.r, c.b + 0.9);
  const Rgb q = importanceColour(0.25);  // half way from green to blue
  EXPECT_NEAR(q.b, 0.5, 1e-12);
  EXPECT_EQ(importanceColour(-1.0).g, a.g);
  EXPECT_EQ(importanceColour(2.0).r, c.r);
}

TEST(ImportanceImage, ColoursFollowTheMap) {
  TestScene t;
  addSphere(t, Vec3(0, 0, 0), 1.0);
  t.scene.camera.direction = Vec3(-1.0, 0.0, -0.3);  // from +x: both halves in sight, either side of u = 0
  const int W = 240, H = 200;
  const PreparedScene prepared(t.scene, halfAndHalf(t.scene));
  const RgbImage img = importanceImage(prepared, W, H);
  ASSERT_EQ(img.width, W);
  ASSERT_EQ(img.height, H);
  // The same framing as the picture's.
  const SceneView view = prepareView(prepared, ViewRequest{t.scene.camera, W, H}, RenderOptions{});
  const Face& face = t.scene.objects[0].faces[0];
  int checked[2] = {0, 0};
  for (int i = 0; i < 16; ++i)
    for (int j = 1; j < 8; ++j) {
      const double u = 2.0 * M_PI * (i + 0.5) / 16.0, v = -M_PI / 2 + M_PI * j / 8.0;
      const int side = u < M_PI ? 0 : 1;
      if (std::abs(u - M_PI) < 0.6 || u < 0.6 || u > 2 * M_PI - 0.6) continue;  // away from the colour change
      const SurfacePoint sp = face.surface->evaluate(u, v);
      if (sp.f.n.dot(view.camera.toViewer(sp.d.p)) < 0.4) continue;  // seen squarely
      const ScreenPoint q = view.camera.project(sp.d.p);
      const int x = static_cast<int>(q.x), y = static_cast<int>(q.y);
      ASSERT_TRUE(x >= 0 && y >= 0 && x < W && y < H);
      const std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * W + x) * 3];
      if (side == 0) {
        EXPECT_GT(p[1], p[0] + 20) << "u " << u << " v " << v;
        EXPECT_GT(p[1], p[2] + 20) << "u " << u << " v " << v;
      } else {
        EXPECT_GT(p[0], p[1] + 20) << "u " << u << " v " << v;
        EXPECT_GT(p[0], p[2] + 20) << "u " << u << " v " << v;
      }
      ++checked[side];
    }
  EXPECT_GT(checked[0], 3);
  EXPECT_GT(checked[1], 3);
  // Corners are background.
  EXPECT_EQ(img.rgb[0], 255);
  EXPECT_EQ(img.rgb[img.rgb.size() - 1], 255);
}

TEST(ImportanceImage, ObjectsWithoutImportanceAreGrey) {
  TestScene t;
  addSphere(t, Vec3(0, 0, 0), 1.0);
  SceneImportance none;
  none.objects.resize(1);  // importance: false -> no maps
  const RgbImage img = importanceImage(PreparedScene(t.scene, none), 100, 100);
  const std::uint8_t* p = &img.rgb[(50 * 100 + 50) * 3];
  EXPECT_EQ(p[0], p[1]);
  EXPECT_EQ(p[1], p[2]);
  EXPECT_LT(p[0], 250);
}

TEST(ImportancePicture, WritesPngPdfSvgOfTheAskedSize) {
  SILIMP_NEED_TOOL("pdftoppm");
  SILIMP_NEED_TOOL("rsvg-convert");
  TestScene t;
  addSphere(t, Vec3(0, 0, 0), 1.0);
  const PreparedScene si(t.scene, halfAndHalf(t.scene));
  const std::filesystem::path dir = scratchDir("importance_picture");
  const std::string png = (dir / "map.png").string(), pdf = (dir / "map.pdf").string(),
                    svg = (dir / "map.svg").string();
  renderImportancePicture(si, png, 320, 200);
  renderImportancePicture(si, pdf, 320, 200);
  renderImportancePicture(si, svg, 320, 200);
  EXPECT_EQ(pngSize(png), std::make_pair(320, 200));
  EXPECT_TRUE(pdfRenders(pdf));
  EXPECT_TRUE(svgRenders(svg));
  EXPECT_THROW(renderImportancePicture(si, (dir / "map.bmp").string(), 320, 200), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "map.bmp"));
  EXPECT_THROW(renderImportancePicture(si, png, 10, 10), InputError);
}

}  // namespace
}  // namespace silimp::test
