// Case files: the embedded default parses; each kind of bad input is an InputError whose message
// names the file, the line or key, and what is allowed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/Error.hpp"
#include "io/CaseReader.hpp"
#include "pipeline/CaseModels.hpp"
#include "pipeline/DefaultCase.hpp"
#include "solver/structure/ModalAnalysis.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

using flexwave::InputError;
using testing::HasSubstr;
using testing::Not;

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << "test setup: '" << from << "' not in the default case";
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

// The message of the InputError that parsing text throws ("" if none).
std::string parse_error(const std::string& text) {
  try {
    flexwave::parse_case(text, "case.toml", flexwave::test::source_dir());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CaseReader, DefaultCaseParses) {
  const flexwave::CaseSpec c = flexwave::parse_case(flexwave::default_case_toml(), "case.toml",
                                                    flexwave::test::source_dir());
  EXPECT_EQ(c.name, "barge");
  EXPECT_EQ(c.sets.size(), 6u);
  EXPECT_EQ(c.flexible_modes, 4);
  EXPECT_DOUBLE_EQ(c.reference_point.x(), -15.24);
  EXPECT_EQ(c.structure.generator, "barge");
  EXPECT_DOUBLE_EQ(c.structure.parameters.at("draft"), 1.2192);
  EXPECT_EQ(c.periods.size(), 33u);  // 2 to 18 s by 0.5 s
  EXPECT_DOUBLE_EQ(c.periods.back(), 18.0);
  EXPECT_EQ(c.headings_deg.size(), 4u);
  EXPECT_DOUBLE_EQ(c.materials.at("deck_plate").density.value(), 30897.0);
  EXPECT_TRUE(c.sets[2].massless);
}

TEST(CaseReader, UnknownKeyNamesFileLineKeyAndAllowedKeys) {
  const std::string msg =
      parse_error(replaced(flexwave::default_case_toml(), "beam = 7.3152", "beem = 7.3152"));
  EXPECT_THAT(msg, HasSubstr("case.toml:"));
  EXPECT_THAT(msg, HasSubstr("[structure] key 'beem' is unknown"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'beam'?"));
  EXPECT_THAT(msg, HasSubstr("depth"));  // the allowed keys are listed
}

// A typing mistake in a required key: the mistyped key is named, with the one it likely means,
// not the required key as missing.
TEST(CaseReader, TypoOfARequiredKeyNamesTheKeyMeant) {
  const std::string msg =
      parse_error(replaced(flexwave::default_case_toml(), "name = \"barge\"", "nmae = \"barge\""));
  EXPECT_THAT(msg, HasSubstr("key 'nmae' is unknown"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'name'?"));
  EXPECT_THAT(msg, Not(HasSubstr("case.toml: key 'name' is missing")));
}

TEST(CaseReader, UnknownTopLevelTable) {
  const std::string msg = parse_error(flexwave::default_case_toml() + "\n[hydro]\nx = 1\n");
  EXPECT_THAT(msg, HasSubstr("key 'hydro' is unknown"));
}

TEST(CaseReader, MissingKey) {
  const std::string msg =
      parse_error(replaced(flexwave::default_case_toml(), "name = \"barge\"\n", ""));
  EXPECT_THAT(msg, HasSubstr("key 'name' is missing"));
}

TEST(CaseReader, NegativeThickness) {
  const std::string msg =
      parse_error(replaced(flexwave::default_case_toml(), "name = \"deck\"\nthickness = 0.03048",
                           "name = \"deck\"\nthickness = -0.03048"));
  EXPECT_THAT(msg, HasSubstr("thickness"));
  EXPECT_THAT(msg, HasSubstr("out of range"));
  EXPECT_THAT(msg, HasSubstr("(0, inf]"));
}

TEST(CaseReader, MassCarryingSetWithoutDensity) {
  const std::string msg =
      parse_error(replaced(flexwave::default_case_toml(), "density = 30897.0", ""));
  EXPECT_THAT(
      msg, HasSubstr("element set 'deck' carries mass but material 'deck_plate' has no density"));
  EXPECT_THAT(msg, HasSubstr("massless = true"));
}

TEST(CaseReader, OutOfRangePoissonRatio) {
  const std::string msg = parse_error(
      replaced(flexwave::default_case_toml(), "poisson_ratio = 0.3", "poisson_ratio = 0.7"));
  EXPECT_THAT(msg, HasSubstr("[materials.deck_plate] key 'poisson_ratio' = 0.7 is out of range"));
}

TEST(CaseReader, WrongTypeAndSyntax) {
  EXPECT_THAT(
      parse_error(replaced(flexwave::default_case_toml(), "flexible = 4", "flexible = \"four\"")),
      HasSubstr("must be an integer"));
  EXPECT_THAT(parse_error("name = \"x\"\n[structure\n"), HasSubstr("is not valid TOML"));
}

TEST(CaseReader, UnknownGenerator) {
  const std::string msg =
      parse_error(replaced(flexwave::default_case_toml(), "generator = \"barge\"\nlength",
                           "generator = \"ship\"\nlength"));
  EXPECT_THAT(msg, HasSubstr("\"ship\" is not allowed"));
  EXPECT_THAT(msg, HasSubstr("barge, cylinder, box, halfcylinder, hemisphere"));
}

TEST(CaseReader, MissingMeshFile) {
  const std::string text = R"(name = "t"
[materials.steel]
youngs_modulus = 2e11
density = 7850.0
[structure]
mesh = "no_such_mesh.inp"
[[structure.sets]]
name = "plate"
thickness = 0.01
material = "steel"
)";
  const std::string msg = parse_error(text);
  EXPECT_THAT(msg, HasSubstr("case.toml:6"));
  EXPECT_THAT(msg, HasSubstr("no_such_mesh.inp' does not exist"));
}

TEST(CaseReader, MissingCaseDirectory) {
  try {
    flexwave::read_case("/nonexistent/case/dir");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/case/dir: does not exist"));
  }
}

TEST(CaseReader, EveryCaseDirectoryParses) {
  int n = 0;
  for (const auto& d :
       std::filesystem::directory_iterator(flexwave::test::source_dir() / "cases")) {
    if (!std::filesystem::exists(d.path() / "case.toml")) continue;
    SCOPED_TRACE(d.path().string());
    const flexwave::CaseSpec c = flexwave::read_case(d.path());
    EXPECT_EQ(c.name, d.path().filename().string());
    ++n;
  }
  EXPECT_GE(n, 1);
}

// Meshes read from files: zero-area elements and a model without mass are clear errors.
namespace {
flexwave::CaseSpec case_with_mesh(const std::filesystem::path& dir, const std::string& inp,
                                  bool massless) {
  { std::ofstream(dir / "mesh.inp") << inp; }
  const std::string text = std::string(R"(name = "t"
[materials.steel]
youngs_modulus = 2e11
density = 7850.0
[structure]
mesh = "mesh.inp"
[[structure.sets]]
name = "plate"
thickness = 0.01
material = "steel"
)") + (massless ? "massless = true\n" : "");
  return flexwave::parse_case(text, dir / "case.toml", dir);
}
const char* kTwoQuads = R"(** two quadrilaterals
*NODE
1, 0, 0, 0
2, 1, 0, 0
3, 2, 0, 0
4, 0, 1, 0
5, 1, 1, 0
6, 2, 1, 0
*ELEMENT, TYPE=S4, ELSET=plate
1, 1, 2, 5, 4
2, 2, 3, 6, 5
)";
}  // namespace

TEST(CaseModels, ZeroAreaElementNamesTheElementAndSet) {
  const flexwave::test::TempDir dir_tmp("zero-area");
  const std::filesystem::path& dir = dir_tmp.path();
  std::string inp = kTwoQuads;
  inp += "*ELEMENT, TYPE=S3, ELSET=plate\n3, 1, 2, 3\n";  // collinear nodes
  const flexwave::CaseSpec c = case_with_mesh(dir, inp, false);
  flexwave::SurfaceMesh m = flexwave::build_structural_mesh(c);
  auto sections = flexwave::build_sections(c, m);
  try {
    flexwave::assemble_shell_model(m, sections);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("element 3 (set 'plate')"));
    EXPECT_THAT(e.what(), HasSubstr("degenerate"));
  }
}

TEST(CaseModels, ModelWithNoMass) {
  const flexwave::test::TempDir dir_tmp("no-mass");
  const std::filesystem::path& dir = dir_tmp.path();
  const flexwave::CaseSpec c = case_with_mesh(dir, kTwoQuads, true);
  flexwave::SurfaceMesh m = flexwave::build_structural_mesh(c);
  const flexwave::ShellModel model =
      flexwave::assemble_shell_model(m, flexwave::build_sections(c, m));
  flexwave::ModalOptions o;
  o.flexible_modes = 2;
  try {
    flexwave::run_modal_analysis(model, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("has no mass"));
  }
}

TEST(CaseModels, MeshFileErrors) {
  const flexwave::test::TempDir dir_tmp("mesh-errors");
  const std::filesystem::path& dir = dir_tmp.path();
  std::string inp = kTwoQuads;
  inp += "*ELEMENT, TYPE=S4, ELSET=plate\n3, 1, 2, 99, 4\n";
  const flexwave::CaseSpec c = case_with_mesh(dir, inp, false);
  try {
    flexwave::build_structural_mesh(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mesh.inp:13"));
    EXPECT_THAT(e.what(), HasSubstr("node 99"));
  }
  const flexwave::CaseSpec c2 =
      case_with_mesh(dir, std::string(kTwoQuads) + "*ELEMENT, TYPE=C3D8, ELSET=plate\n", false);
  EXPECT_THROW(flexwave::build_structural_mesh(c2), InputError);
}

TEST(CaseModels, SetWithoutMeshGroup) {
  const flexwave::test::TempDir dir_tmp("set-group");
  const std::filesystem::path& dir = dir_tmp.path();
  std::string inp = kTwoQuads;
  const flexwave::CaseSpec c = case_with_mesh(dir, inp, false);
  flexwave::SurfaceMesh m = flexwave::build_structural_mesh(c);
  m.add_group("other");
  m.elements[0].group = 1;
  try {
    flexwave::build_sections(c, m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("element set 'other' of the mesh has no [[structure.sets]] entry"));
  }
}

TEST(CaseReader, FluidLidKeys) {
  const std::string base = flexwave::default_case_toml();
  const flexwave::CaseSpec d =
      flexwave::parse_case(base, "case.toml", flexwave::test::source_dir());
  EXPECT_TRUE(d.fluid_lid);  // on by default
  EXPECT_EQ(d.fluid_lid_rings, 0);
  const auto with = [&](const std::string& keys) {
    return replaced(base, "panel_size = 0.6096", "panel_size = 0.6096\n" + keys);
  };
  const flexwave::CaseSpec off =
      flexwave::parse_case(with("lid = false"), "case.toml", flexwave::test::source_dir());
  EXPECT_FALSE(off.fluid_lid);
  const flexwave::CaseSpec rings = flexwave::parse_case(with("lid = true\nlid_rings = 6"),
                                                        "case.toml", flexwave::test::source_dir());
  EXPECT_TRUE(rings.fluid_lid);
  EXPECT_EQ(rings.fluid_lid_rings, 6);
  EXPECT_THAT(parse_error(with("lid = \"yes\"")),
              HasSubstr("[fluid] key 'lid' must be true or false"));
  EXPECT_THAT(parse_error(with("lid_rings = -1")),
              HasSubstr("[fluid] key 'lid_rings' = -1 is out of range"));
  EXPECT_THAT(parse_error(with("lid = false\nlid_rings = 4")),
              HasSubstr("[fluid] lid_rings is given but lid = false"));
  EXPECT_TRUE(d.fluid_mixed_precision_lu);  // mixed by default
  EXPECT_FALSE(flexwave::parse_case(with("lu_precision = \"double\""), "case.toml",
                                    flexwave::test::source_dir())
                   .fluid_mixed_precision_lu);
  EXPECT_THAT(parse_error(with("lu_precision = \"single\"")), HasSubstr("lu_precision"));
}

TEST(CaseReader, ZeroOrNegativePeriod) {
  const std::string base = flexwave::default_case_toml();
  const std::string from = "periods = { start = 2.0, stop = 18.0, step = 0.5 }";
  EXPECT_THAT(parse_error(replaced(base, from, "periods = [6.0, 0.0]")),
              HasSubstr("[waves] key 'periods' has the value 0, out of range"));
  EXPECT_THAT(parse_error(replaced(base, from, "periods = [-5.0]")),
              HasSubstr("[waves] key 'periods' has the value -5, out of range"));
  EXPECT_THAT(
      parse_error(replaced(base, from, "periods = { start = 0.0, stop = 18.0, step = 1.0 }")),
      HasSubstr("[waves.periods] key 'start' = 0 is out of range"));
}

// A period or heading given twice (or within 1e-6 of another, or 0 and 360 deg) is an error of
// the case file, before any solve; so is a period range too fine to count.
TEST(CaseReader, RepeatedPeriodsAndHeadingsAndOverfinePeriodRanges) {
  const std::string base = flexwave::default_case_toml();
  const std::string periods = "periods = { start = 2.0, stop = 18.0, step = 0.5 }";
  const std::string headings = "headings = [0.0, 30.0, 45.0, 90.0]";
  EXPECT_THAT(parse_error(replaced(base, periods, "periods = [10.0, 8.0, 10.0]")),
              HasSubstr("[waves] periods 10 (entry 1) and 10 (entry 3) are the same"));
  const std::string near = parse_error(replaced(base, periods, "periods = [10.0, 10.000001]"));
  EXPECT_THAT(near, HasSubstr("periods 10 (entry 1) and 10.000001 (entry 2) are the same to "
                              "within 1e-06 relative"));
  EXPECT_THAT(near, HasSubstr("case.toml:"));
  EXPECT_THAT(near, HasSubstr("give each of the periods once"));
  EXPECT_EQ(parse_error(replaced(base, periods, "periods = [5.0, 10.0, 10.0001]")), "");
  EXPECT_THAT(parse_error(replaced(base, headings, "headings = [0.0, 30.0, 360.0]")),
              HasSubstr("headings 0 (entry 1) and 360 (entry 3) are the same"));
  EXPECT_THAT(parse_error(replaced(base, headings, "headings = [359.9999999, 45.0, 0.0]")),
              HasSubstr("headings 359.9999999 (entry 1) and 0 (entry 3) are the same"));
  EXPECT_THAT(parse_error(replaced(base, headings, "headings = [-90.0, 270.0]")),
              HasSubstr("headings -90 (entry 1) and 270 (entry 2) are the same"));
  EXPECT_EQ(parse_error(replaced(base, headings, "headings = [-90.0, 30.0, 90.0, 180.0]")), "");
  const std::string fine =
      parse_error(replaced(base, periods, "periods = { start = 2.0, stop = 18.0, step = 1e-9 }"));
  EXPECT_THAT(fine, HasSubstr("[waves.periods] gives 1.6e+10 periods (more than 100000)"));
  EXPECT_THAT(fine, HasSubstr("give a larger step"));
}

TEST(CaseReader, HydrostaticsKeys) {
  // Defaults without the table; the four keys read; bad values and unknown keys name the key.
  const std::string base = flexwave::default_case_toml();
  const flexwave::CaseSpec d =
      flexwave::parse_case(base, "case.toml", flexwave::test::source_dir());
  EXPECT_EQ(d.hydrostatics.formulation, "complete");
  EXPECT_TRUE(d.hydrostatics.wetted_sets.empty());
  EXPECT_EQ(d.hydrostatics.face_offset, 0.0);
  EXPECT_FALSE(d.hydrostatics.accept_imbalance);
  const flexwave::CaseSpec c = flexwave::parse_case(
      base +
          "\n[hydrostatics]\nformulation = \"riggs\"\nwetted_sets = [\"bottom\", \"side\"]\n"
          "face_offset = 0.5\naccept_imbalance = true\n",
      "case.toml", flexwave::test::source_dir());
  EXPECT_EQ(c.hydrostatics.formulation, "riggs");
  EXPECT_EQ(c.hydrostatics.wetted_sets, (std::vector<std::string>{"bottom", "side"}));
  EXPECT_EQ(c.hydrostatics.face_offset, 0.5);
  EXPECT_TRUE(c.hydrostatics.accept_imbalance);
  EXPECT_THAT(parse_error(base + "\n[hydrostatics]\nformulation = \"wamit\"\n"),
              HasSubstr("[hydrostatics] key 'formulation' = \"wamit\" is not allowed"));
  EXPECT_THAT(parse_error(base + "\n[hydrostatics]\nface_offset = 0.7\n"),
              HasSubstr("[hydrostatics] key 'face_offset' = 0.7 is out of range"));
  EXPECT_THAT(parse_error(base + "\n[hydrostatics]\nwetted_sets = []\n"),
              HasSubstr("[hydrostatics] wetted_sets is empty"));
  EXPECT_THAT(parse_error(base + "\n[hydrostatics]\naccept_imbalanse = true\n"),
              HasSubstr("[hydrostatics] key 'accept_imbalanse' is unknown"));
}

// [response] structural_damping: one ratio for all flexible modes, or one per flexible mode.
TEST(CaseReader, StructuralDampingRatios) {
  const std::string base = flexwave::default_case_toml();
  const flexwave::CaseSpec one =
      flexwave::parse_case(base + "\n[response]\nstructural_damping = 0.02\n", "case.toml",
                           flexwave::test::source_dir());
  ASSERT_EQ(one.response.structural_damping.size(), 1u);
  EXPECT_DOUBLE_EQ(one.response.structural_damping[0], 0.02);
  const flexwave::CaseSpec four =
      flexwave::parse_case(base + "\n[response]\nstructural_damping = [0.01, 0.02, 0.03, 0.04]\n",
                           "case.toml", flexwave::test::source_dir());
  EXPECT_EQ(four.response.structural_damping.size(), 4u);
  EXPECT_THAT(parse_error(base + "\n[response]\nstructural_damping = [0.01, 0.02]\n"),
              HasSubstr("2 ratios for 4 flexible modes"));
  EXPECT_THAT(parse_error(base + "\n[response]\nstructural_damping = 1.5\n"),
              HasSubstr("out of range"));
  // The default case's output points average the bottom plating's stresses.
  const flexwave::CaseSpec c =
      flexwave::parse_case(base, "case.toml", flexwave::test::source_dir());
  ASSERT_FALSE(c.output_points.empty());
  EXPECT_EQ(c.output_points[0].sets, std::vector<std::string>{"bottom"});
}
