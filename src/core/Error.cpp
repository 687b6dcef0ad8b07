#include "core/Error.hpp"

namespace flexwave {
namespace {
std::string compose(const std::string& where, const std::string& what, const std::string& fix) {
  std::string s = where.empty() ? what : where + ": " + what;
  if (!fix.empty()) s += " (fix: " + fix + ")";
  return s;
}
}  // namespace

InputError::InputError(const std::string& where, const std::string& what, const std::string& fix)
    : std::runtime_error(compose(where, what, fix)), where_(where) {}

namespace {
// The path below the repository root (the part after the last "/src/", "/io/", ... is kept whole).
std::string source_path(const char* file) {
  const std::string f(file);
  for (const char* root :
       {"/src/", "/io/", "/solver/", "/transfer/", "/hydrostatics/", "/render/"}) {
    const auto at = f.rfind(root);
    if (at != std::string::npos) return f.substr(at + 1);
  }
  return f;
}
}  // namespace

InternalError::InternalError(const char* file, int line, const char* condition,
                             const std::string& message)
    : std::logic_error("internal error at " + source_path(file) + ":" + std::to_string(line) +
                       ": " + condition + (message.empty() ? "" : ": " + message)) {}

}  // namespace flexwave
