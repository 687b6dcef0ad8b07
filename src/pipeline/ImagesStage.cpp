#include "pipeline/ImagesStage.hpp"

#include <algorithm>
#include <cctype>
#include <complex>
#include <cstdio>
#include <numbers>

#include "core/Error.hpp"
#include "pipeline/Format.hpp"
#include "render/ContourRenderer.hpp"
#include "render/Plot.hpp"

namespace flexwave {

using detail::fmt;

CameraSpec camera_preset(const std::string& name, const std::string& where) {
  static const char* const kNames[] = {"iso_below", "iso_above", "side", "bottom", "top"};
  for (const char* n : kNames)
    if (name == n) {
      CameraSpec s;
      s.preset = name;
      return s;
    }
  throw InputError(where, "'" + name + "' is not a camera preset",
                   "use iso_below, iso_above, side, bottom or top");
}

Camera camera_of(const CameraSpec& spec) {
  if (spec.preset.empty()) {
    Camera cam;
    cam.direction = spec.eye - spec.target;  // from the mesh towards the eye
    cam.up = spec.up;
    return cam;
  }
  const std::string& n = spec.preset;
  return Camera::preset(n == "iso_above" ? CameraPreset::iso_above
                        : n == "side"    ? CameraPreset::side
                        : n == "bottom"  ? CameraPreset::bottom
                        : n == "top"     ? CameraPreset::top
                                         : CameraPreset::iso_below);
}

WettedSubmesh wetted_submesh(const SurfaceMesh& structure, const std::vector<int>& elements) {
  WettedSubmesh w;
  std::vector<int> index(static_cast<std::size_t>(structure.node_count()), -1);
  w.mesh.group_names = structure.group_names;
  for (int e : elements) {
    MeshElement el = structure.elements[static_cast<std::size_t>(e)];
    for (int k = 0; k < el.node_count(); ++k) {
      int& i = index[static_cast<std::size_t>(el.nodes[static_cast<std::size_t>(k)])];
      if (i < 0) {
        i = static_cast<int>(w.source_node.size());
        w.source_node.push_back(el.nodes[static_cast<std::size_t>(k)]);
      }
      el.nodes[static_cast<std::size_t>(k)] = i;
    }
    w.mesh.elements.push_back(el);
  }
  w.mesh.nodes.resize(static_cast<Eigen::Index>(w.source_node.size()), 3);
  for (std::size_t i = 0; i < w.source_node.size(); ++i)
    w.mesh.nodes.row(static_cast<Eigen::Index>(i)) = structure.nodes.row(w.source_node[i]);
  return w;
}

namespace {

Eigen::VectorXd part_of(const Eigen::VectorXcd& v, const std::string& part) {
  return part == "real"   ? Eigen::VectorXd(v.real())
         : part == "imag" ? Eigen::VectorXd(v.imag())
                          : Eigen::VectorXd(v.cwiseAbs());
}

std::string part_words(const std::string& part) {
  return part == "real" ? "real part" : part == "imag" ? "imaginary part" : "magnitude";
}

// Element outlines only where they stay apart (about 12 x 12 pixels per element or more).
bool edges_fit(const std::vector<ContourPanel>& panels, int width, int height) {
  long long elements = 0;
  for (const auto& p : panels) elements = std::max<long long>(elements, p.mesh.element_count());
  return elements * 150 * static_cast<long long>(panels.size()) <=
         static_cast<long long>(width) * height;
}

std::string mode_kind(const ModesOutcome& m, int j) {
  const std::vector<std::string>& types = m.summary.mode_types;
  return j < static_cast<int>(types.size()) ? types[static_cast<std::size_t>(j)]
                                            : m.modes.kind[static_cast<std::size_t>(j)];
}

// Mode j (0-based) as deformed meshes: the structural mesh and, when r is given, the fluid mesh
// with the transferred mode, one exaggeration (the structural mesh's) and one colour scale.
ContourImage mode_image(const CaseSpec& c, const ModesOutcome& m, const ResponseOutcome* r, int j,
                        const std::string& meshes, const CameraSpec& camera, int width,
                        int height) {
  const SurfaceMesh& mesh = m.model.mesh;
  const int n = mesh.node_count();
  Eigen::MatrixX3d u(n, 3);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) u(i, d) = m.modes.shapes(6 * i + d, j);
  const double size =
      (mesh.nodes.colwise().maxCoeff() - mesh.nodes.colwise().minCoeff()).maxCoeff();
  const double umax = u.rowwise().norm().maxCoeff();
  const double scale = umax > 0 ? 0.08 * size / umax : 1.0;
  std::vector<ContourPanel> panels;
  const bool fluid = r && meshes != "structure" && r->fluid_node_modes.cols() > j;
  if (meshes != "fluid" || !fluid)
    panels.push_back(mode_shape_panel(
        mesh, u, scale, "structural mesh, " + std::to_string(mesh.element_count()) + " elements"));
  if (fluid) {
    const SurfaceMesh& fm = r->fluid_mesh;
    Eigen::MatrixX3d uf(fm.node_count(), 3);
    for (int i = 0; i < fm.node_count(); ++i)
      for (int d = 0; d < 3; ++d) uf(i, d) = r->fluid_node_modes(3 * i + d, j);
    panels.push_back(mode_shape_panel(
        fm, uf, scale,
        "fluid mesh (transferred), " + std::to_string(fm.element_count()) + " panels"));
  }
  ContourOptions o;
  o.width = width;
  o.height = height;
  o.camera = camera_of(camera);
  o.edges = edges_fit(panels, width, height);
  o.title = c.name + ": dry mode " + std::to_string(j + 1) + ", " +
            fmt("%.4g", m.modes.omega(j) / (2 * std::numbers::pi)) + " Hz (" + mode_kind(m, j) +
            ")";
  o.caption = "deformed shape (same exaggeration on both meshes), |u| per unit modal amplitude";
  o.field = "|u|";
  o.units = "m";
  return render_contours(panels, o);
}

}  // namespace

