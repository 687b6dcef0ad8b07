#include "io/TableWriter.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

namespace flexwave {
namespace {
void put_text(std::ostream& os, const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) {
    os << s;
    return;
  }
  os << '"';
  for (char ch : s) os << (ch == '"' ? "\"\"" : std::string(1, ch));
  os << '"';
}

void put(std::ostream& os, const CsvTable::Cell& c) {
  if (const double* d = std::get_if<double>(&c)) {
    FLEXWAVE_CHECK(std::isfinite(*d), "non-finite number in a result table");
    os << *d;
  } else if (const long long* i = std::get_if<long long>(&c)) {
    os << *i;
  } else {
    put_text(os, std::get<std::string>(c));
  }
}

void write_table(std::ostream& os, const std::vector<std::string>& cols,
                 const std::vector<std::vector<CsvTable::Cell>>& rows) {
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i) os << ',';
    put_text(os, cols[i]);
  }
  os << '\n';
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i) os << ',';
      put(os, r[i]);
    }
    os << '\n';
  }
}
}  // namespace

void CsvTable::add_row(std::vector<Cell> row) {
  FLEXWAVE_CHECK(row.size() == columns_.size(), "CsvTable row has " + std::to_string(row.size()) +
                                                    " cells for " +
                                                    std::to_string(columns_.size()) + " columns");
  rows_.push_back(std::move(row));
}

void CsvTable::write(const std::filesystem::path& path) const {
  write_atomically(path, [&](std::ostream& os) {
    os.precision(12);
    write_table(os, columns_, rows_);
  });
}

std::string CsvTable::to_string() const {
  std::ostringstream os;
  os.precision(12);
  write_table(os, columns_, rows_);
  return os.str();
}

}  // namespace flexwave
