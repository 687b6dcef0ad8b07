#include "render/Plot.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "render/Annotation.hpp"
#include "render/CairoImage.hpp"

namespace flexwave {

using render_detail::Align;

Rgba8 plot_color(int i) {
  // Okabe-Ito without its yellow (too light on white): black, orange, sky blue, bluish green,
  // blue, vermillion, reddish purple.
  static constexpr std::array<Rgba8, 7> kPalette = {{{0, 0, 0, 255},
                                                     {230, 159, 0, 255},
                                                     {86, 180, 233, 255},
                                                     {0, 158, 115, 255},
                                                     {0, 114, 178, 255},
                                                     {213, 94, 0, 255},
                                                     {204, 121, 167, 255}}};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[((i % n) + n) % n];
}

void PlotOptions::validate() const {
  if (width < 120 || width > 8192 || height < 120 || height > 8192)
    throw InputError(
        "plot option 'width/height'",
        "size " + std::to_string(width) + " x " + std::to_string(height) + " is out of range",
        "use 120 to 8192 each way");
}

Eigen::Vector2d AxesView::to_pixel(double x, double y) const {
  return {x0 + (x - x_min) / (x_max - x_min) * width, y0 + (y_max - y) / (y_max - y_min) * height};
}

namespace {

void check(const std::vector<PlotAxes>& axes, const PlotOptions& opt) {
  opt.validate();
  if (axes.empty()) throw InputError("plot", "no axes to draw");
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (std::size_t s = 0; s < axes[a].series.size(); ++s) {
      const PlotSeries& ps = axes[a].series[s];
      const std::string where = "plot, axes " + std::to_string(a + 1) + ", series " +
                                std::to_string(s + 1) +
                                (ps.label.empty() ? "" : " (" + ps.label + ")");
      if (ps.x.empty() || ps.x.size() != ps.y.size())
        throw InputError(
            where,
            "x has " + std::to_string(ps.x.size()) + " values and y " + std::to_string(ps.y.size()),
            "give as many y values as x values, at least one");
      for (double v : ps.x)
        if (!std::isfinite(v)) throw InputError(where, "an x value is not finite");
    }
}

// Data range of one axis with the user's limits; a degenerate range is widened.
std::pair<double, double> axis_range(const PlotAxes& ax, bool y) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PlotSeries& s : ax.series)
    for (double v : (y ? s.y : s.x))
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (y && hi > lo) {
    const double pad = 0.05 * (hi - lo);
    lo -= lo == 0.0 ? 0.0 : pad;  // a magnitude plot keeps its zero
    hi += pad;
  }
  const std::optional<double>& umin = y ? ax.y_min : ax.x_min;
  const std::optional<double>& umax = y ? ax.y_max : ax.x_max;
  if (umin) lo = *umin;
  if (umax) hi = *umax;
  if (!(hi > lo)) {
    const double pad = std::max(std::abs(lo), 1.0) * 0.5;
    lo -= pad;
    hi += pad;
  }
  return {lo, hi};
}

