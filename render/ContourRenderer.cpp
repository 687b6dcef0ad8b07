#include "render/ContourRenderer.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <utility>

#include "core/Error.hpp"
#include "render/Annotation.hpp"
#include "render/CairoImage.hpp"

namespace flexwave {

using render_detail::Align;

Camera Camera::preset(CameraPreset p) {
  switch (p) {
    case CameraPreset::iso_below:
      return {{1.0, -1.0, -0.8}, {0, 0, 1}};
    case CameraPreset::iso_above:
      return {{1.0, -1.0, 0.8}, {0, 0, 1}};
    case CameraPreset::side:
      return {{0, -1, 0}, {0, 0, 1}};
    case CameraPreset::bottom:
      return {{0, 0, -1}, {0, -1, 0}};
    case CameraPreset::top:
      return {{0, 0, 1}, {0, 1, 0}};
  }
  return {};
}

void ContourOptions::validate() const {
  const auto bad = [](const std::string& key, const std::string& what, const std::string& fix) {
    throw InputError("contour image option '" + key + "'", what, fix);
  };
  if (width < 64 || width > 8192 || height < 64 || height > 8192)
    bad("width/height",
        "image size " + std::to_string(width) + " x " + std::to_string(height) + " is out of range",
        "use 64 to 8192 pixels each way");
  if (supersample < 1 || supersample > 4)
    bad("supersample", "value " + std::to_string(supersample) + " is out of range", "use 1 to 4");
  const double dn = camera.direction.norm();
  if (!(dn > 0) || !std::isfinite(dn))
    bad("camera.direction", "is zero or not finite", "give a direction towards the eye");
  if (!(camera.up.norm() > 0) ||
      camera.direction.normalized().cross(camera.up.normalized()).norm() < 1e-6)
    bad("camera.up", "is zero or parallel to the view direction", "give an up vector across it");
  if (range_min && !std::isfinite(*range_min)) bad("range_min", "is not finite", "give a number");
  if (range_max && !std::isfinite(*range_max)) bad("range_max", "is not finite", "give a number");
  if (range_min && range_max && !(*range_max > *range_min))
    bad("range_max", "is not above range_min", "give range_min < range_max");
}

Eigen::Vector2d PanelView::to_pixel(const Eigen::Vector3d& p) const {
  const Eigen::Vector4d c = world_to_clip * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  return {x0 + 0.5 * (c.x() + 1.0) * width, y0 + 0.5 * (1.0 - c.y()) * height};
}

namespace {

struct OsMesaDeleter {
  void operator()(osmesa_context* c) const {
    // Unbind first: a context destroyed while current keeps its framebuffer alive.
    if (OSMesaGetCurrentContext() == c) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(c);
  }
};
using OsMesaPtr = std::unique_ptr<osmesa_context, OsMesaDeleter>;

void check_panels(const std::vector<ContourPanel>& panels) {
  if (panels.empty()) throw InputError("contour image", "no meshes to draw");
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const ContourPanel& p = panels[k];
    const std::string where = "contour image, mesh " + std::to_string(k + 1) +
                              (p.label.empty() ? "" : " (" + p.label + ")");
    if (p.mesh.element_count() == 0) throw InputError(where, "the mesh has no elements");
    const int expect =
        p.location == FieldLocation::element ? p.mesh.element_count() : p.mesh.node_count();
    const char* what = p.location == FieldLocation::element ? "element" : "node";
    if (p.values.size() != expect)
      throw InputError(where,
                       "the field has " + std::to_string(p.values.size()) + " values for " +
                           std::to_string(expect) + " " + what + "s",
                       "give one value per " + std::string(what));
    for (Eigen::Index i = 0; i < p.values.size(); ++i)
      if (!std::isfinite(p.values[i]))
        throw InputError(
            where, std::string("the field is not finite at ") + what + " " + std::to_string(i + 1));
    if (!p.mesh.nodes.allFinite()) throw InputError(where, "a node coordinate is not finite");
    for (int e = 0; e < p.mesh.element_count(); ++e)
      for (int j = 0; j < p.mesh.elements[e].node_count(); ++j) {
        const int n = p.mesh.elements[e].nodes[j];
        if (n < 0 || n >= p.mesh.node_count())
          throw InputError(where, "element " + std::to_string(e + 1) + " refers to node " +
                                      std::to_string(n + 1) + ", which does not exist");
      }
  }
}

// The colour map and range for the fields of all panels.
void choose_scale(const std::vector<ContourPanel>& panels, const ContourOptions& opt,
                  ContourImage& out) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const ContourPanel& p : panels) {
    lo = std::min(lo, p.values.minCoeff());
    hi = std::max(hi, p.values.maxCoeff());
  }
  bool diverging = opt.color_map == ColorMapChoice::cool_warm;
  if (opt.color_map == ColorMapChoice::automatic) diverging = lo < 0.0 && hi > 0.0;
  out.color_map = diverging ? ColorMapKind::cool_warm : ColorMapKind::viridis;
  if (diverging && opt.symmetric && !opt.range_min && !opt.range_max) {
    const double m = std::max(std::abs(lo), std::abs(hi));
    lo = -m;
    hi = m;
  }
  if (opt.range_min) lo = *opt.range_min;
  if (opt.range_max) hi = *opt.range_max;
  if (!(hi > lo)) {  // a constant field: a unit-wide range about its value
    const double pad = std::max(std::abs(lo), 1.0) * 0.5;
    lo -= pad;
    hi += pad;
  }
  out.range_min = lo;
  out.range_max = hi;
}

