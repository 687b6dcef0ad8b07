#include "support/TestSupport.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/Error.hpp"

namespace flexwave::test {

std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

double relative_error(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

double observed_rate(double h1, double e1, double h2, double e2) {
  return std::log(e1 / e2) / std::log(h1 / h2);
}

int CsvData::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
}  // namespace

CsvData read_reference_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read reference table " + path.string());
  CsvData d;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (d.header.empty())
      d.header = split_csv_line(line);
    else
      d.rows.push_back(split_csv_line(line));
  }
  return d;
}

std::filesystem::path source_dir() { return FLEXWAVE_SOURCE_DIR; }
std::filesystem::path reference_data_dir() { return source_dir() / "tests" / "reference_data"; }

std::filesystem::path build_output_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(FLEXWAVE_BINARY_DIR) / "test-out" / name;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace flexwave::test
