#include "io/CaseTableReader.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>

#include "core/Error.hpp"
#include "core/NearestName.hpp"

namespace flexwave {
namespace {

std::string list_literal(const std::vector<std::string>& items) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "]";
}

std::string numbers_literal(const std::vector<double>& v) {
  std::vector<std::string> items;
  for (double x : v) items.push_back(toml_number(x));
  return list_literal(items);
}

}  // namespace

SettingsBlock& SettingsBlock::child(std::string child_header) {
  children.push_back(std::make_unique<SettingsBlock>());
  children.back()->header = std::move(child_header);
  return *children.back();
}

void SettingsBlock::write(std::ostream& os) const {
  if (!header.empty()) os << "\n" << header << "\n";
  for (const std::string& l : lines) os << l << "\n";
  for (const auto& c : children) c->write(os);
}

CaseTableReader::CaseTableReader(const toml::table& t, std::string schema_section, std::string name,
                                 const std::filesystem::path& file, SettingsBlock& block)
    : t_(t),
      schema_section_(std::move(schema_section)),
      name_(std::move(name)),
      file_(file),
      block_(block) {}

std::string CaseTableReader::where(const toml::node* n) const {
  const toml::source_region& r = n ? n->source() : t_.source();
  std::string s = file_.string();
  if (r.begin.line > 0) (s += ':') += std::to_string(r.begin.line);
  return s;
}

std::string CaseTableReader::key_name(const std::string& key) const {
  return name_.empty() ? "key '" + key + "'" : "[" + name_ + "] key '" + key + "'";
}

const toml::node* CaseTableReader::node(const std::string& key) {
  allowed_.insert(key);
  return t_.get(key);
}

void CaseTableReader::missing(const std::string& key, const std::string& fix) const {
  // A key of the table that is not one of this section's and is a typing mistake away from the
  // missing one is most likely it: name that key rather than the missing one.
  for (const auto& [k, v] : t_) {
    const std::string given(k.str());
    if (allowed_.count(given) || has_case_key(schema_section_, given)) continue;
    if (!nearest_name(given, {key}).empty())
      throw InputError(where(&v), key_name(given) + " is unknown",
                       "did you mean '" + key + "'? (" + key_name(key) + " is missing)");
  }
  throw InputError(where(), key_name(key) + " is missing", fix);
}

const KeyDecl& CaseTableReader::decl(const std::string& key) const {
  return case_key(schema_section_, key);
}

void CaseTableReader::record(const std::string& key, const std::string& literal, bool defaulted) {
  block_.lines.push_back(key + " = " + literal + (defaulted ? "   # default" : ""));
}

double CaseTableReader::checked_number(const std::string& key, const toml::node* n,
                                       const Bounds& range, const std::string& unit) const {
  std::optional<double> v = n->value<double>();
  if (!v)
    throw InputError(where(n), key_name(key) + " must be a number", "give a number in " + unit);
  if (!range.contains(*v)) {
    std::ostringstream s;
    s << key_name(key) << " = " << *v << " is out of range";
    throw InputError(where(n), s.str(), "give a value in " + range.text() + " " + unit);
  }
  return *v;
}

double CaseTableReader::number(const std::string& key, bool required) {
  const KeyDecl& d = decl(key);
  const toml::node* n = node(key);
  if (!n) {
    if (required || !std::holds_alternative<double>(d.default_value))
      missing(key, "give a number in " + d.range.text() + " " + d.unit);
    record(key, default_literal(d), true);
    return std::get<double>(d.default_value);
  }
  const double v = checked_number(key, n, d.range, d.unit);
  record(key, toml_number(v), false);
  return v;
}

std::optional<double> CaseTableReader::optional_number(const std::string& key) {
  if (!has(key)) {
    allowed_.insert(key);
    block_.lines.push_back("# " + key + ": absent (" + decl(key).help + ")");
    return std::nullopt;
  }
  return number(key, true);
}

double CaseTableReader::number(const GeneratorParameter& p) {
  const toml::node* n = node(p.name);
  const double v = n ? checked_number(p.name, n, p.range, p.unit) : p.default_value;
  record(p.name, toml_number(v), n == nullptr);
  return v;
}

