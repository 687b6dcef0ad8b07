// `flexwave print-defaults` and the key tables of docs/CASE_FORMAT.md, both generated from the
// declaration of io/CaseSchema.cpp.
#include <algorithm>
#include <sstream>

#include "io/CaseSchema.hpp"
#include "io/GeneratorParameters.hpp"

namespace flexwave {
namespace {

std::vector<const KeyDecl*> keys_of(const std::string& section) {
  std::vector<const KeyDecl*> out;
  for (const KeyDecl& k : case_keys())
    if (k.section == section) out.push_back(&k);
  return out;
}

std::string allowed_text(const KeyDecl& k) {
  std::string s;
  for (const std::string& c : k.choices) s += (s.empty() ? "" : ", ") + c;
  if (!s.empty()) return s;
  switch (k.type) {
    case KeyType::number:
    case KeyType::integer:
    case KeyType::numbers:
    case KeyType::number_or_numbers:
    case KeyType::vec3:
      return k.range.is_everything() ? std::string() : k.range.text();
    default:
      return "";
  }
}

std::string default_text(const KeyDecl& k) {
  if (std::holds_alternative<Required>(k.default_value)) return "required";
  if (std::holds_alternative<Absent>(k.default_value)) return "absent";
  return default_literal(k);
}

// One template line: "key = value" padded, then "# unit, allowed" (help on the line above).
void template_key(std::ostringstream& s, const KeyDecl& k, const std::string& value,
                  bool commented) {
  std::string comment = "#";  // the help, wrapped at 100 columns
  std::istringstream words(k.help);
  for (std::string w; words >> w;) {
    if (comment.size() + 1 + w.size() > 100) {
      s << comment << "\n";
      comment = "#";
    }
    comment += ' ';
    comment += w;
  }
  s << comment << "\n";
  std::string line = commented ? "# " : "";
  line += k.key;
  line += " = ";
  line += value;
  std::string note = k.unit;
  const std::string allowed = allowed_text(k);
  if (!allowed.empty()) {
    if (!note.empty()) note += ", ";
    note += allowed;
  }
  if (!note.empty()) {
    if (line.size() < 30) line.resize(30, ' ');
    line += "   # ";
    line += note;
  }
  s << line << "\n";
}

std::string example_value(const std::vector<std::pair<std::string, std::string>>& entry,
                          const KeyDecl& k, bool& commented) {
  for (const auto& [key, literal] : entry)
    if (key == k.key) {
      commented = literal.empty();
      return literal.empty() ? k.example : literal;
    }
  const std::string d = default_literal(k);
  commented = k.template_commented || std::holds_alternative<Absent>(k.default_value) ||
              (d.empty() && k.example.empty());
  return d.empty() ? (k.example.empty() ? "..." : k.example) : d;
}

std::string header(const SectionDecl& sec, const std::string& name) {
  if (name.empty()) return "";
  return sec.array ? "[[" + name + "]]" : "[" + name + "]";
}

// Keys of an example entry that the schema does not declare (generator parameters).
void extra_keys(std::ostringstream& s, const SectionDecl& sec,
                const std::vector<std::pair<std::string, std::string>>& entry) {
  bool first = true;
  for (const auto& [key, literal] : entry) {
    if (has_case_key(sec.name, key)) continue;
    if (first) s << "# the generator's parameters (`flexwave generators`):\n";
    first = false;
    s << key << " = " << literal << "\n";
  }
}

void template_section(std::ostringstream& s, const SectionDecl& sec) {
  using Entry = std::vector<std::pair<std::string, std::string>>;
  const std::vector<Entry> entries = sec.examples.empty() ? std::vector<Entry>{{}} : sec.examples;
  const bool optional_table = sec.name == "rigid_body" || sec.name == "waves.periods" ||
                              sec.name == "patches" || sec.name == "render" ||
                              sec.name == "render.camera" || sec.name == "render.images" ||
                              sec.name == "render.images.camera";
  for (std::size_t e = 0; e < entries.size(); ++e) {
    std::string name = sec.name;
    if (name == "materials.*") name = "materials." + sec.example_names.at(e);
    if (!name.empty()) s << "\n# " << header(sec, name) << ": " << sec.help << "\n";
    if (!name.empty()) s << (optional_table ? "# " : "") << header(sec, name) << "\n";
    for (const KeyDecl* k : keys_of(sec.name)) {
      bool commented = false;
      const std::string value = example_value(entries[e], *k, commented);
      const bool given = std::any_of(entries[e].begin(), entries[e].end(),
                                     [&](const auto& p) { return p.first == k->key; });
      if (e > 0 && !given && sec.array) continue;  // later entries: only their own keys
      if (e > 0 && !sec.array && !given && sec.name == "materials.*") continue;
      template_key(s, *k, value, commented || optional_table);
    }
    extra_keys(s, sec, entries[e]);
  }
}

}  // namespace

std::string case_template() {
  std::ostringstream s;
  s << "# flexwave case template (`flexwave print-defaults`): every key with its default, "
       "generated from\n# the case schema (io/CaseSchema.cpp; docs/CASE_FORMAT.md). Commented "
       "keys are optional or\n# alternatives; the uncommented part is a valid case (the seed's "
       "barge, docs/CASES.md). SI units.\n";
  for (const SectionDecl& sec : case_sections()) template_section(s, sec);
  return s.str();
}

std::string case_key_tables_markdown() {
  std::ostringstream s;
  for (const SectionDecl& sec : case_sections()) {
    const std::string title = sec.name.empty() ? "top level" : header(sec, sec.name);
    s << "### " << title << "\n\n" << sec.help << ".\n\n";
    s << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const KeyDecl* k : keys_of(sec.name))
      s << "| `" << k->key << "` | " << type_name(k->type) << " | " << k->unit << " | "
        << default_text(*k) << " | " << allowed_text(*k) << " | " << k->help << " |\n";
    s << "\n";
  }
  s << "### generator parameters\n\nKeys of [structure] with `generator`; the resolution "
       "parameters may also be given in [fluid], for the fluid mesh only.\n\n"
       "| generator | parameter | unit | default | allowed | meaning |\n"
       "|---|---|---|---|---|---|\n";
  for (const GeneratorDecl& g : generator_decls())
    for (const GeneratorParameter& p : g.parameters)
      s << "| `" << g.name << "` | `" << p.name << "` | " << p.unit << " | "
        << toml_number(p.default_value) << " | " << p.range.text() << " | " << p.help
        << (p.resolution ? " (resolution)" : "") << " |\n";
  return s.str();
}

}  // namespace flexwave
