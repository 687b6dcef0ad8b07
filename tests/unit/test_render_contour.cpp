// Off-screen contour images (render/ContourRenderer): known fields on known meshes, read back at
// known screen positions. A linear field on a plane seen square on must show the colour map's
// colour of the field value at every interior point (node interpolation is in value, so exactly
// linear); a field equal to z on the hemisphere seen from below covers the projected disc and is
// darkest (lowest) at the pole; the colour bar's end values are the field's range; several meshes
// share one colour scale and one length scale. A golden image guards the look as a whole.
#include "core/Error.hpp"
#include "core/generators/HemisphereGenerator.hpp"
#include "core/generators/PlateGenerator.hpp"
#include "render/ContourRenderer.hpp"
#include "support/TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

namespace flexwave {
namespace {

void expect_color_near(Rgba8 got, Rgba8 want, int tol, const std::string& where) {
  EXPECT_NEAR(got.r, want.r, tol) << where;
  EXPECT_NEAR(got.g, want.g, tol) << where;
  EXPECT_NEAR(got.b, want.b, tol) << where;
}

Rgba8 pixel_at(const ContourImage& img, int panel, const Eigen::Vector3d& p) {
  const Eigen::Vector2d q = img.panels[panel].to_pixel(p);
  return img.image.pixel(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())));
}

bool is_background(Rgba8 c) { return c.r == 255 && c.g == 255 && c.b == 255; }

ContourOptions top_view(int w, int h) {
  ContourOptions o;
  o.width = w;
  o.height = h;
  o.camera = Camera::preset(CameraPreset::top);
  o.edges = false;
  return o;
}

TEST(RenderContour, LinearNodeFieldOnAPlaneShowsTheMapColourOfTheValue) {
  ContourPanel p;
  p.mesh = generate_plate(10.0, 5.0, 10, 5);
  p.location = FieldLocation::node;
  p.values = p.mesh.nodes.col(0);  // f = x, 0 .. 10
  ContourOptions o = top_view(640, 400);
  o.field = "f";
  o.units = "m";
  const ContourImage img = render_contours({p}, o);  // lighting on: square on = exact colour

  EXPECT_EQ(img.image.width(), 640);
  EXPECT_EQ(img.image.height(), 400);
  EXPECT_EQ(img.color_map, ColorMapKind::viridis);  // one sign
  EXPECT_DOUBLE_EQ(img.range_min, 0.0);
  EXPECT_DOUBLE_EQ(img.range_max, 10.0);
  const ColorMap map(ColorMapKind::viridis);
  for (double x : {0.3, 1.7, 2.5, 4.05, 5.0, 6.66, 8.2, 9.7})
    for (double y : {0.4, 2.3, 4.6}) {
      const std::string where = "x = " + std::to_string(x) + ", y = " + std::to_string(y);
      expect_color_near(pixel_at(img, 0, {x, y, 0}), map.at8(x / 10.0), 3, where);
    }
  // Outside the plate: background.
  EXPECT_TRUE(is_background(pixel_at(img, 0, {-0.4, 2.5, 0})));
  EXPECT_TRUE(is_background(pixel_at(img, 0, {5.0, 5.3, 0})));
  // The colour bar: the map's top colour at the top, its bottom colour at the bottom.
  const auto [bx, by, bw, bh] = img.color_bar;
  ASSERT_GT(bw, 4);
  ASSERT_GT(bh, 50);
  expect_color_near(img.image.pixel(bx + bw / 2, by + 1), map.at8(1.0), 4, "bar top");
  expect_color_near(img.image.pixel(bx + bw / 2, by + bh - 2), map.at8(0.0), 4, "bar bottom");
  expect_color_near(img.image.pixel(bx + bw / 2, by + bh / 2), map.at8(0.5), 6, "bar middle");
  // Ticks between the ends are round numbers inside the range.
  ASSERT_FALSE(img.ticks.empty());
  for (double t : img.ticks) {
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 10.0);
    EXPECT_NEAR(t, std::round(t), 1e-12);
  }
}