void set_rgb(cairo_t* cr, Rgba8 c) {
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void set_dash(cairo_t* cr, LineStyle s, double lw) {
  if (s == LineStyle::dashed) {
    const double d[] = {6 * lw, 4 * lw};
    cairo_set_dash(cr, d, 2, 0);
  } else if (s == LineStyle::dotted) {
    const double d[] = {1.2 * lw, 2.5 * lw};
    cairo_set_dash(cr, d, 2, 0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

// Font size and line width of a plot, pixels (SVG: points), from its size.
struct PlotPen {
  double fs = 0;  // font size
  double lw = 0;  // base line width; series are drawn 1.6 lw wide
};

// The box of axes a of n stacked under the title, its data ranges and ticks.
AxesView place_axes(const PlotAxes& ax, int a, int n, const PlotOptions& opt, double fs) {
  const double W = opt.width, H = opt.height;
  const double top = opt.title.empty() ? 1.0 * fs : 2.6 * fs;
  const double bottom = opt.caption.empty() ? 0.5 * fs : 2.0 * fs;
  const double left = 6.0 * fs, right = 1.5 * fs;
  const double gap = 3.4 * fs;  // x tick labels and x label under each box
  const double box_h = (H - top - bottom - n * gap - (n - 1) * 0.6 * fs) / n;
  AxesView v;
  v.x0 = std::round(left) + 0.5;
  v.y0 = std::round(top + a * (box_h + gap + 0.6 * fs)) + 0.5;
  v.width = std::round(W - left - right);
  v.height = std::round(box_h);
  std::tie(v.x_min, v.x_max) = axis_range(ax, false);
  std::tie(v.y_min, v.y_max) = axis_range(ax, true);
  v.x_ticks = nice_ticks(v.x_min, v.x_max, 7);
  v.y_ticks = nice_ticks(v.y_min, v.y_max, 5);
  return v;
}

// Grid, box, ticks and their labels, and the axis labels (y rotated).
void draw_frame(cairo_t* cr, const PlotAxes& ax, const AxesView& v, double fs) {
  const double xstep = nice_step(v.x_min, v.x_max, 7), ystep = nice_step(v.y_min, v.y_max, 5);
  cairo_set_line_width(cr, 1.0);
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
  for (double t : v.x_ticks) {
    const double px = std::round(v.to_pixel(t, 0).x()) + 0.5;
    cairo_move_to(cr, px, v.y0);
    cairo_line_to(cr, px, v.y0 + v.height);
  }
  for (double t : v.y_ticks) {
    const double py = std::round(v.to_pixel(0, t).y()) + 0.5;
    cairo_move_to(cr, v.x0, py);
    cairo_line_to(cr, v.x0 + v.width, py);
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, v.x0, v.y0, v.width, v.height);
  cairo_stroke(cr);
  for (double t : v.x_ticks) {
    const double px = std::round(v.to_pixel(t, 0).x()) + 0.5;
    cairo_move_to(cr, px, v.y0 + v.height);
    cairo_line_to(cr, px, v.y0 + v.height - 0.4 * fs);
    cairo_stroke(cr);
    render_detail::draw_text(cr, format_tick(t, xstep), px, v.y0 + v.height + 1.2 * fs, fs,
                             Align::center);
  }
  for (double t : v.y_ticks) {
    const double py = std::round(v.to_pixel(0, t).y()) + 0.5;
    cairo_move_to(cr, v.x0, py);
    cairo_line_to(cr, v.x0 + 0.4 * fs, py);
    cairo_stroke(cr);
    render_detail::draw_text(cr, format_tick(t, ystep), v.x0 - 0.4 * fs, py + 0.35 * fs, fs,
                             Align::right);
  }
  render_detail::draw_text(cr, ax.x_label, v.x0 + 0.5 * v.width, v.y0 + v.height + 2.6 * fs, fs,
                           Align::center);
  cairo_save(cr);
  cairo_translate(cr, v.x0 - 4.6 * fs, v.y0 + 0.5 * v.height);
  cairo_rotate(cr, -std::numbers::pi / 2);
  render_detail::draw_text(cr, ax.y_label, 0, 0, fs, Align::center);
  cairo_restore(cr);
}

// Colour and dash of series s of an axes (its own colour, or its position in the palette).
void set_series_pen(cairo_t* cr, const PlotSeries& ps, std::size_t s, double lw) {
  set_rgb(cr, plot_color(ps.color >= 0 ? ps.color : static_cast<int>(s)));
  cairo_set_line_width(cr, 1.6 * lw);
  set_dash(cr, ps.style, 1.6 * lw);
}

// The series as lines broken at non-finite y, with dots where asked (or for a single point),
// clipped to the box.
void draw_series(cairo_t* cr, const PlotAxes& ax, const AxesView& v, double lw) {
  cairo_save(cr);
  cairo_rectangle(cr, v.x0, v.y0, v.width, v.height);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t s = 0; s < ax.series.size(); ++s) {
    const PlotSeries& ps = ax.series[s];
    set_series_pen(cr, ps, s, lw);
    bool pen_down = false;
    for (std::size_t i = 0; i < ps.x.size(); ++i) {
      if (!std::isfinite(ps.y[i])) {
        pen_down = false;
        continue;
      }
      const Eigen::Vector2d p = v.to_pixel(ps.x[i], ps.y[i]);
      if (pen_down)
        cairo_line_to(cr, p.x(), p.y());
      else
        cairo_move_to(cr, p.x(), p.y());
      pen_down = true;
    }
    cairo_stroke(cr);
    if (ps.markers || ps.x.size() == 1) {
      for (std::size_t i = 0; i < ps.x.size(); ++i) {
        if (!std::isfinite(ps.y[i])) continue;
        const Eigen::Vector2d p = v.to_pixel(ps.x[i], ps.y[i]);
        cairo_new_sub_path(cr);
        cairo_arc(cr, p.x(), p.y(), 2.2 * lw, 0, 2 * std::numbers::pi);
      }
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
}

// The legend, top right inside the box: a line sample and the label of each labelled series.
void draw_legend(cairo_t* cr, const PlotAxes& ax, const AxesView& v, const PlotPen& pen) {
  const double fs = pen.fs;
  std::vector<std::size_t> listed;
  double wmax = 0;
  for (std::size_t s = 0; s < ax.series.size(); ++s)
    if (!ax.series[s].label.empty()) {
      listed.push_back(s);
      wmax = std::max(wmax, render_detail::text_width(cr, ax.series[s].label, 0.9 * fs));
    }
  if (listed.empty()) return;
  const double row = 1.35 * fs, sample = 2.6 * fs;
  const double lw_box = wmax + sample + 1.6 * fs, lh_box = listed.size() * row + 0.6 * fs;
  const double bx = v.x0 + v.width - lw_box - 0.6 * fs, by = v.y0 + 0.6 * fs;
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, bx, by, lw_box, lh_box);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (std::size_t r = 0; r < listed.size(); ++r) {
    const PlotSeries& ps = ax.series[listed[r]];
    const double y = by + 0.3 * fs + (r + 0.5) * row;
    set_series_pen(cr, ps, listed[r], pen.lw);
    cairo_move_to(cr, bx + 0.5 * fs, y);
    cairo_line_to(cr, bx + 0.5 * fs + sample, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    render_detail::draw_text(cr, ps.label, bx + 1.0 * fs + sample, y + 0.32 * fs, 0.9 * fs);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

std::vector<AxesView> draw_plot(cairo_t* cr, const std::vector<PlotAxes>& axes,
                                const PlotOptions& opt) {
  const double W = opt.width, H = opt.height;
  PlotPen pen;
  pen.fs = std::clamp(0.022 * std::min(W, 1.3 * H), 9.0, 26.0);
  pen.lw = std::max(1.0, pen.fs / 8.0);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  cairo_set_source_rgb(cr, 0, 0, 0);
  if (!opt.title.empty())
    render_detail::draw_text(cr, opt.title, 0.5 * W, 1.6 * pen.fs, 1.25 * pen.fs, Align::center,
                             true);
  if (!opt.caption.empty())
    render_detail::draw_text(cr, opt.caption, 0.5 * W, H - 0.7 * pen.fs, 0.9 * pen.fs,
                             Align::center);

  const int n = static_cast<int>(axes.size());
  std::vector<AxesView> views(n);
  for (int a = 0; a < n; ++a) {
    views[a] = place_axes(axes[a], a, n, opt, pen.fs);
    draw_frame(cr, axes[a], views[a], pen.fs);
    draw_series(cr, axes[a], views[a], pen.lw);
    if (axes[a].legend) draw_legend(cr, axes[a], views[a], pen);
  }
  return views;
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

PlotImage render_plot(const std::vector<PlotAxes>& axes, const PlotOptions& opt) {
  check(axes, opt);
  render_detail::SurfacePtr surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, opt.width, opt.height));
  render_detail::ContextPtr cr(cairo_create(surface.get()));
  PlotImage out;
  out.axes = draw_plot(cr.get(), axes, opt);
  cr.reset();
  out.image = render_detail::from_cairo_surface(surface.get());
  return out;
}

void write_plot_png(const std::vector<PlotAxes>& axes, const PlotOptions& opt,
                    const std::filesystem::path& path) {
  render_plot(axes, opt).image.write_png(path);
}

std::vector<AxesView> write_plot_svg(const std::vector<PlotAxes>& axes, const PlotOptions& opt,
                                     const std::filesystem::path& path) {
  check(axes, opt);
  std::string bytes;
  std::vector<AxesView> views;
  {
    render_detail::SurfacePtr surface(
        cairo_svg_surface_create_for_stream(append_to_string, &bytes, opt.width, opt.height));
    render_detail::ContextPtr cr(cairo_create(surface.get()));
    views = draw_plot(cr.get(), axes, opt);
    cr.reset();
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
      throw InputError(path.string(), "SVG output failed");
  }
  write_atomically(path, [&](std::ostream& out) { out.write(bytes.data(), bytes.size()); });
  return views;
}

}  // namespace flexwave
