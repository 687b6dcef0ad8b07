#include "pipeline/ImagesStage.hpp"

#include <algorithm>
#include <cctype>
#include <complex>
#include <cstdio>
#include <numbers>

#include "render/ContourRenderer.hpp"
#include "render/Plot.hpp"

namespace flexwave {

std::vector<std::filesystem::path> write_mode_images(const CaseSpec& c, const ModesOutcome& m,
                                                     const std::filesystem::path& out_dir, Log& log,
                                                     const ModeImageOptions& opt) {
  std::vector<std::filesystem::path> files;
  const SurfaceMesh& mesh = m.model.mesh;
  if (mesh.element_count() == 0) return files;
  const int n = mesh.node_count();
  const int first = m.modes.rigid_modes;
  const int last = std::min<int>(static_cast<int>(m.modes.omega.size()), first + opt.max_modes);
  for (int j = first; j < last; ++j) {
    // Mesh nodes are the first finite-element nodes; translations are dofs 0..2 of each.
    Eigen::MatrixX3d u(n, 3);
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) u(i, d) = m.modes.shapes(6 * i + d, j);
    char label[96], title[160], file[32];
    std::snprintf(label, sizeof label, "structural mesh, %d elements", mesh.element_count());
    const double f = m.modes.omega(j) / (2 * std::numbers::pi);
    const auto& types = m.summary["mode_types"];
    const std::string kind = types.is_array() && j < static_cast<int>(types.size())
                                 ? types[static_cast<std::size_t>(j)].get<std::string>()
                                 : m.modes.kind[j];
    std::snprintf(title, sizeof title, "%s: dry mode %d, %.4g Hz (%s)", c.name.c_str(), j + 1, f,
                  kind.c_str());
    std::snprintf(file, sizeof file, "mode_%02d.png", j + 1);
    ContourOptions o;
    o.width = opt.width;
    o.height = opt.height;
    o.camera = Camera::preset(CameraPreset::iso_above);
    // Element outlines only where they stay apart (about 12 x 12 pixels per element or more).
    o.edges = mesh.element_count() * 150 <= opt.width * opt.height;
    o.title = title;
    o.caption = "deformed shape (exaggerated), |u| per unit modal amplitude (normalisation '" +
                m.modes.normalisation[j] + "')";
    o.field = "|u|";
    o.units = "m";
    const ContourImage img = render_contours({mode_shape_panel(mesh, u, 0.0, label)}, o);
    const std::filesystem::path path = out_dir / "images" / file;
    img.image.write_png(path);
    files.push_back(path);
  }
  log.info("images",
           std::to_string(files.size()) + " mode-shape images in " + (out_dir / "images").string());
  return files;
}

std::vector<std::filesystem::path> write_rao_plots(const CaseSpec& c,
                                                   const std::vector<double>& periods,
                                                   const std::vector<Eigen::MatrixXcd>& motions,
                                                   const std::filesystem::path& out_dir, Log& log) {
  static constexpr const char* kNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::vector<std::filesystem::path> files;
  if (periods.empty() || motions.size() != periods.size() || motions.front().cols() == 0)
    return files;
  const int nh = static_cast<int>(motions.front().cols());
  // Periods in increasing order.
  std::vector<std::size_t> order(periods.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return periods[a] < periods[b]; });
  for (int i = 0; i < 6; ++i) {
    double largest = 0.0;
    for (const Eigen::MatrixXcd& m : motions)
      largest = std::max(largest, m.row(i).cwiseAbs().maxCoeff());
    if (largest < 1e-9) {  // zero by symmetry at every period and heading: nothing to show
      log.info("plots",
               std::string(kNames[i]) + " RAO is zero at every period and heading: no plot");
      continue;
    }
    const bool rot = i >= 3;
    const double scale = rot ? 180.0 / std::numbers::pi : 1.0;
    PlotAxes mag, ph;
    mag.x_label = ph.x_label = "wave period T (s)";
    mag.y_label = std::string("|") + kNames[i] + "| / A (" + (rot ? "deg/m" : "m/m") + ")";
    ph.y_label = "phase lead (deg)";
    ph.y_min = -180.0;
    ph.y_max = 180.0;
    ph.legend = false;
    for (int h = 0; h < nh; ++h) {
      PlotSeries sm, sp;
      char label[64];
      std::snprintf(label, sizeof label, "heading %g deg",
                    c.headings_deg[static_cast<std::size_t>(h)]);
      sm.label = label;
      sm.markers = true;
      sm.color = sp.color = h;
      sp.markers = true;
      for (std::size_t k : order) {
        const std::complex<double> x = motions[k](i, h);
        sm.x.push_back(periods[k]);
        sm.y.push_back(scale * std::abs(x));
        sp.x.push_back(periods[k]);
        // The phase of a motion that vanishes (by symmetry) is noise: left out.
        sp.y.push_back(std::abs(x) > 1e-9 ? -std::arg(x) * 180.0 / std::numbers::pi : std::nan(""));
      }
      mag.series.push_back(std::move(sm));
      ph.series.push_back(std::move(sp));
    }
    PlotOptions po;
    po.title = c.name + ": " + kNames[i] + " RAO (rigid body, fluid path)";
    po.caption = "per m of wave amplitude; phase = lead over the wave elevation at the origin";
    const std::filesystem::path base = out_dir / "plots" / (std::string("rao_") + kNames[i]);
    write_plot_png({mag, ph}, po, base.string() + ".png");
    write_plot_svg({mag, ph}, po, base.string() + ".svg");
    files.push_back(base.string() + ".png");
    files.push_back(base.string() + ".svg");
  }
  log.info("plots", std::to_string(files.size()) + " RAO plots in " + (out_dir / "plots").string());
  return files;
}