Eigen::Vector3d face_normal(const SurfaceMesh& m, const MeshElement& el) {
  const Eigen::Vector3d p0 = m.nodes.row(el.nodes[0]);
  Eigen::Vector3d n = (Eigen::Vector3d(m.nodes.row(el.nodes[1])) - p0)
                          .cross(Eigen::Vector3d(m.nodes.row(el.nodes[2])) - p0);
  if (!el.is_triangle())  // Newell-like: both diagonals of the quad
    n = (Eigen::Vector3d(m.nodes.row(el.nodes[2])) - p0)
            .cross(Eigen::Vector3d(m.nodes.row(el.nodes[3])) -
                   Eigen::Vector3d(m.nodes.row(el.nodes[1])));
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d(0, 0, 1);
}

struct Layout {
  int title_h = 0, caption_h = 0, label_h = 0, bar_col_w = 0;
  double title_fs = 0, text_fs = 0;
  int area_x0 = 0, area_y0 = 0, area_w = 0, area_h = 0;  // where the meshes go
};

Layout make_layout(const std::vector<ContourPanel>& panels, const ContourOptions& opt) {
  Layout L;
  const double h = opt.height;
  L.title_fs = std::clamp(0.034 * h, 11.0, 40.0);
  L.text_fs = std::clamp(0.024 * h, 9.0, 28.0);
  L.title_h = opt.title.empty() ? static_cast<int>(0.5 * L.text_fs)
                                : static_cast<int>(std::lround(2.0 * L.title_fs));
  L.caption_h = opt.caption.empty() ? static_cast<int>(0.5 * L.text_fs)
                                    : static_cast<int>(std::lround(2.0 * L.text_fs));
  bool any_label = false;
  for (const auto& p : panels) any_label = any_label || !p.label.empty();
  L.label_h = any_label ? static_cast<int>(std::lround(1.8 * L.text_fs)) : 0;
  L.bar_col_w = static_cast<int>(std::lround(std::max(0.13 * opt.width, 7.5 * L.text_fs)));
  L.area_x0 = 0;
  L.area_y0 = L.title_h;
  L.area_w = opt.width - L.bar_col_w;
  L.area_h = opt.height - L.title_h - L.caption_h - L.label_h;
  return L;
}

// Camera frame: rows right, up, towards the eye.
Eigen::Matrix3d camera_rotation(const Camera& camera) {
  const Eigen::Vector3d toward = camera.direction.normalized();
  const Eigen::Vector3d right = (-toward).cross(camera.up).normalized();
  const Eigen::Vector3d up = right.cross(-toward);
  Eigen::Matrix3d R;
  R.row(0) = right.transpose();
  R.row(1) = up.transpose();
  R.row(2) = toward.transpose();
  return R;
}