TEST(RenderContour, ElementFieldIsConstantOnEachElement) {
  ContourPanel p;
  p.mesh = generate_plate(10.0, 5.0, 10, 5);
  p.values.resize(p.mesh.element_count());
  for (int e = 0; e < p.mesh.element_count(); ++e) p.values[e] = p.mesh.element_centroid(e).x();
  const ContourImage img = render_contours({p}, top_view(640, 400));
  EXPECT_DOUBLE_EQ(img.range_min, 0.5);
  EXPECT_DOUBLE_EQ(img.range_max, 9.5);
  const ColorMap map(ColorMapKind::viridis);
  for (int e = 0; e < p.mesh.element_count(); e += 3) {
    const Eigen::Vector3d c = p.mesh.element_centroid(e);
    const Rgba8 want = map.at8((c.x() - 0.5) / 9.0);
    // The centre and a point near a corner of the same element have the same colour.
    expect_color_near(pixel_at(img, 0, c), want, 2, "element " + std::to_string(e));
    expect_color_near(pixel_at(img, 0, c + Eigen::Vector3d(0.4, -0.4, 0)), want, 2,
                      "corner of element " + std::to_string(e));
  }
}

TEST(RenderContour, SignedFieldGetsTheDivergingMapOnASymmetricRange) {
  ContourPanel p;
  p.mesh = generate_plate(10.0, 5.0, 10, 5);
  p.location = FieldLocation::node;
  p.values = p.mesh.nodes.col(0).array() - 2.0;  // -2 .. 8
  ContourOptions o = top_view(500, 300);
  o.lighting = false;
  const ContourImage img = render_contours({p}, o);
  EXPECT_EQ(img.color_map, ColorMapKind::cool_warm);
  EXPECT_DOUBLE_EQ(img.range_min, -8.0);
  EXPECT_DOUBLE_EQ(img.range_max, 8.0);
  const ColorMap map(ColorMapKind::cool_warm);
  // Zero (x = 2) is the grey middle; x = 10 (f = 8) the red end.
  expect_color_near(pixel_at(img, 0, {2.0, 2.5, 0}), map.at8(0.5), 3, "zero");
  expect_color_near(pixel_at(img, 0, {9.9, 2.5, 0}), map.at8((7.9 + 8.0) / 16.0), 3, "f = 7.9");
  // An explicit range wins and values beyond it clamp to the ends.
  o.range_min = -1.0;
  o.range_max = 1.0;
  const ContourImage clamped = render_contours({p}, o);
  EXPECT_DOUBLE_EQ(clamped.range_min, -1.0);
  EXPECT_DOUBLE_EQ(clamped.range_max, 1.0);
  expect_color_near(pixel_at(clamped, 0, {8.0, 2.5, 0}), map.at8(1.0), 3, "clamped high");
  expect_color_near(pixel_at(clamped, 0, {0.2, 2.5, 0}), map.at8(0.0), 3, "clamped low");
}