ContourImage pressure_image(const CaseSpec& c, const ModesOutcome& m, const ResponseOutcome& r,
                            const PressureSnapshot& s, const PressureImageRequest& q) {
  std::vector<ContourPanel> panels;
  if (q.meshes != "structure") {
    ContourPanel p;
    p.mesh = r.fluid_mesh;
    p.location = FieldLocation::element;
    p.values = part_of(s.fluid.col(q.column), q.part) / 1000.0;
    p.label = "fluid mesh, " + std::to_string(r.fluid_mesh.element_count()) + " panels";
    panels.push_back(std::move(p));
  }
  if (q.meshes != "fluid") {
    const WettedSubmesh w = wetted_submesh(m.model.mesh, r.wetted_elements);
    ContourPanel p;
    p.mesh = w.mesh;
    p.location = FieldLocation::node;
    const Eigen::VectorXd all = part_of(s.structure.col(q.column), q.part) / 1000.0;
    p.values.resize(static_cast<Eigen::Index>(w.source_node.size()));
    for (std::size_t i = 0; i < w.source_node.size(); ++i)
      p.values(static_cast<Eigen::Index>(i)) = all(w.source_node[i]);
    p.label = "structural mesh (transferred), " + std::to_string(w.mesh.element_count()) +
              " wetted elements";
    panels.push_back(std::move(p));
  }
  ContourOptions o;
  o.width = q.width;
  o.height = q.height;
  o.camera = camera_of(q.camera);
  o.edges = edges_fit(panels, q.width, q.height);
  std::string range_note;
  if (panels.size() == 2 && q.range_from_fluid) {
    // One scale, that of the panel solution: the transferred field at the structural nodes can
    // overshoot it (edges of the smoothing domain), and would wash out both images.
    const Eigen::VectorXd& f = panels[0].values;
    const Eigen::VectorXd& st = panels[1].values;
    if (q.part == "abs") {
      o.range_min = f.minCoeff();
      o.range_max = f.maxCoeff();
    } else {
      o.range_max = std::max(f.cwiseAbs().maxCoeff(), 1e-12);
      o.range_min = -*o.range_max;
    }
    if (st.size() && (st.minCoeff() < *o.range_min || st.maxCoeff() > *o.range_max))
      range_note = "; scale of the fluid panels, structure " + fmt("%.3g", st.minCoeff()) + " .. " +
                   fmt("%.3g", st.maxCoeff()) + " clipped";
  }
  const std::string field = pressure_column_name(q.column);
  o.field = (q.part == "real" ? "Re p" : q.part == "imag" ? "Im p" : "|p|");
  o.units = "kPa per m";
  o.title = c.name + ": " + field + " pressure, " + part_words(q.part);
  o.caption = "T = " + fmt("%g", s.period) + " s, heading " + fmt("%g", s.heading_deg) +
              " deg, per m of wave amplitude, e^{-i omega t}" + range_note;
  return render_contours(panels, o);
}