// Panel viewports side by side in the mesh area and one length scale (pixels per metre) for all;
// each mesh is centred in its panel, its depth range fills about 90 % of the clip depth.
std::vector<PanelView> place_panels(const std::vector<ContourPanel>& panels, const Layout& L,
                                    const Eigen::Matrix3d& R) {
  const int n = static_cast<int>(panels.size());
  const int pw = L.area_w / n;
  struct Extent {
    Eigen::Vector3d lo, hi;
  };
  std::vector<Extent> ext(n);
  double scale = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const Eigen::MatrixX3d q = panels[k].mesh.nodes * R.transpose();
    ext[k] = {q.colwise().minCoeff().transpose(), q.colwise().maxCoeff().transpose()};
    const Eigen::Vector3d size = (ext[k].hi - ext[k].lo).cwiseMax(1e-12);
    scale = std::min({scale, 0.92 * pw / size.x(), 0.92 * L.area_h / size.y()});
  }
  std::vector<PanelView> views(n);
  for (int k = 0; k < n; ++k) {
    PanelView& v = views[k];
    v.x0 = L.area_x0 + k * pw;
    v.y0 = L.area_y0;
    v.width = pw;
    v.height = L.area_h;
    const Eigen::Vector3d c = 0.5 * (ext[k].lo + ext[k].hi);
    const double hw = 0.5 * pw / scale, hh = 0.5 * L.area_h / scale;
    const double hz = 0.55 * (ext[k].hi.z() - ext[k].lo.z()) + 1e-9 * (1.0 + c.norm());
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    M.block<1, 3>(0, 0) = R.row(0) / hw;
    M(0, 3) = -c.x() / hw;
    M.block<1, 3>(1, 0) = R.row(1) / hh;
    M(1, 3) = -c.y() / hh;
    M.block<1, 3>(2, 0) = -R.row(2) / hz;  // nearer the eye = smaller depth
    M(2, 3) = c.z() / hz;
    M(3, 3) = 1.0;
    v.world_to_clip = M;
  }
  return views;
}

// An OSMesa context bound to an RGBA buffer of S x the image size (S reduced until the buffer is
// at most 8192 pixels each way), cleared to white with depth testing and smooth shading on.
struct OffscreenFrame {
  int S = 1, SW = 0, SH = 0;
  std::vector<unsigned char> buffer;  // SW x SH x RGBA, rows from the bottom
  OsMesaPtr ctx;                      // declared last: released before the buffer
};

OffscreenFrame make_offscreen_frame(int W, int H, int supersample) {
  OffscreenFrame f;
  f.S = supersample;
  while (f.S > 1 && f.S * std::max(W, H) > 8192) --f.S;
  f.SW = f.S * W;
  f.SH = f.S * H;
  f.ctx.reset(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!f.ctx) throw NumericalError("OSMesa: cannot create an off-screen OpenGL context");
  f.buffer.resize(static_cast<std::size_t>(f.SW) * f.SH * 4);
  if (!OSMesaMakeCurrent(f.ctx.get(), f.buffer.data(), GL_UNSIGNED_BYTE, f.SW, f.SH))
    throw NumericalError("OSMesa: cannot bind the off-screen buffer");

  glClearColor(1.f, 1.f, 1.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glShadeModel(GL_SMOOTH);
  return f;
}

// The colour map as a linearly interpolated 1-D texture modulating the (lit) white surface;
// returns the texture name, bound.
GLuint bind_color_map_texture(const ColorMap& map) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_1D, tex);
  std::vector<unsigned char> texels(3 * ColorMap::kTableSize);
  for (int i = 0; i < ColorMap::kTableSize; ++i) {
    const Rgb c = map.table()[i];
    texels[3 * i] = static_cast<unsigned char>(std::lround(c.r * 255));
    texels[3 * i + 1] = static_cast<unsigned char>(std::lround(c.g * 255));
    texels[3 * i + 2] = static_cast<unsigned char>(std::lround(c.b * 255));
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, ColorMap::kTableSize, 0, GL_RGB, GL_UNSIGNED_BYTE,
               texels.data());
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  return tex;
}