TEST(RenderContour, HemisphereColouredByZCoversItsDiscAndShowsZ) {
  HemisphereGeometry g;
  g.radius = 45.0;
  ContourPanel p;
  p.mesh = generate_hemisphere_surface(g, 24, 18);
  p.location = FieldLocation::node;
  p.values = p.mesh.nodes.col(2);  // f = z, -45 .. 0
  ContourOptions o;
  o.width = 600;
  o.height = 500;
  o.camera = Camera::preset(CameraPreset::bottom);
  o.edges = false;
  o.lighting = false;
  o.supersample = 1;  // whole pixels for the area count
  const ContourImage img = render_contours({p}, o);
  EXPECT_DOUBLE_EQ(img.range_min, -45.0);
  EXPECT_DOUBLE_EQ(img.range_max, 0.0);

  // Covered pixels against the projected area of the faceted mesh: the waterline polygon of 24
  // sides, (24 / 2) R^2 sin(2 pi / 24), times the squared pixels per metre.
  const PanelView& v = img.panels[0];
  const double ppm = (v.to_pixel({1, 0, 0}) - v.to_pixel({0, 0, 0})).norm();
  const double expected = 12.0 * 45.0 * 45.0 * std::sin(2 * std::numbers::pi / 24) * ppm * ppm;
  int covered = 0;
  for (int y = v.y0; y < v.y0 + v.height; ++y)
    for (int x = v.x0; x < v.x0 + v.width; ++x) covered += !is_background(img.image.pixel(x, y));
  EXPECT_NEAR(covered / expected, 1.0, 0.01) << covered << " pixels, expected " << expected;
  // The disc is most of the panel's short side: the fit leaves an 8 % margin.
  EXPECT_NEAR(2 * 45.0 * ppm, 0.92 * std::min(v.width, v.height), 1.5);

  const ColorMap map(ColorMapKind::viridis);
  expect_color_near(pixel_at(img, 0, {0, 0, -45}), map.at8(0.0), 3, "pole");
  // Nodes at mid latitudes: the field there is the node's z.
  for (int i = 0; i < p.mesh.node_count(); i += 37) {
    const Eigen::Vector3d q = p.mesh.nodes.row(i);
    if (q.z() > -10.0 || q.z() < -40.0) continue;
    expect_color_near(pixel_at(img, 0, q), map.at8((q.z() + 45.0) / 45.0), 6,
                      "node " + std::to_string(i));
  }
  // Beyond the rim: background.
  EXPECT_TRUE(is_background(pixel_at(img, 0, {47, 0, 0})));
  EXPECT_TRUE(is_background(pixel_at(img, 0, {0, -47, 0})));
}

TEST(RenderContour, MeshesSideBySideShareTheColourAndLengthScales) {
  ContourPanel a, b;
  a.mesh = generate_plate(10.0, 5.0, 10, 5);
  a.location = FieldLocation::node;
  a.values = a.mesh.nodes.col(0) / 10.0;  // 0 .. 1
  a.label = "fluid mesh";
  b = a;
  b.values *= 2.0;  // 0 .. 2
  b.label = "structural mesh";
  ContourOptions o = top_view(900, 360);
  o.title = "two meshes";
  o.caption = "case, field, period";
  const ContourImage img = render_contours({a, b}, o);
  ASSERT_EQ(img.panels.size(), 2u);
  EXPECT_DOUBLE_EQ(img.range_min, 0.0);
  EXPECT_DOUBLE_EQ(img.range_max, 2.0);
  const ColorMap map(ColorMapKind::viridis);
  // Value 1 at x = 10 in panel a and at x = 5 in panel b: the same colour.
  expect_color_near(pixel_at(img, 0, {9.8, 2.5, 0}), map.at8(0.49), 3, "panel a");
  expect_color_near(pixel_at(img, 1, {4.9, 2.5, 0}), map.at8(0.49), 3, "panel b");
  // Panel b lies right of panel a and both meshes have the same size on screen.
  EXPECT_GE(img.panels[1].x0, img.panels[0].x0 + img.panels[0].width);
  const auto size = [&](int k) {
    return img.panels[k].to_pixel({10, 0, 0}).x() - img.panels[k].to_pixel({0, 0, 0}).x();
  };
  EXPECT_NEAR(size(0), size(1), 1e-9);
  EXPECT_GT(size(0), 100.0);
  // Title, labels and caption put dark pixels into their bands.
  const auto dark_in_rows = [&](int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < img.panels[0].width * 2; ++x) {
        const Rgba8 c = img.image.pixel(x, y);
        n += c.r < 100 && c.g < 100 && c.b < 100;
      }
    return n;
  };
  EXPECT_GT(dark_in_rows(0, img.panels[0].y0), 20);
  EXPECT_GT(dark_in_rows(img.panels[0].y0 + img.panels[0].height, img.image.height()), 40);
}

