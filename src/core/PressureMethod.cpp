#include "core/PressureMethod.hpp"

#include <array>

#include "core/Error.hpp"

namespace flexwave {

namespace {

constexpr std::array<PressureMethodName, 4> kMethods{{
    {PressureMethod::pure, "pure", "pure smoothing"},
    {PressureMethod::gf_s, "GF-S", "GF-S"},
    {PressureMethod::gf_f, "GF-F", "GF-F"},
    {PressureMethod::lf_s, "LF-S", "LF-S"},
}};

const PressureMethodName& entry(PressureMethod m) {
  for (const PressureMethodName& n : kMethods)
    if (n.method == m) return n;
  throw InternalError(__FILE__, __LINE__, "entry(m)", "a PressureMethod has no name");
}

}  // namespace

std::span<const PressureMethodName> pressure_methods() { return kMethods; }

std::vector<std::string> pressure_method_keys() {
  std::vector<std::string> out;
  for (const PressureMethodName& n : kMethods) out.emplace_back(n.key);
  return out;
}

std::optional<PressureMethod> pressure_method_named(std::string_view key) {
  for (const PressureMethodName& n : kMethods)
    if (key == n.key) return n.method;
  return std::nullopt;
}

const char* case_name(PressureMethod m) { return entry(m).key; }
const char* to_string(PressureMethod m) { return entry(m).label; }

}  // namespace flexwave