// The head light: ambient 0.5 + diffuse 0.5, two sided, a directional light from the eye.
void set_head_light(const Eigen::Vector3d& toward) {
  const GLfloat ambient[] = {0.5f, 0.5f, 0.5f, 1.f};
  const GLfloat none[] = {0.f, 0.f, 0.f, 1.f};
  const GLfloat diffuse[] = {0.5f, 0.5f, 0.5f, 1.f};
  const GLfloat white[] = {1.f, 1.f, 1.f, 1.f};
  const GLfloat pos[] = {static_cast<GLfloat>(toward.x()), static_cast<GLfloat>(toward.y()),
                         static_cast<GLfloat>(toward.z()), 0.f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
  glEnable(GL_LIGHT0);
}

// Field value -> texture coordinate: [range_min, range_max] onto the texel centres, clamped.
struct TextureScale {
  double lo = 0, span = 1;
  GLfloat operator()(double v) const {
    const double t = std::clamp((v - lo) / span, 0.0, 1.0);
    return static_cast<GLfloat>((0.5 + t * (ColorMap::kTableSize - 1)) / ColorMap::kTableSize);
  }
};

// The elements of one panel as textured triangles (quads as fans), pushed back in depth so the
// edges drawn over them are not hidden.
void draw_faces(const ContourPanel& p, const TextureScale& texcoord, bool lighting) {
  glEnable(GL_TEXTURE_1D);
  if (lighting) glEnable(GL_LIGHTING);
  glColor3f(1.f, 1.f, 1.f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.f, 1.f);
  glBegin(GL_TRIANGLES);
  for (int e = 0; e < p.mesh.element_count(); ++e) {
    const MeshElement& el = p.mesh.elements[e];
    const Eigen::Vector3d nrm = face_normal(p.mesh, el);
    glNormal3d(nrm.x(), nrm.y(), nrm.z());
    const int nn = el.node_count();
    for (int t = 1; t + 1 < nn; ++t) {
      for (int j : {0, t, t + 1}) {
        const int node = el.nodes[j];
        glTexCoord1f(texcoord(p.location == FieldLocation::element ? p.values[e] : p.values[node]));
        glVertex3d(p.mesh.nodes(node, 0), p.mesh.nodes(node, 1), p.mesh.nodes(node, 2));
      }
    }
  }
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_TEXTURE_1D);
  glDisable(GL_LIGHTING);
}

// Each element edge once, dark grey and half transparent, S pixels wide in the supersampled frame.
void draw_edges(const SurfaceMesh& mesh, int S) {
  std::set<std::pair<int, int>> edges;
  for (const MeshElement& el : mesh.elements)
    for (int j = 0; j < el.node_count(); ++j) {
      const int a = el.nodes[j], b = el.nodes[(j + 1) % el.node_count()];
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(static_cast<GLfloat>(S));
  glColor4f(0.08f, 0.08f, 0.08f, 0.45f);
  glBegin(GL_LINES);
  for (const auto& [a, b] : edges) {
    glVertex3d(mesh.nodes(a, 0), mesh.nodes(a, 1), mesh.nodes(a, 2));
    glVertex3d(mesh.nodes(b, 0), mesh.nodes(b, 1), mesh.nodes(b, 2));
  }
  glEnd();
  glDisable(GL_BLEND);
}

// The 3-D part: every panel in its viewport of the supersampled frame.
void draw_meshes(const std::vector<ContourPanel>& panels, const ContourOptions& opt,
                 const ContourImage& out, const ColorMap& map, const Eigen::Vector3d& toward,
                 int S) {
  const GLuint tex = bind_color_map_texture(map);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (opt.lighting) set_head_light(toward);
  const TextureScale texcoord{out.range_min, out.range_max - out.range_min};
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const PanelView& v = out.panels[k];
    glViewport(S * v.x0, S * (opt.height - v.y0 - v.height), S * v.width, S * v.height);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(v.world_to_clip.data());
    glMatrixMode(GL_MODELVIEW);
    draw_faces(panels[k], texcoord, opt.lighting);
    if (opt.edges) draw_edges(panels[k].mesh, S);
  }
  glFinish();
  glDeleteTextures(1, &tex);
}

// The image of W x H pixels: averages of S x S blocks of the frame (GL rows run from the bottom).
Image downsample(const OffscreenFrame& f, int W, int H) {
  const int S = f.S;
  Image img(W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < S; ++dy)
        for (int dx = 0; dx < S; ++dx) {
          const std::size_t i =
              4 * (static_cast<std::size_t>(f.SH - 1 - (S * y + dy)) * f.SW + (S * x + dx));
          for (int ch = 0; ch < 3; ++ch) sum[ch] += f.buffer[i + ch];
        }
      const int s2 = S * S;
      img.set_pixel(x, y,
                    {static_cast<std::uint8_t>((sum[0] + s2 / 2) / s2),
                     static_cast<std::uint8_t>((sum[1] + s2 / 2) / s2),
                     static_cast<std::uint8_t>((sum[2] + s2 / 2) / s2), 255});
    }
  return img;
}

