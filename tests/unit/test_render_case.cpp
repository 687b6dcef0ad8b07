// The [render] table of a case file (io/CaseReader, docs/CASE_FORMAT.md): images, cameras and the
// pressure-field setting are read; periods and headings that the case does not compute, unknown
// fields and bad cameras are input errors naming the file, line and key. The shipped cases carry
// the seed's figures.
#include "io/CaseReader.hpp"
#include "pipeline/DefaultCase.hpp"
#include "pipeline/ImagesStage.hpp"
#include "pipeline/Pipeline.hpp"
#include "support/TestSupport.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace flexwave {
namespace {

// The box case with its [render] table replaced by `render`.
CaseSpec box_with(const std::string& render) {
  std::ifstream in(test::source_dir() / "cases/box/case.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find("\n[render]") + 1) + render;
  return parse_case(text, "case.toml", test::source_dir() / "cases/box");
}

TEST(RenderCase, ImagesCamerasAndFieldsAreRead) {
  const CaseSpec c = box_with(R"([render]
width = 640
height = 360
pressure_fields = "all"
camera = { eye = [10.0, -10.0, -5.0], up = [0.0, 0.0, 1.0] }
images = [
  { field = "total", part = "imag", period = 7.0, heading = 45.0, meshes = "structure" },
  { field = "mode", mode = 3, camera = "top" },
]
)");
  ASSERT_TRUE(c.render.given);
  EXPECT_EQ(c.render.width, 640);
  EXPECT_EQ(c.render.height, 360);
  EXPECT_EQ(c.render.pressure_fields, "all");
  EXPECT_TRUE(c.render.camera.preset.empty());
  EXPECT_EQ(c.render.camera.eye, Eigen::Vector3d(10, -10, -5));
  EXPECT_EQ(c.render.camera.target, Eigen::Vector3d::Zero());
  ASSERT_EQ(c.render.images.size(), 2u);
  const ImageSpec& a = c.render.images[0];
  EXPECT_EQ(a.field, "total");
  EXPECT_EQ(a.part, "imag");
  EXPECT_DOUBLE_EQ(a.period, 7.0);
  EXPECT_DOUBLE_EQ(a.heading_deg, 45.0);
  EXPECT_EQ(a.meshes, "structure");
  EXPECT_FALSE(a.camera.has_value());
  const ImageSpec& b = c.render.images[1];
  EXPECT_EQ(b.field, "mode");
  EXPECT_EQ(b.mode, 3);
  EXPECT_EQ(b.meshes, "both");
  ASSERT_TRUE(b.camera.has_value());
  EXPECT_EQ(b.camera->preset, "top");
  // The explicit camera looks from the eye towards the target.
  const Camera cam = camera_of(c.render.camera);
  EXPECT_EQ(cam.direction, Eigen::Vector3d(10, -10, -5));
  // The images' pressures are kept by `flexwave run`, with every field file.
  const ResponseStageOptions o = response_options_for_images(c);
  ASSERT_EQ(o.keep.size(), 1u);
  EXPECT_EQ(o.keep[0], std::make_pair(7.0, 45.0));
  EXPECT_EQ(o.fields, ResponseStageOptions::Fields::all);
}

TEST(RenderCase, BadEntriesAreInputErrorsNamingTheKey) {
  const auto error = [](const std::string& render) {
    return test::input_error_of([&] { box_with(render); });
  };
  EXPECT_NE(error("[render]\nimages = [{ field = \"total\", period = 6.5, heading = 0.0 }]\n")
                .find("[render.images] period 6.5 s is not one of the case's [waves] periods"),
            std::string::npos);
  EXPECT_NE(error("[render]\nimages = [{ field = \"total\", period = 6.0, heading = 10.0 }]\n")
                .find("heading 10 deg is not one of the case's [waves] headings"),
            std::string::npos);
  EXPECT_NE(error("[render]\nimages = [{ field = \"velocity\" }]\n").find("field"),
            std::string::npos);
  EXPECT_NE(error("[render]\nimages = [{ field = \"mode\", mode = 7 }]\n").find("mode"),
            std::string::npos);  // the rigid box has 6 modes
  EXPECT_NE(error("[render]\ncamera = \"front\"\n").find("camera"), std::string::npos);
  EXPECT_NE(error("[render]\ncamera = { eye = [0.0, 0.0, 5.0] }\n").find("up"),
            std::string::npos);  // up along the view direction
  EXPECT_NE(error("[render]\ncamera = { eye = [1.0, 0.0, 0.0], fov = 30.0 }\n").find("fov"),
            std::string::npos);
  EXPECT_NE(error("[render]\nwidth = 10\n").find("width"), std::string::npos);
}

TEST(RenderCase, ShippedCasesCarryTheSeedFigures) {
  const CaseSpec barge = parse_case(default_case_toml(), "case.toml", test::source_dir());
  ASSERT_TRUE(barge.render.given);
  int pressure = 0, modes = 0;
  for (const ImageSpec& im : barge.render.images) {
    if (im.field == "mode") {
      ++modes;
      EXPECT_EQ(im.meshes, "both");
    } else {
      ++pressure;
      EXPECT_DOUBLE_EQ(im.period, 5.0);
      EXPECT_DOUBLE_EQ(im.heading_deg, 30.0);
      EXPECT_EQ(im.meshes, "both");
    }
  }
  EXPECT_EQ(pressure, 2);  // real and imaginary (seed fig. 5.4)
  EXPECT_EQ(modes, 4);     // the four flexible modes (figs. 5.2-5.3)
  for (const char* name : {"cylinder", "hemisphere", "box", "halfcylinder"})
    EXPECT_FALSE(read_case(test::source_dir() / "cases" / name).render.images.empty()) << name;
}

}  // namespace
}  // namespace flexwave