namespace {

// One quantity against period on both paths: value(frequency, heading, path) per m of wave.
template <class Value>
std::vector<std::filesystem::path> path_plot(const CaseSpec& c, const ResponseOutcome& r,
                                             const std::string& title, const std::string& y_label,
                                             double scale, Value value,
                                             const std::filesystem::path& base) {
  std::vector<const ResponseFrequency*> f;
  for (const auto& x : r.frequencies)
    if (x.solved) f.push_back(&x);
  std::sort(f.begin(), f.end(), [](auto* a, auto* b) { return a->period < b->period; });
  if (f.empty() || c.headings_deg.empty()) return {};
  double largest = 0;
  for (const auto* x : f)
    for (std::size_t h = 0; h < c.headings_deg.size(); ++h)
      largest = std::max(largest, std::abs(value(*x, static_cast<int>(h), 0)));
  if (largest < 1e-12) return {};  // zero at every period and heading (symmetry)
  PlotAxes mag;
  mag.x_label = "wave period T (s)";
  mag.y_label = y_label;
  for (std::size_t h = 0; h < c.headings_deg.size(); ++h)
    for (int path = 0; path < 2; ++path) {
      PlotSeries s;
      char label[80];
      std::snprintf(label, sizeof label, "%g deg, %s path", c.headings_deg[h],
                    path == 0 ? "fluid" : "structural");
      s.label = label;
      s.color = static_cast<int>(h);
      s.style = path == 0 ? LineStyle::solid : LineStyle::dashed;
      s.markers = path == 1;
      for (const auto* x : f) {
        s.x.push_back(x->period);
        s.y.push_back(scale * std::abs(value(*x, static_cast<int>(h), path)));
      }
      mag.series.push_back(std::move(s));
    }
  PlotOptions po;
  po.title = c.name + ": " + title;
  po.caption = "per m of wave amplitude; solid: fluid path, dashed with markers: structural path";
  write_plot_png({mag}, po, base.string() + ".png");
  write_plot_svg({mag}, po, base.string() + ".svg");
  return {base.string() + ".png", base.string() + ".svg"};
}

std::string file_token(std::string s) {
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

}  // namespace

std::vector<std::filesystem::path> write_response_plots(const CaseSpec& c, const ResponseOutcome& r,
                                                        const std::vector<std::string>& names,
                                                        const std::filesystem::path& out_dir,
                                                        Log& log) {
  std::vector<std::filesystem::path> files;
  const auto add = [&](std::vector<std::filesystem::path> more) {
    files.insert(files.end(), more.begin(), more.end());
  };
  const std::filesystem::path dir = out_dir / "plots";
  for (std::size_t j = 0; j < names.size(); ++j) {
    const bool rot = j >= 3 && j < 6;
    char num[24];
    std::snprintf(num, sizeof num, "%02zu", j + 1);
    add(path_plot(
        c, r, "mode " + std::string(num) + " " + names[j] + ", normal coordinate",
        std::string("|q") + num + "| / A (" + (rot ? "deg/m" : "m/m") + ")",
        rot ? 180.0 / std::numbers::pi : 1.0,
        [j](const ResponseFrequency& f, int h, int p) {
          return (p == 0 ? f.fluid : f.structure).response(static_cast<Eigen::Index>(j), h);
        },
        dir / ("response_mode_" + std::string(num))));
  }
  for (std::size_t pt = 0; pt < c.output_points.size(); ++pt) {
    if (r.frequencies.empty() || !r.frequencies.front().solved ||
        r.frequencies.front().fluid.displacement.rows() == 0)
      break;
    const std::string& name = c.output_points[pt].name;
    const Eigen::Index uz = static_cast<Eigen::Index>(3 * pt + 2);
    add(path_plot(
        c, r, "vertical displacement at " + name, "|uz| / A (m/m)", 1.0,
        [uz](const ResponseFrequency& f, int h, int p) {
          return (p == 0 ? f.fluid : f.structure).displacement(uz, h);
        },
        dir / ("response_uz_" + file_token(name))));
    const Eigen::Index s11 = static_cast<Eigen::Index>(9 * pt + 3);  // s11_bottom
    add(path_plot(
        c, r, "s11 at the bottom fibre at " + name, "|s11| / A (kPa/m)", 1e-3,
        [s11](const ResponseFrequency& f, int h, int p) {
          return (p == 0 ? f.fluid : f.structure).stress(s11, h);
        },
        dir / ("response_s11_" + file_token(name))));
  }
  log.info("plots",
           std::to_string(files.size() / 2) + " response plots (PNG and SVG) in " + dir.string());
  return files;
}

}  // namespace flexwave
