// The pressure-transfer methods of Huang 2004, section 3.4 (docs/FORMULATION.md 4), by name: the
// one table of their spellings in a case file ([smoothing] method) and in reports. The case reader
// turns the name into a PressureMethod once; transfer/PressureMapping.cpp (make_pressure_mapping)
// is the one place that turns a PressureMethod into the class that implements it.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flexwave {

enum class PressureMethod { pure, gf_s, gf_f, lf_s };

struct PressureMethodName {
  PressureMethod method;
  const char* key;    // the case file's spelling: "pure", "GF-S", "GF-F", "LF-S"
  const char* label;  // reports and summaries: "pure smoothing", "GF-S", ...
};

// Every method, in the order `flexwave transfer` compares them.
std::span<const PressureMethodName> pressure_methods();
// The keys of pressure_methods(), in the same order (the case reader's allowed values).
std::vector<std::string> pressure_method_keys();
// The method whose key is `key` (case-sensitive); nullopt for none.
std::optional<PressureMethod> pressure_method_named(std::string_view key);
const char* case_name(PressureMethod m);  // the key
const char* to_string(PressureMethod m);  // the label

}  // namespace flexwave
