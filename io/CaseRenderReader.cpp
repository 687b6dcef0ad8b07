// [render] of case.toml (docs/CASE_FORMAT.md): the default images of `flexwave run`. Read after
// [waves], so that image periods and headings can be checked against the case's.
#include <cmath>
#include <sstream>

#include "core/CaseSpec.hpp"
#include "core/Error.hpp"
#include "io/CaseTableReader.hpp"

namespace flexwave {
namespace {

// A preset name, or a table { eye, target, up } ([<section>.camera]).
CameraSpec read_camera(CaseTableReader& r, const std::string& section,
                       const std::filesystem::path& file) {
  const std::string key = "camera";
  CameraSpec cam;
  const toml::node* n = r.node(key);
  if (n->is_string()) {
    cam.preset = r.string(key);
    return cam;
  }
  const toml::table* t = n->as_table();
  const std::vector<std::string>& presets = case_key(section, key).choices;
  if (!t)
    throw InputError(r.where(n), r.key_name(key) + " must be a preset name or a table",
                     "give one of " + CaseTableReader::join(presets) +
                         ", or { eye = [x, y, z], target = [x, y, z], up = [x, y, z] } (m)");
  CaseTableReader c(*t, section + ".camera", section + ".camera", file,
                    r.block().child("[" + section + ".camera]"));
  cam.preset.clear();
  cam.eye = c.vec3("eye");
  cam.target = c.vec3("target");
  cam.up = c.vec3("up");
  c.finish();
  const Eigen::Vector3d d = cam.target - cam.eye;
  if (!(d.norm() > 0))
    throw InputError(r.where(n), r.key_name(key) + ": eye and target coincide",
                     "put the eye away from the target");
  const Eigen::Vector3d across = cam.up - (cam.up.dot(d) / d.squaredNorm()) * d;
  if (!(across.norm() > 1e-9 * cam.up.norm()))
    throw InputError(r.where(n), r.key_name(key) + ": up is zero or along the view direction",
                     "give an up vector across the line from eye to target");
  return cam;
}

std::string num(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

bool near(const std::vector<double>& v, double x) {
  for (double y : v)
    if (std::abs(y - x) <= 1e-9 * std::max(1.0, std::abs(x))) return true;
  return false;
}

ImageSpec read_image(CaseTableReader& e, const CaseSpec& c, const std::filesystem::path& file) {
  ImageSpec im;
  im.field = e.string("field");
  im.meshes = e.string("meshes");
  if (e.has("camera")) im.camera = read_camera(e, "render.images", file);
  if (im.field == "mode") {
    im.mode = e.integer("mode", std::nullopt, c.rigid ? 6 : 6 + c.flexible_modes);
  } else {
    im.part = e.string("part");
    im.period = e.number("period");
    im.heading_deg = e.number("heading");
    if (!near(c.periods, im.period))
      throw InputError(e.where(e.node("period")),
                       "[render.images] period " + num(im.period) +
                           " s is not one of the case's [waves] periods",
                       "use a period of [waves] periods, or add it there");
    if (!near(c.headings_deg, im.heading_deg))
      throw InputError(e.where(e.node("heading")),
                       "[render.images] heading " + num(im.heading_deg) +
                           " deg is not one of the case's [waves] headings",
                       "use a heading of [waves] headings, or add it there");
  }
  e.finish();
  return im;
}

}  // namespace

void read_render(CaseTableReader& top, CaseSpec& c) {
  const toml::table* t = top.table("render", false);
  if (!t) return;
  CaseTableReader r(*t, "render", "render", c.file, top.block().child("[render]"));
  RenderSpec& s = c.render;
  s.given = true;
  s.width = r.integer("width");
  s.height = r.integer("height");
  s.pressure_fields = r.string("pressure_fields");
  if (r.has("camera"))
    s.camera = read_camera(r, "render", c.file);
  else
    r.record("camera", default_literal(case_key("render", "camera")), true);
  if (const toml::array* images = r.array_of_tables("images")) {
    for (const toml::node& n : *images) {
      CaseTableReader e(*n.as_table(), "render.images", "render.images", c.file,
                        r.block().child("[[render.images]]"));
      s.images.push_back(read_image(e, c, c.file));
    }
  }
  r.finish();
}

}  // namespace flexwave
