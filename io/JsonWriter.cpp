#include "io/JsonWriter.hpp"

#include <fstream>

#include "io/AtomicFile.hpp"

namespace flexwave {

void write_json(const std::filesystem::path& path, const nlohmann::json& doc) {
  write_atomically(path, [&](std::ostream& os) { os << doc.dump(2) << '\n'; });
}

nlohmann::json read_json_or_empty(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json::object();
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() || !j.is_object() ? nlohmann::json::object() : j;
}

nlohmann::json json_array(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

}  // namespace flexwave
