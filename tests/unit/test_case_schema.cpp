// The case schema (io/CaseSchema.hpp) is the one declaration of the case keys: the doc's key
// tables, the template of `flexwave print-defaults`, the effective settings (case_used.toml), the
// defaults of CaseSpec and of the kernels' options all agree with it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "io/CaseReader.hpp"
#include "io/CaseSchema.hpp"
#include "solver/fluid/PanelSolver.hpp"
#include "transfer/PressureMapping.hpp"
#include "support/TestSupport.hpp"

namespace flexwave {
namespace {

using ::testing::HasSubstr;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The settings without their first line (which names the file read) and the "# default" marks
// (a default written out reads back as a given value).
std::string settings_body(const std::string& s) {
  std::string body = s.substr(s.find('\n') + 1);
  const std::string mark = "   # default";
  for (auto at = body.find(mark); at != std::string::npos; at = body.find(mark, at))
    body.erase(at, mark.size());
  return body;
}

double default_number(const char* section, const char* key) {
  return std::get<double>(case_key(section, key).default_value);
}

TEST(CaseSchema, DocKeyTablesAreTheDeclaration) {
  const std::string doc = read_text(test::source_dir() / "docs/CASE_FORMAT.md");
  const std::string begin =
      "<!-- schema:begin (generated: flexwave print-defaults --markdown) -->\n";
  const std::string end = "<!-- schema:end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos) << "docs/CASE_FORMAT.md has no schema:begin marker";
  ASSERT_NE(b, std::string::npos) << "docs/CASE_FORMAT.md has no schema:end marker";
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), case_key_tables_markdown())
      << "regenerate the tables of docs/CASE_FORMAT.md with `flexwave print-defaults --markdown`";
}

TEST(CaseSchema, EffectiveSettingsReadBackToThemselves) {
  for (const std::string name :
       {"box", "box_imported", "halfcylinder", "hemisphere", "barge", "cylinder"}) {
    const std::filesystem::path dir = test::source_dir() / "cases" / name;
    const CaseSpec c = read_case(dir);
    EXPECT_THAT(c.effective_settings, HasSubstr("[smoothing]\nmethod = \"LF-S\"")) << name;
    const CaseSpec back = parse_case(c.effective_settings, "effective.toml", dir);
    EXPECT_EQ(settings_body(back.effective_settings), settings_body(c.effective_settings)) << name;
    EXPECT_EQ(back.periods, c.periods) << name;
    EXPECT_EQ(back.headings_deg, c.headings_deg) << name;
    EXPECT_EQ(back.structure.parameters, c.structure.parameters) << name;
    EXPECT_EQ(back.structure.file, c.structure.file) << name;
    EXPECT_EQ(back.fluid.file, c.fluid.file) << name;
    EXPECT_EQ(back.sets.size(), c.sets.size()) << name;
    EXPECT_EQ(back.patches.size(), c.patches.size()) << name;
    EXPECT_EQ(back.render.images.size(), c.render.images.size()) << name;
    EXPECT_EQ(back.smoothing.lambda, c.smoothing.lambda) << name;
    EXPECT_TRUE(back.rigid_body.centre_of_gravity == c.rigid_body.centre_of_gravity) << name;
  }
}

TEST(CaseSchema, EffectiveSettingsFillEveryDefaultIn) {
  const CaseSpec c = read_case(test::source_dir() / "cases/box");
  for (const char* line : {"water_density = 1025.0   # default", "lambda = 1000.0",
                           "energy_patch_elements = 16", "formulation = \"complete\"   # default",
                           "lu_precision = \"mixed\"   # default", "# structural_damping: absent"})
    EXPECT_THAT(c.effective_settings, HasSubstr(line)) << line;
}