int CaseTableReader::integer(const std::string& key, std::optional<int> default_here,
                             std::optional<int> hi_here) {
  const KeyDecl& d = decl(key);
  const int lo = static_cast<int>(d.range.lo);
  const int hi = hi_here ? *hi_here : static_cast<int>(d.range.hi);
  if (!default_here && std::holds_alternative<int>(d.default_value))
    default_here = std::get<int>(d.default_value);
  const toml::node* n = node(key);
  if (!n) {
    if (!default_here)
      missing(key, "give an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    record(key, std::to_string(*default_here), true);
    return *default_here;
  }
  std::optional<int64_t> v = n->value_exact<int64_t>();
  if (!v) throw InputError(where(n), key_name(key) + " must be an integer");
  if (*v < lo || *v > hi)
    throw InputError(where(n), key_name(key) + " = " + std::to_string(*v) + " is out of range",
                     "give an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  record(key, std::to_string(*v), false);
  return static_cast<int>(*v);
}

std::filesystem::path CaseTableReader::path(const std::string& key,
                                            const std::filesystem::path& base_dir) {
  const toml::node* n = node(key);
  if (!n) missing(key, "give a file name");
  std::optional<std::string> v = n->value_exact<std::string>();
  if (!v) throw InputError(where(n), key_name(key) + " must be a string");
  const std::filesystem::path f(*v);
  const std::filesystem::path p = f.is_absolute() ? f : base_dir / f;
  record(key, toml_string(p.string()), false);
  return p;
}

bool CaseTableReader::boolean(const std::string& key) {
  const bool def = std::get<bool>(decl(key).default_value);
  const toml::node* n = node(key);
  if (!n) {
    record(key, def ? "true" : "false", true);
    return def;
  }
  std::optional<bool> v = n->value_exact<bool>();
  if (!v) throw InputError(where(n), key_name(key) + " must be true or false");
  record(key, *v ? "true" : "false", false);
  return *v;
}

std::string CaseTableReader::string(const std::string& key) {
  return string(key, decl(key).choices);
}

std::string CaseTableReader::string(const std::string& key,
                                    const std::vector<std::string>& allowed) {
  const KeyDecl& d = decl(key);
  const toml::node* n = node(key);
  if (!n) {
    if (!std::holds_alternative<std::string>(d.default_value))
      missing(key, allowed.empty() ? "give a string" : "give one of: " + join(allowed));
    record(key, default_literal(d), true);
    return std::get<std::string>(d.default_value);
  }
  std::optional<std::string> v = n->value_exact<std::string>();
  if (!v) throw InputError(where(n), key_name(key) + " must be a string");
  const bool is_default = std::holds_alternative<std::string>(d.default_value) &&
                          std::get<std::string>(d.default_value) == *v;
  if (!allowed.empty() && !is_default &&
      std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
    throw InputError(where(n), key_name(key) + " = \"" + *v + "\" is not allowed",
                     "give one of: " + join(allowed));
  record(key, toml_string(*v), false);
  return *v;
}

std::vector<double> CaseTableReader::array_numbers(const std::string& key, const Bounds& range,
                                                   const std::string& unit) {
  const toml::node* n = node(key);
  if (!n) missing(key, "give an array of numbers");
  const toml::array* a = n->as_array();
  if (!a) throw InputError(where(n), key_name(key) + " must be an array of numbers");
  std::vector<double> out;
  for (const toml::node& e : *a) {
    std::optional<double> v = e.value<double>();
    if (!v) throw InputError(where(&e), key_name(key) + " has an entry that is not a number");
    if (!range.contains(*v)) {
      std::ostringstream s;
      s << key_name(key) << " has the value " << *v << ", out of range";
      throw InputError(where(&e), s.str(), "give values in " + range.text() + " " + unit);
    }
    out.push_back(*v);
  }
  return out;
}

std::vector<double> CaseTableReader::numbers(const std::string& key) {
  const KeyDecl& d = decl(key);
  std::vector<double> out = array_numbers(key, d.range, d.unit);
  record(key, numbers_literal(out), false);
  return out;
}

// Any finite numbers here; a range of the declaration (radii > 0) is the caller's check, with its
// own message.
Eigen::Vector3d CaseTableReader::vec3(const std::string& key) {
  const KeyDecl& d = decl(key);
  if (!has(key) && std::holds_alternative<std::array<double, 3>>(d.default_value)) {
    allowed_.insert(key);
    record(key, default_literal(d), true);
    const auto& v = std::get<std::array<double, 3>>(d.default_value);
    return {v[0], v[1], v[2]};
  }
  const toml::node* n = t_.get(key);
  std::vector<double> v = array_numbers(key, Bounds{}, "m");
  if (v.size() != 3)
    throw InputError(where(n), key_name(key) + " must have 3 numbers (x, y, z)",
                     "write it as [x, y, z]");
  record(key, numbers_literal(v), false);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> CaseTableReader::strings(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) missing(key, "give an array of strings");
  const toml::array* a = n->as_array();
  if (!a) throw InputError(where(n), key_name(key) + " must be an array of strings");
  std::vector<std::string> out, literals;
  for (const toml::node& e : *a) {
    std::optional<std::string> v = e.value_exact<std::string>();
    if (!v) throw InputError(where(&e), key_name(key) + " has an entry that is not a string");
    out.push_back(*v);
    literals.push_back(toml_string(*v));
  }
  record(key, list_literal(literals), false);
  return out;
}

const toml::table* CaseTableReader::table(const std::string& key, bool required) {
  const toml::node* n = node(key);
  if (!n) {
    if (required) missing(key, "add a [" + (name_.empty() ? key : name_ + "." + key) + "] table");
    return nullptr;
  }
  const toml::table* t = n->as_table();
  if (!t) throw InputError(where(n), key_name(key) + " must be a table");
  return t;
}

const toml::array* CaseTableReader::array_of_tables(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw InputError(where(n), key_name(key) + " must be an array of tables",
                     "write each entry as [[" + (name_.empty() ? key : name_ + "." + key) + "]]");
  return a;
}

void CaseTableReader::finish() const {
  for (const auto& [k, v] : t_) {
    const std::string key(k.str());
    if (!allowed_.count(key)) {
      std::vector<std::string> a(allowed_.begin(), allowed_.end());
      const std::string meant = nearest_name(key, a);
      throw InputError(where(&v), key_name(key) + " is unknown",
                       a.empty()       ? "remove it"
                       : meant.empty() ? "remove it or use one of: " + join(a)
                                       : "did you mean '" + meant +
                                             "'? (the keys of this table: " + join(a) + ")");
    }
  }
}

std::string CaseTableReader::join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace flexwave