std::string pressure_image_name(const PressureImageRequest& q, double period, double heading_deg) {
  return std::string("pressure_") + pressure_column_name(q.column) + "_" + q.part + "_T" +
         fmt("%g", period) + "_h" + fmt("%g", heading_deg) +
         (q.meshes == "both" ? "" : "_" + q.meshes) + ".png";
}

std::vector<std::filesystem::path> write_case_images(const CaseSpec& c, const ModesOutcome& m,
                                                     const ResponseOutcome* r,
                                                     const std::filesystem::path& out_dir,
                                                     Log& log) {
  std::vector<std::filesystem::path> files;
  const RenderSpec& rs = c.render;
  const auto same = [](double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
  };
  for (const ImageSpec& im : rs.images) {
    const CameraSpec& cam = im.camera ? *im.camera : rs.camera;
    std::filesystem::path path;
    if (im.field == "mode") {
      const int j = im.mode - 1;
      if (j >= static_cast<int>(m.modes.omega.size()) || m.model.mesh.element_count() == 0)
        continue;
      char name[48];
      std::snprintf(name, sizeof name, "mode_%02d%s.png", im.mode,
                    im.meshes == "both" ? "" : ("_" + im.meshes).c_str());
      path = out_dir / "images" / name;
      mode_image(c, m, r, j, im.meshes, cam, rs.width, rs.height).image.write_png(path);
    } else {
      if (!r) continue;
      const PressureSnapshot* s = nullptr;
      for (const auto& x : r->pressures)
        if (same(x.period, im.period) && same(x.heading_deg, im.heading_deg)) s = &x;
      if (!s) {
        log.warning("images", "no pressure at T = " + fmt("%g", im.period) + " s, heading " +
                                  fmt("%g", im.heading_deg) +
                                  " deg (period failed?): image skipped");
        continue;
      }
      PressureImageRequest q;
      for (int k = 0; k < 4; ++k)
        if (im.field == pressure_column_name(k)) q.column = k;
      q.part = im.part;
      q.meshes = im.meshes;
      q.camera = cam;
      q.width = rs.width;
      q.height = rs.height;
      path = out_dir / "images" / pressure_image_name(q, s->period, s->heading_deg);
      pressure_image(c, m, *r, *s, q).image.write_png(path);
    }
    files.push_back(path);
  }
  log.info("images", std::to_string(files.size()) + " images in " + (out_dir / "images").string());
  return files;
}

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
    const std::vector<std::string>& types = m.summary.mode_types;
    const std::string kind =
        j < static_cast<int>(types.size()) ? types[static_cast<std::size_t>(j)] : m.modes.kind[j];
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