// Title, panel labels and caption.
void draw_texts(cairo_t* cr, const std::vector<ContourPanel>& panels, const ContourOptions& opt,
                const Layout& L, const std::vector<PanelView>& views) {
  const int W = opt.width, H = opt.height;
  cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
  if (!opt.title.empty())
    render_detail::draw_text(cr, opt.title, 0.5 * W, 1.35 * L.title_fs, L.title_fs, Align::center,
                             true);
  for (std::size_t k = 0; k < panels.size(); ++k)
    if (!panels[k].label.empty())
      render_detail::draw_text(cr, panels[k].label, views[k].x0 + 0.5 * views[k].width,
                               L.area_y0 + L.area_h + 1.2 * L.text_fs, L.text_fs, Align::center);
  if (!opt.caption.empty())
    render_detail::draw_text(cr, opt.caption, 0.5 * W, H - 0.7 * L.text_fs, L.text_fs,
                             Align::center);
}

// The colour bar in the right-hand column, its heading shrunk until it fits; fills out.ticks and
// out.color_bar.
void draw_scale(cairo_t* cr, const ContourOptions& opt, const Layout& L, const ColorMap& map,
                ContourImage& out) {
  const int W = opt.width;
  render_detail::ColorBarSpec bar;
  bar.font_size = L.text_fs;
  bar.width = std::round(std::max(10.0, 0.018 * W));
  bar.height = std::round(0.72 * L.area_h);
  bar.x0 = std::round(L.area_w + 0.12 * L.bar_col_w);
  bar.y0 = std::round(L.area_y0 + 0.5 * (L.area_h - bar.height) + 0.6 * L.text_fs);
  bar.lo = out.range_min;
  bar.hi = out.range_max;
  bar.heading = opt.field;
  if (!opt.units.empty()) bar.heading += (bar.heading.empty() ? "(" : " (") + opt.units + ")";
  const double room = W - bar.x0 - 0.2 * L.text_fs;
  while (!bar.heading.empty() && bar.font_size > 7 &&
         render_detail::text_width(cr, bar.heading, bar.font_size, true) > room)
    bar.font_size *= 0.92;
  out.ticks = render_detail::draw_color_bar(cr, map, bar);
  out.color_bar = {static_cast<int>(bar.x0), static_cast<int>(bar.y0), static_cast<int>(bar.width),
                   static_cast<int>(bar.height)};
}

}  // namespace

ContourImage render_contours(const std::vector<ContourPanel>& panels, const ContourOptions& opt) {
  opt.validate();
  check_panels(panels);
  ContourImage out;
  choose_scale(panels, opt, out);
  const ColorMap map(out.color_map);
  const Layout L = make_layout(panels, opt);
  if (L.area_w < 16 || L.area_h < 16)
    throw InputError("contour image option 'width/height'", "the image is too small for its labels",
                     "make it larger");
  const Eigen::Matrix3d R = camera_rotation(opt.camera);
  out.panels = place_panels(panels, L, R);

  Image img;
  {
    OffscreenFrame frame = make_offscreen_frame(opt.width, opt.height, opt.supersample);
    draw_meshes(panels, opt, out, map, R.row(2).transpose(), frame.S);
    img = downsample(frame, opt.width, opt.height);
  }

  // Annotations with Cairo.
  render_detail::SurfacePtr surface = render_detail::to_cairo_surface(img);
  render_detail::ContextPtr cr(cairo_create(surface.get()));
  draw_texts(cr.get(), panels, opt, L, out.panels);
  draw_scale(cr.get(), opt, L, map, out);
  cr.reset();
  out.image = render_detail::from_cairo_surface(surface.get());
  return out;
}

ContourPanel mode_shape_panel(const SurfaceMesh& mesh, const Eigen::MatrixX3d& displacement,
                              double scale, std::string label) {
  if (displacement.rows() != mesh.node_count())
    throw InputError("mode shape image" + (label.empty() ? "" : " (" + label + ")"),
                     "the displacement has " + std::to_string(displacement.rows()) + " rows for " +
                         std::to_string(mesh.node_count()) + " nodes",
                     "give one row per node");
  ContourPanel p;
  p.mesh = mesh;
  p.location = FieldLocation::node;
  p.values = displacement.rowwise().norm();
  p.label = std::move(label);
  const double umax = p.values.size() ? p.values.maxCoeff() : 0.0;
  if (scale <= 0.0) {
    const double size =
        (mesh.nodes.colwise().maxCoeff() - mesh.nodes.colwise().minCoeff()).maxCoeff();
    scale = umax > 0 ? 0.08 * size / umax : 0.0;
  }
  p.mesh.nodes += scale * displacement;
  return p;
}

}  // namespace flexwave
