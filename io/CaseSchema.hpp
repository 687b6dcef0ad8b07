// The case schema, declared once: every key of case.toml with its section, type, unit, default,
// range or choices and help text. The case reader takes its defaults and checks from here;
// `flexwave print-defaults`, the effective settings (case_used.toml) and the key tables of
// docs/CASE_FORMAT.md are generated from it (tests/unit/test_case_schema.cpp fails when the doc
// and the declaration differ: regenerate with `flexwave schema --markdown`).
//
// To add a key: one KeyDecl in io/CaseSchema.cpp (and its CaseSpec field and the line of
// io/CaseReader.cpp that stores it), then regenerate the doc's tables.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace flexwave {

// A closed, open or half-open interval of allowed numbers; non-finite values are never in it.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string text() const;  // "(0, inf)", "[0, 0.5)"
  bool is_everything() const;
};

enum class KeyType {
  string,   // free text
  choice,   // one of KeyDecl::choices
  path,     // a file, relative to the case directory
  number,   // real, SI unit KeyDecl::unit
  integer,  // whole number in KeyDecl::range
  boolean,
  numbers,            // array of numbers, each in range
  number_or_numbers,  // one number, or an array of them
  strings,            // array of strings
  vec3,               // [x, y, z]
  camera,             // a preset name (choices) or a table [<section>.camera]
};
std::string_view type_name(KeyType t);

struct Required {};  // the case must give it (possibly only in some configurations: see help)
struct Absent {};    // optional; when not given it is absent (the help says what that means)
using DefaultValue =
    std::variant<Required, Absent, double, int, bool, std::string, std::array<double, 3>>;

struct KeyDecl {
  std::string section;  // "" top level, "environment", "materials.*", "structure.sets", ...
  std::string key;
  KeyType type = KeyType::number;
  std::string unit;  // SI; "" when none
  DefaultValue default_value = Required{};
  Bounds range;                      // number, integer, numbers, number_or_numbers
  std::vector<std::string> choices;  // choice, camera presets
  std::string help;
  std::string example;  // TOML literal for print-defaults when the default is Required/Absent
  // print-defaults shows it commented out (a key of an alternative the template does not take,
  // e.g. the mesh-file options beside a generator).
  bool template_commented = false;
};

struct SectionDecl {
  std::string name;    // as in KeyDecl::section
  bool array = false;  // [[name]]: an array of tables
  std::string help;
  // print-defaults: each entry is one table of example key = literal lines ("*" in name: the
  // entry's own name, e.g. materials.plate); empty = one table with every key at its default.
  std::vector<std::vector<std::pair<std::string, std::string>>> examples;
  std::vector<std::string> example_names;  // for "materials.*": the tables' names
};

// In the order of the template and the docs.
const std::vector<SectionDecl>& case_sections();
const std::vector<KeyDecl>& case_keys();
// The declaration of section.key; InternalError (a bug of ours) when there is none.
const KeyDecl& case_key(std::string_view section, std::string_view key);
bool has_case_key(std::string_view section, std::string_view key);

// TOML literal of a default ("1025.0", "\"LF-S\"", "[0.0, 0.0, 1.0]"), "" for Required/Absent.
std::string default_literal(const KeyDecl& k);
// A number as TOML writes it back exactly: shortest round-trip form, with ".0" when integral.
std::string toml_number(double v);
std::string toml_string(std::string_view s);

// `flexwave print-defaults`: every section and key with its default (or example), unit, range
// and help as comments. The uncommented part is a valid case (the seed's barge).
std::string case_template();
// docs/CASE_FORMAT.md: one markdown key table per section (between the schema markers).
std::string case_key_tables_markdown();

}  // namespace flexwave