// One quantity on both paths: value(frequency, heading, path) per m of wave, against the period
// (frequency = false) or the wave frequency omega (rad/s); magnitude, and the phase lead below it
// when phase is set. One colour per heading, fluid path solid, structural path dashed with markers.
template <class Value>
std::vector<std::filesystem::path> path_plot(const CaseSpec& c, const ResponseOutcome& r,
                                             const std::string& title, const std::string& y_label,
                                             double scale, Value value,
                                             const std::filesystem::path& base, bool frequency,
                                             bool phase) {
  std::vector<const ResponseFrequency*> f;
  for (const auto& x : r.frequencies)
    if (x.solved) f.push_back(&x);
  std::sort(f.begin(), f.end(), [frequency](auto* a, auto* b) {
    return frequency ? a->omega < b->omega : a->period < b->period;
  });
  if (f.empty() || c.headings_deg.empty()) return {};
  double largest = 0;
  for (const auto* x : f)
    for (std::size_t h = 0; h < c.headings_deg.size(); ++h)
      largest = std::max(largest, std::abs(value(*x, static_cast<int>(h), 0)));
  if (largest < 1e-12) return {};  // zero at every period and heading (symmetry)
  PlotAxes mag, ph;
  mag.x_label = ph.x_label = frequency ? "wave frequency omega (rad/s)" : "wave period T (s)";
  mag.y_label = y_label;
  ph.y_label = "lead over the wave (deg)";
  ph.y_min = -180.0;
  ph.y_max = 180.0;
  ph.legend = false;
  for (std::size_t h = 0; h < c.headings_deg.size(); ++h)
    for (int path = 0; path < 2; ++path) {
      PlotSeries s, sp;
      char label[80];
      std::snprintf(label, sizeof label, "%g deg, %s path", c.headings_deg[h],
                    path == 0 ? "fluid" : "structural");
      s.label = label;
      s.color = sp.color = static_cast<int>(h);
      s.style = sp.style = path == 0 ? LineStyle::solid : LineStyle::dashed;
      s.markers = sp.markers = path == 1;
      for (const auto* x : f) {
        const std::complex<double> v = value(*x, static_cast<int>(h), path);
        const double at = frequency ? x->omega : x->period;
        s.x.push_back(at);
        s.y.push_back(scale * std::abs(v));
        sp.x.push_back(at);
        // The phase of a value that vanishes (by symmetry) is noise: left out.
        sp.y.push_back(std::abs(v) > 1e-6 * largest ? -std::arg(v) * 180.0 / std::numbers::pi
                                                    : std::nan(""));
      }
      mag.series.push_back(std::move(s));
      ph.series.push_back(std::move(sp));
    }
  PlotOptions po;
  po.title = c.name + ": " + title;
  po.caption = "per m of wave amplitude; solid: fluid path, dashed with markers: structural path";
  std::vector<PlotAxes> axes{mag};
  if (phase) axes.push_back(ph);
  write_plot_png(axes, po, base.string() + ".png");
  write_plot_svg(axes, po, base.string() + ".svg");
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
    for (const bool frequency : {false, true})
      add(path_plot(
          c, r, "mode " + std::string(num) + " " + names[j] + ", normal coordinate (RAO)",
          std::string("|q") + num + "| / A (" + (rot ? "deg/m" : "m/m") + ")",
          rot ? 180.0 / std::numbers::pi : 1.0,
          [j](const ResponseFrequency& f, int h, int p) {
            return (p == 0 ? f.fluid : f.structure).response(static_cast<Eigen::Index>(j), h);
          },
          dir / ("response_mode_" + std::string(num) + (frequency ? "_frequency" : "")), frequency,
          true));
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
        dir / ("response_uz_" + file_token(name)), false, false));
    const Eigen::Index s11 = static_cast<Eigen::Index>(9 * pt + 3);  // s11_bottom
    add(path_plot(
        c, r, "s11 at the bottom fibre at " + name, "|s11| / A (kPa/m)", 1e-3,
        [s11](const ResponseFrequency& f, int h, int p) {
          return (p == 0 ? f.fluid : f.structure).stress(s11, h);
        },
        dir / ("response_s11_" + file_token(name)), false, false));
  }
  log.info("plots",
           std::to_string(files.size() / 2) + " response plots (PNG and SVG) in " + dir.string());
  return files;
}

}  // namespace flexwave
