// Reads one table of case.toml against the case schema (io/CaseSchema.hpp): every value's
// default, range or choices and unit come from the key's declaration; every value returned, given
// or defaulted, is recorded in the table's SettingsBlock, from which the effective settings
// (case_used.toml) are written; finish() rejects the keys that were not read. Errors are
// InputErrors naming the file, the line, the key and what is allowed.
#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/CaseSchema.hpp"
#include "io/GeneratorParameters.hpp"

namespace flexwave {

// The effective settings of one table: its header ("" for the top level), its key = value lines
// in reading order, and its sub-tables, written after its own keys (so the TOML stays valid).
struct SettingsBlock {
  std::string header;
  std::vector<std::string> lines;
  std::vector<std::unique_ptr<SettingsBlock>> children;
  SettingsBlock& child(std::string child_header);
  void write(std::ostream& os) const;
};

class CaseTableReader {
 public:
  // schema_section: the section of the schema ("materials.*" for [materials.NAME]); name: the
  // table in messages ("structure", "[structure.sets]" for an entry of an array of tables);
  // block: where its effective settings go (the caller gives it its header).
  CaseTableReader(const toml::table& t, std::string schema_section, std::string name,
                  const std::filesystem::path& file, SettingsBlock& block);

  std::string where(const toml::node* n = nullptr) const;
  std::string key_name(const std::string& key) const;
  bool has(const std::string& key) const { return t_.contains(key); }
  const toml::node* node(const std::string& key);
  [[noreturn]] void missing(const std::string& key, const std::string& fix) const;
  SettingsBlock& block() { return block_; }

  // The value of a declared key: its default when not given (InputError for a Required key that
  // is missing); `required` makes a key with a default required here (a conditional key).
  double number(const std::string& key, bool required = false);
  std::optional<double> optional_number(const std::string& key);  // Absent when not given
  double number(const GeneratorParameter& p);  // a generator parameter of this table
  // default_here / hi_here: a default or an upper bound of this case in place of the declared
  // ones (flexible modes default to 0 when rigid; an image's mode is at most the case's count).
  int integer(const std::string& key, std::optional<int> default_here = {},
              std::optional<int> hi_here = {});
  bool boolean(const std::string& key);
  std::string string(const std::string& key);  // string or choice
  std::string string(const std::string& key, const std::vector<std::string>& choices);
  std::vector<double> numbers(const std::string& key);
  std::vector<std::string> strings(const std::string& key);
  // A file name, relative to base_dir unless absolute; recorded as the absolute path.
  std::filesystem::path path(const std::string& key, const std::filesystem::path& base_dir);
  Eigen::Vector3d vec3(const std::string& key);
  // Records a value the reader derived itself (e.g. a preset camera), as the key's line.
  void record(const std::string& key, const std::string& literal, bool defaulted);

  const toml::table* table(const std::string& key, bool required);
  const toml::array* array_of_tables(const std::string& key);
  void allow(const std::string& key) { allowed_.insert(key); }
  void finish() const;  // rejects every key that was not read
  static std::string join(const std::vector<std::string>& v);

 private:
  const KeyDecl& decl(const std::string& key) const;
  std::vector<double> array_numbers(const std::string& key, const Bounds& range,
                                    const std::string& unit);
  double checked_number(const std::string& key, const toml::node* n, const Bounds& range,
                        const std::string& unit) const;
  const toml::table& t_;
  std::string schema_section_, name_;
  const std::filesystem::path& file_;
  SettingsBlock& block_;
  std::set<std::string> allowed_;
};

}  // namespace flexwave
