// Line plots (render/Plot): series drawn where the axes mapping says, in their palette colours,
// ranges and ticks from the data, stacked magnitude/phase axes, SVG output with the expected
// elements, a golden image of an RAO-like plot, and input checks.
#include "core/Error.hpp"
#include "render/Plot.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

namespace flexwave {
namespace {

void expect_color_near(Rgba8 got, Rgba8 want, int tol, const std::string& where) {
  EXPECT_NEAR(got.r, want.r, tol) << where;
  EXPECT_NEAR(got.g, want.g, tol) << where;
  EXPECT_NEAR(got.b, want.b, tol) << where;
}

Rgba8 at(const PlotImage& p, int axes, double x, double y) {
  const Eigen::Vector2d q = p.axes[axes].to_pixel(x, y);
  return p.image.pixel(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())));
}

// A single-degree-of-freedom response |H| and phase against period, a stand-in for an RAO.
std::vector<PlotAxes> sdof_axes(int points) {
  PlotSeries mag1, mag2, ph1, ph2;
  mag1.label = "zeta = 0.1";
  mag2.label = "zeta = 0.3";
  mag2.style = LineStyle::dashed;
  ph1 = mag1;
  ph2 = mag2;
  for (int i = 0; i < points; ++i) {
    const double T = 2.0 + 18.0 * i / (points - 1), r = 8.0 / T;  // omega / omega_n
    for (int k = 0; k < 2; ++k) {
      const double zeta = k == 0 ? 0.1 : 0.3;
      const std::complex<double> h = 1.0 / std::complex<double>(1 - r * r, 2 * zeta * r);
      PlotSeries& m = k == 0 ? mag1 : mag2;
      PlotSeries& p = k == 0 ? ph1 : ph2;
      m.x.push_back(T);
      m.y.push_back(std::abs(h));
      p.x.push_back(T);
      p.y.push_back(std::arg(h) * 180 / std::numbers::pi);
    }
  }
  PlotAxes top, bottom;
  top.x_label = "period T (s)";
  top.y_label = "|H| (m/m)";
  top.series = {mag1, mag2};
  bottom.x_label = "period T (s)";
  bottom.y_label = "phase (deg)";
  bottom.series = {ph1, ph2};
  bottom.y_min = -180;
  bottom.y_max = 0;
  bottom.legend = false;
  return {top, bottom};
}

TEST(RenderPlot, SeriesAreDrawnWhereTheAxesMapThemInTheirColours) {
  PlotAxes ax;
  ax.x_label = "x (m)";
  ax.y_label = "y (m)";
  PlotSeries a, b;
  a.label = "flat";
  a.x = {0, 10};
  a.y = {1, 1};
  b.label = "ramp";
  b.x = {0, 10};
  b.y = {0, 4};
  ax.series = {a, b};
  PlotOptions o;
  o.title = "two lines";
  const PlotImage p = render_plot({ax}, o);
  EXPECT_EQ(p.image.width(), 900);
  EXPECT_EQ(p.image.height(), 650);
  ASSERT_EQ(p.axes.size(), 1u);
  const AxesView& v = p.axes[0];
  EXPECT_DOUBLE_EQ(v.x_min, 0.0);
  EXPECT_DOUBLE_EQ(v.x_max, 10.0);
  EXPECT_DOUBLE_EQ(v.y_min, 0.0);  // starts at zero: kept
  EXPECT_DOUBLE_EQ(v.y_max, 4.2);  // 5 % above the largest value
  // On the lines, away from the legend (top right) and from each other.
  expect_color_near(at(p, 0, 2.0, 1.0), plot_color(0), 10, "flat line");
  expect_color_near(at(p, 0, 5.0, 2.0), plot_color(1), 10, "ramp");
  expect_color_near(at(p, 0, 7.0, 2.8), plot_color(1), 10, "ramp");
  // Between them: background or a light grid line, never a series colour.
  const Rgba8 bg = at(p, 0, 3.3, 2.9);
  EXPECT_GT(bg.r, 200);
  EXPECT_GT(bg.g, 200);
  EXPECT_GT(bg.b, 200);
  // Ticks: round numbers covering the x range.
  ASSERT_GE(v.x_ticks.size(), 5u);
  EXPECT_DOUBLE_EQ(v.x_ticks.front(), 0.0);
  EXPECT_DOUBLE_EQ(v.x_ticks.back(), 10.0);
}