TEST(CaseSchema, TemplateIsTheDefaultBargeWithEveryKey) {
  const std::string text = case_template();
  const CaseSpec t = parse_case(text, "template.toml", test::source_dir());
  const CaseSpec barge = read_case(test::source_dir() / "cases/barge");
  EXPECT_EQ(t.structure.generator, "barge");
  EXPECT_EQ(t.structure.parameters, barge.structure.parameters);
  EXPECT_EQ(t.sets.size(), barge.sets.size());
  EXPECT_EQ(t.materials.size(), 3u);
  EXPECT_EQ(t.flexible_modes, 4);
  EXPECT_EQ(t.periods.size(), 17u);
  for (const KeyDecl& k : case_keys())
    EXPECT_THAT(text, HasSubstr(k.key + " =")) << "[" << k.section << "] " << k.key;
}

// The defaults that CaseSpec and the kernels' options hold for programs that build them in code
// are the schema's (the case reader takes the schema's).
TEST(CaseSchema, CodeDefaultsAreTheSchemaDefaults) {
  const CaseSpec c;
  EXPECT_EQ(c.water_density, default_number("environment", "water_density"));
  EXPECT_EQ(c.gravity, default_number("environment", "gravity"));
  EXPECT_EQ(c.smoothing.lambda, default_number("smoothing", "lambda"));
  EXPECT_EQ(c.smoothing.displacement_alpha, default_number("smoothing", "displacement_alpha"));
  EXPECT_EQ(c.smoothing.displacement_beta, default_number("smoothing", "displacement_beta"));
  EXPECT_EQ(c.smoothing.pressure_alpha, default_number("smoothing", "pressure_alpha"));
  EXPECT_EQ(c.smoothing.pressure_beta, default_number("smoothing", "pressure_beta"));
  EXPECT_EQ(c.smoothing.energy_rank_tolerance,
            default_number("smoothing", "energy_rank_tolerance"));
  EXPECT_EQ(c.smoothing.energy_patch_elements,
            std::get<int>(case_key("smoothing", "energy_patch_elements").default_value));
  EXPECT_EQ(case_name(c.smoothing.method),
            std::get<std::string>(case_key("smoothing", "method").default_value));
  EXPECT_EQ(c.hydrostatics.formulation,
            std::get<std::string>(case_key("hydrostatics", "formulation").default_value));
  EXPECT_EQ(c.render.width, std::get<int>(case_key("render", "width").default_value));
  EXPECT_EQ(c.render.height, std::get<int>(case_key("render", "height").default_value));
  EXPECT_EQ(c.fluid_lid, std::get<bool>(case_key("fluid", "lid").default_value));
  const PressureMappingOptions m;
  EXPECT_EQ(m.lambda, default_number("smoothing", "lambda"));
  EXPECT_EQ(m.smoothing.alpha, default_number("smoothing", "pressure_alpha"));
  EXPECT_EQ(m.smoothing.beta, default_number("smoothing", "pressure_beta"));
  const PanelOptions p;
  EXPECT_EQ(p.water_density, default_number("environment", "water_density"));
  EXPECT_EQ(p.gravity, default_number("environment", "gravity"));
  EXPECT_EQ(p.mixed_precision_lu,
            std::get<std::string>(case_key("fluid", "lu_precision").default_value) == "mixed");
}

// The reader's ranges are the kernels': lambda and the smoothing alphas must be > 0 (before, the
// reader took 0 and the transfer options failed later, naming no file or key).
TEST(CaseSchema, RangesAreCheckedWhereTheCaseIsRead) {
  const std::string text = read_text(test::source_dir() / "cases/box/case.toml");
  for (const std::string key : {"lambda", "displacement_alpha", "pressure_alpha"}) {
    std::string edited;  // the box with `key = 0.0` as its only line of that key
    std::istringstream lines(text);
    for (std::string l; std::getline(lines, l);) {
      if (l.rfind(key + " =", 0) == 0) continue;
      edited += l + "\n";
      if (l == "[smoothing]") edited += key + " = 0.0\n";
    }
    try {
      parse_case(edited, "bad.toml", test::source_dir() / "cases/box");
      ADD_FAILURE() << key << " = 0 was accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.toml:"));
      EXPECT_THAT(e.what(), HasSubstr("[smoothing] key '" + key + "' = 0"));
      EXPECT_THAT(e.what(), HasSubstr("give a value in (0, inf]"));
    }
  }
}

}  // namespace
}  // namespace flexwave