TEST(RenderContour, ModeShapePanelMovesTheNodesAndColoursByDisplacement) {
  const SurfaceMesh plate = generate_plate(10.0, 5.0, 10, 5);
  Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(plate.node_count(), 3);
  u.col(2) = plate.nodes.col(0) / 10.0;  // w = x / L, max 1
  const ContourPanel p = mode_shape_panel(plate, u, 0.0, "mode 7");
  EXPECT_EQ(p.location, FieldLocation::node);
  EXPECT_NEAR(p.values.maxCoeff(), 1.0, 1e-12);
  // Auto scale: the largest displacement is 8 % of the largest dimension (10 m).
  EXPECT_NEAR(p.mesh.nodes.col(2).maxCoeff(), 0.8, 1e-12);
  const ContourPanel q = mode_shape_panel(plate, u, 2.0);
  EXPECT_NEAR(q.mesh.nodes.col(2).maxCoeff(), 2.0, 1e-12);
  EXPECT_THROW(mode_shape_panel(plate, Eigen::MatrixX3d::Zero(3, 3)), InputError);
  ContourOptions o;
  o.width = 400;
  o.height = 300;
  o.camera = Camera::preset(CameraPreset::side);
  const ContourImage img = render_contours({p}, o);
  // Seen from the side the deformed plate rises to the right: its right end is higher on screen.
  EXPECT_LT(img.panels[0].to_pixel(p.mesh.nodes.row(10)).y(),
            img.panels[0].to_pixel(p.mesh.nodes.row(0)).y() - 10.0);
}

TEST(RenderContour, BadInputIsAnInputError) {
  ContourPanel p;
  p.mesh = generate_plate(1.0, 1.0, 2, 2);
  p.values = Eigen::VectorXd::Zero(3);  // 4 elements
  EXPECT_THROW(render_contours({p}, ContourOptions{}), InputError);
  p.values = Eigen::VectorXd::Zero(4);
  p.values[2] = std::nan("");
  try {
    render_contours({p}, ContourOptions{});
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("element 3"), std::string::npos) << e.what();
  }
  p.values[2] = 0.0;
  ContourOptions o;
  o.width = 10;
  EXPECT_THROW(render_contours({p}, o), InputError);
  o = ContourOptions{};
  o.camera.up = o.camera.direction;
  EXPECT_THROW(render_contours({p}, o), InputError);
  EXPECT_THROW(render_contours({}, ContourOptions{}), InputError);
}

// The whole look (lighting, edges, labels, colour bar) against a committed image. Regenerate with
// FLEXWAVE_UPDATE_GOLDEN=1 after an intended change, and look at it.
TEST(RenderContour, GoldenImageOfALitHemisphere) {
  HemisphereGeometry g;
  g.radius = 45.0;
  ContourPanel p;
  p.mesh = generate_hemisphere_surface(g, 16, 8);
  p.location = FieldLocation::node;
  p.values = p.mesh.nodes.col(0);  // signed: diverging map
  p.label = "hemisphere, 128 panels";
  ContourOptions o;
  o.width = 360;
  o.height = 240;
  o.title = "f = x on the hemisphere";
  o.caption = "golden image";
  o.field = "f";
  o.units = "m";
  const ContourImage img = render_contours({p}, o);
  const auto golden = test::reference_data_dir() / "render_golden_contour.png";
  if (std::getenv("FLEXWAVE_UPDATE_GOLDEN")) {
    img.image.write_png(golden);
    GTEST_SKIP() << "wrote " << golden;
  }
  const ImageDifference d = compare_images(img.image, Image::read_png(golden));
  ASSERT_TRUE(d.same_size) << d.text();
  EXPECT_LT(d.mean_abs, 1.5) << d.text();
  EXPECT_LT(d.fraction_over, 0.01) << d.text();
}

}  // namespace
}  // namespace flexwave