TEST(RenderPlot, MagnitudeAndPhaseStackWithoutOverlap) {
  const std::vector<PlotAxes> axes = sdof_axes(60);
  const PlotImage p = render_plot(axes, PlotOptions{});
  ASSERT_EQ(p.axes.size(), 2u);
  EXPECT_GT(p.axes[1].y0, p.axes[0].y0 + p.axes[0].height);
  EXPECT_DOUBLE_EQ(p.axes[0].x0, p.axes[1].x0);
  EXPECT_DOUBLE_EQ(p.axes[0].width, p.axes[1].width);
  EXPECT_DOUBLE_EQ(p.axes[1].y_min, -180.0);
  EXPECT_DOUBLE_EQ(p.axes[1].y_max, 0.0);
  // Resonance at T = 8 s: |H| = 1 / (2 zeta) = 5 for zeta = 0.1, the top of the range.
  EXPECT_NEAR(p.axes[0].y_max, 5.0 * 1.05, 0.05);
  // A phase sample well away from resonance, where the two curves are apart.
  const PlotSeries& ph = axes[1].series[0];
  expect_color_near(at(p, 1, ph.x[50], ph.y[50]), plot_color(0), 10, "phase sample");
}

TEST(RenderPlot, SvgHasTheSizeAndOnePathPerSeries) {
  const test::TempDir dir_tmp("render-plot-svg");
  const std::filesystem::path& dir = dir_tmp.path();
  PlotOptions o;
  o.width = 640;
  o.height = 480;
  o.title = "svg";
  const auto views = write_plot_svg(sdof_axes(30), o, dir / "plot.svg");
  ASSERT_EQ(views.size(), 2u);
  std::ifstream in(dir / "plot.svg");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string svg = ss.str();
  ASSERT_EQ(svg.rfind("<?xml", 0), 0u) << svg.substr(0, 80);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"640pt\""), std::string::npos);
  EXPECT_NE(svg.find("height=\"480pt\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  std::size_t paths = 0;
  for (std::size_t i = svg.find("<path"); i != std::string::npos; i = svg.find("<path", i + 1))
    ++paths;
  EXPECT_GE(paths, 4u);  // four series at least, plus frames and glyphs
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);  // the dashed series
  EXPECT_NE(svg.find("glyph"), std::string::npos);             // text as glyph outlines
  // The PNG of the same plot.
  write_plot_png(sdof_axes(30), o, dir / "plot.png");
  const Image back = Image::read_png(dir / "plot.png");
  EXPECT_EQ(back.width(), 640);
  EXPECT_EQ(back.height(), 480);
}

TEST(RenderPlot, BadInputIsAnInputError) {
  PlotAxes ax;
  PlotSeries s;
  s.x = {1, 2, 3};
  s.y = {1, 2};
  ax.series = {s};
  EXPECT_THROW(render_plot({ax}, PlotOptions{}), InputError);
  EXPECT_THROW(render_plot({}, PlotOptions{}), InputError);
  s.y = {1, 2, 3};
  ax.series = {s};
  PlotOptions o;
  o.width = 50;
  EXPECT_THROW(render_plot({ax}, o), InputError);
  // Non-finite y breaks the line rather than failing.
  ax.series[0].y[1] = std::nan("");
  EXPECT_NO_THROW(render_plot({ax}, PlotOptions{}));
}

// Regenerate with FLEXWAVE_UPDATE_GOLDEN=1 after an intended change, and look at it.
TEST(RenderPlot, GoldenImageOfAMagnitudePhasePlot) {
  PlotOptions o;
  o.width = 480;
  o.height = 360;
  o.title = "SDOF response";
  o.caption = "golden image";
  const PlotImage p = render_plot(sdof_axes(40), o);
  const auto golden = test::reference_data_dir() / "render_golden_plot.png";
  if (std::getenv("FLEXWAVE_UPDATE_GOLDEN")) {
    p.image.write_png(golden);
    GTEST_SKIP() << "wrote " << golden;
  }
  const ImageDifference d = compare_images(p.image, Image::read_png(golden));
  ASSERT_TRUE(d.same_size) << d.text();
  EXPECT_LT(d.mean_abs, 1.5) << d.text();
  EXPECT_LT(d.fraction_over, 0.01) << d.text();
}

}  // namespace
}  // namespace flexwave
