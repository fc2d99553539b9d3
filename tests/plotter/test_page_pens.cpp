// Pages and pens: the named sizes against their standards (ISO 216, ANSI),
// the fit of a picture inside the margins, the pen table and its overrides.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "plotter/page.hpp"
#include "plotter/pens.hpp"

namespace silimp::test {
namespace {

TEST(Page, NamedSizesAreTheStandardOnes) {
  struct Row {
    const char* name;
    double w, h;
  };
  for (const Row& r : {Row{"a4", 210, 297}, Row{"A3", 297, 420}, Row{"a5", 148, 210}, Row{"letter", 215.9, 279.4},
                       Row{"Tabloid", 279.4, 431.8}, Row{"300x200mm", 300, 200}, Row{"11x8.5in", 279.4, 215.9}}) {
    const PageSpec p = parsePage(r.name);
    EXPECT_NEAR(p.widthMm, r.w, 1e-9) << r.name;
    EXPECT_NEAR(p.heightMm, r.h, 1e-9) << r.name;
  }
  for (const char* bad : {"a9", "", "300x200", "300x200cm", "x200mm", "5x5mm", "1e9x3mm", "300x200mmm", "nanxnanmm"})
    EXPECT_THROW(parsePage(bad), InputError) << bad;
}

TEST(Page, FitKeepsProportionsCentredWithinTheMargins) {
  struct Row {
    int w, h;
    Orientation o;
    bool landscape;
  };
  for (const Row& r : {Row{1024, 1024, Orientation::Auto, false}, Row{1600, 900, Orientation::Auto, true},
                       Row{900, 1600, Orientation::Auto, false}, Row{1600, 900, Orientation::Portrait, false},
                       Row{500, 900, Orientation::Landscape, true}, Row{16, 16384, Orientation::Auto, false}}) {
    PageSpec a4 = parsePage("a4");
    a4.orientation = r.o;
    a4.marginMm = 12;
    const PageFit f = fitPage(a4, r.w, r.h);
    EXPECT_EQ(f.widthMm > f.heightMm, r.landscape);
    EXPECT_NEAR(std::min(f.widthMm, f.heightMm), 210, 1e-9);
    const Vec2 lo = f.toPage(Vec2(0, 0)), hi = f.toPage(Vec2(r.w, r.h));
    EXPECT_GE(lo.minCoeff(), 12 - 1e-9);
    EXPECT_LE(hi.x(), f.widthMm - 12 + 1e-9);
    EXPECT_LE(hi.y(), f.heightMm - 12 + 1e-9);
    // Centred, and touching the margins on one side pair at least.
    EXPECT_NEAR(lo.x(), f.widthMm - hi.x(), 1e-9);
    EXPECT_NEAR(lo.y(), f.heightMm - hi.y(), 1e-9);
    EXPECT_TRUE(std::abs(lo.x() - 12) < 1e-9 || std::abs(lo.y() - 12) < 1e-9);
    EXPECT_NEAR((hi.x() - lo.x()) / (hi.y() - lo.y()), double(r.w) / r.h, 1e-9);
  }
  PageSpec tight = parsePage("a6");
  tight.marginMm = 60;
  EXPECT_THROW(fitPage(tight, 100, 100), InputError);
}

TEST(Pens, DefaultsOverridesAndBadSpecs) {
  PenTable t = defaultPens();
  EXPECT_EQ(t.kindPen[static_cast<int>(StrokeKind::Silhouette)], 1);
  EXPECT_EQ(t.kindPen[static_cast<int>(StrokeKind::Isocline)], 2);
  EXPECT_EQ(t.kindPen[static_cast<int>(StrokeKind::Orthocline)], 3);
  EXPECT_EQ(t.hiddenPen, 4);
  EXPECT_DOUBLE_EQ(t.pen(1).widthMm, 0.5);

  setPen(t, "2:0.25:#ff8000");
  EXPECT_DOUBLE_EQ(t.pen(2).widthMm, 0.25);
  EXPECT_DOUBLE_EQ(t.pen(2).color.r, 1.0);
  EXPECT_NEAR(t.pen(2).color.g, 128 / 255.0, 1e-12);
  setPen(t, "7:1.2");
  EXPECT_DOUBLE_EQ(t.pen(7).widthMm, 1.2);
  EXPECT_EQ(t.pens.size(), 5u);
  EXPECT_EQ(t.pens.back().number, 7);

  mapPens(t, "isocline=7,hidden=6,silhouette=2");
  EXPECT_EQ(t.kindPen[static_cast<int>(StrokeKind::Isocline)], 7);
  EXPECT_EQ(t.kindPen[static_cast<int>(StrokeKind::Silhouette)], 2);
  EXPECT_EQ(t.hiddenPen, 6);
  EXPECT_DOUBLE_EQ(t.pen(6).widthMm, 0.3);  // defined on first use
  EXPECT_THROW(t.pen(8), InputError);

  for (const char* bad : {"0:0.3", "9:0.3", "2", "2:", "2:abc", "2:0.01", "2:0.3:red", "2:0.3:#12345", "x:0.3"})
    EXPECT_THROW(setPen(t, bad), InputError) << bad;
  for (const char* bad : {"isocline", "isocline=9", "outline=1", "silhouette=x"})
    EXPECT_THROW(mapPens(t, bad), InputError) << bad;
}

}  // namespace
}  // namespace silimp::test
