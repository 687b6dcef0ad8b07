#include "io/ReferenceReader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "core/Error.hpp"
#include "io/TextParse.hpp"

namespace flexwave {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
namespace tp = textparse;

struct NumericRow {
  std::vector<double> v;
  int line = 0;
};

// The numeric rows of a WAMIT numeric file: leading lines that are not numbers are headers
// (NUMHDR), blank lines are skipped, every later line must be `min_fields` numbers or more.
std::vector<NumericRow> numeric_rows(const std::filesystem::path& path, std::size_t min_fields) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open the file");
  tp::LineReader r(in, path.string());
  std::vector<NumericRow> rows;
  std::string line;
  bool header = true;
  while (r.next(line)) {
    const std::vector<std::string> t = tp::split_ws(line);
    if (t.empty()) continue;
    double first = 0.0;
    if (header && !tp::parse_double(t[0], first)) continue;
    header = false;
    if (t.size() < min_fields)
      throw InputError(r.where(),
                       "has " + std::to_string(t.size()) + " fields, expected " +
                           std::to_string(min_fields) + " or more",
                       "check that the file is complete (a WAMIT numeric file)");
    NumericRow row;
    row.line = r.line_number();
    for (const std::string& s : t) row.v.push_back(tp::to_double(s, r.where(), "field"));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(path.string(), "holds no numeric rows");
  return rows;
}

int mode_index(double v, const std::filesystem::path& p, int line) {
  const long long i = std::llround(v);
  if (static_cast<double>(i) != v || i < 1 || i > 10000)
    throw InputError(p.string() + ":" + std::to_string(line),
                     "mode index " + std::to_string(v) + " is not a positive integer");
  return static_cast<int>(i - 1);
}

// Index of x in xs (relative tolerance 1e-6), appended when new.
std::size_t find_add(std::vector<double>& xs, double x) {
  for (std::size_t k = 0; k < xs.size(); ++k)
    if (std::abs(xs[k] - x) <= 1e-6 * std::max(1.0, std::abs(x))) return k;
  xs.push_back(x);
  return xs.size() - 1;
}

bool rot(int i) { return i >= 3 && i < 6; }

double length_power(double l, int power) { return std::pow(l, power); }

void require_unit_length(const WamitReadOptions& o, int i, const std::filesystem::path& p) {
  if (i >= 6 && o.length_scale != 1.0)
    throw InputError(p.string(),
                     "generalized modes with ULEN = " + std::to_string(o.length_scale) +
                         " cannot be dimensionalised",
                     "use files written with ULEN = 1");
}

std::filesystem::path with_ext(const std::filesystem::path& stem, const char* ext) {
  return std::filesystem::path(stem.string() + ext);
}

// What the files of one WAMIT run share: the periods and headings met so far (indices into these
// are shared by all files) and the number of modes.
struct WamitGrid {
  bool omega_first = false;  // IPEROUT=2: the first column is omega (rad/s), not the period
  std::vector<double> periods, headings;
  int n = 0;
};

// Reads a .2/.3/.4 file into per-period tables, n x headings each, in our units and phasors.
std::vector<Eigen::MatrixXcd> read_forces(const std::filesystem::path& p, const WamitReadOptions& o,
                                          bool motion, WamitGrid& grid) {
  const std::vector<NumericRow> rows = numeric_rows(p, 5);
  struct Entry {
    std::size_t k, h;
    int i;
    std::complex<double> z;
  };
  std::vector<Entry> entries;
  for (const NumericRow& r : rows) {
    double t = r.v[0];
    if (grid.omega_first) t = 2.0 * kPi / t;
    if (!(t > 0.0))
      throw InputError(p.string() + ":" + std::to_string(r.line), "period must be positive");
    const std::size_t k = find_add(grid.periods, t);
    const std::size_t h = find_add(grid.headings, r.v[1]);
    const int i = mode_index(r.v[2], p, r.line);
    require_unit_length(o, i, p);
    grid.n = std::max(grid.n, i + 1);
    // WAMIT's phasor (e^{+i omega t}) from Re, Im (or modulus and phase) and back to ours.
    std::complex<double> w = r.v.size() >= 7 ? std::complex<double>(r.v[5], r.v[6])
                                             : std::polar(r.v[3], r.v[4] * kPi / 180.0);
    const double scale =
        motion ? 1.0 / length_power(o.length_scale, rot(i) ? 1 : 0)
               : o.water_density * o.gravity * length_power(o.length_scale, rot(i) ? 3 : 2);
    entries.push_back({k, h, i, std::conj(w) * scale});
  }
  std::vector<Eigen::MatrixXcd> table(grid.periods.size(), Eigen::MatrixXcd());
  for (auto& m : table)
    m = Eigen::MatrixXcd::Zero(grid.n, static_cast<Eigen::Index>(grid.headings.size()));
  for (const Entry& e : entries) table[e.k](e.i, static_cast<Eigen::Index>(e.h)) = e.z;
  return table;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// IPEROUT of the .cfg beside the files: true for 2 (frequencies), false for 1 (periods) or no
// .cfg; throws InputError for 3 (wavenumbers).
bool frequencies_first(const std::filesystem::path& stem) {
  bool omega_first = false;
  if (std::ifstream cfg(with_ext(stem, ".cfg")); cfg) {
    std::string line;
    while (std::getline(cfg, line)) {
      std::string t = tp::upper(tp::trim(line));
      t.erase(std::remove(t.begin(), t.end(), ' '), t.end());
      if (t.rfind("IPEROUT=", 0) == 0) omega_first = t.substr(8, 1) == "2";
      if (t.rfind("IPEROUT=", 0) == 0 && t.substr(8, 1) != "1" && t.substr(8, 1) != "2")
        throw InputError(with_ext(stem, ".cfg").string(),
                         "IPEROUT " + t.substr(8) + " (wavenumbers) is not supported",
                         "write the files with IPEROUT=1 (periods) or 2 (frequencies)");
    }
  }
  return omega_first;
}

// One entry of the .1 file, dimensional.
struct AddedMassEntry {
  int k;  // -2 = A(0), -1 = A(inf), else period index
  int i, j;
  double a, b;
};

// The .1 file: A (and B at finite periods) made dimensional, Abar = A / (rho L^k).
std::vector<AddedMassEntry> read_added_mass(const std::filesystem::path& p1,
                                            const WamitReadOptions& o, WamitGrid& grid) {
  const double rho = o.water_density, l = o.length_scale;
  std::vector<AddedMassEntry> ab;
  for (const NumericRow& r : numeric_rows(p1, 4)) {
    const int i = mode_index(r.v[1], p1, r.line), j = mode_index(r.v[2], p1, r.line);
    require_unit_length(o, std::max(i, j), p1);
    grid.n = std::max({grid.n, i + 1, j + 1});
    const int k_len = 3 + (rot(i) ? 1 : 0) + (rot(j) ? 1 : 0);
    const double s = rho * length_power(l, k_len);
    const double per = r.v[0];
    if (per < 0.0) {
      ab.push_back({-2, i, j, r.v[3] * s, 0.0});
    } else if (per == 0.0) {
      ab.push_back({-1, i, j, r.v[3] * s, 0.0});
    } else {
      if (r.v.size() < 5)
        throw InputError(p1.string() + ":" + std::to_string(r.line),
                         "a finite period's row needs PER I J A B (5 fields)");
      const double t = grid.omega_first ? 2.0 * kPi / per : per;
      const double w = 2.0 * kPi / t;
      const int k = static_cast<int>(find_add(grid.periods, t));
      // B: Bbar = B / (rho L^k omega), omega made dimensionless by sqrt(g/L) only for L != 1:
      // with our ULEN = 1 files the omega is the dimensional one, as WAMIT's definition.
      ab.push_back({k, i, j, r.v[3] * s, r.v[4] * s * w});
    }
  }
  return ab;
}

// Added mass and damping per period, A(0) and A(inf) where given, n x n.
void fill_added_mass(HydroDatabase& db, const std::vector<AddedMassEntry>& ab, int n) {
  const auto zero = [&] { return Eigen::MatrixXd::Zero(n, n).eval(); };
  db.added_mass.assign(db.periods.size(), zero());
  db.damping.assign(db.periods.size(), zero());
  for (const AddedMassEntry& e : ab) {
    if (e.k == -2) {
      if (!db.added_mass_zero_frequency) db.added_mass_zero_frequency = zero();
      (*db.added_mass_zero_frequency)(e.i, e.j) = e.a;
    } else if (e.k == -1) {
      if (!db.added_mass_infinite_frequency) db.added_mass_infinite_frequency = zero();
      (*db.added_mass_infinite_frequency)(e.i, e.j) = e.a;
    } else {
      db.added_mass[static_cast<std::size_t>(e.k)](e.i, e.j) = e.a;
      db.damping[static_cast<std::size_t>(e.k)](e.i, e.j) = e.b;
    }
  }
}

// Every table padded with zeros to n x nh (a file read early may know fewer modes or headings).
std::vector<Eigen::MatrixXcd> padded(std::vector<Eigen::MatrixXcd> t, int n, std::size_t nh) {
  for (auto& m : t) {
    Eigen::MatrixXcd x = Eigen::MatrixXcd::Zero(n, static_cast<Eigen::Index>(nh));
    x.topLeftCorner(m.rows(), m.cols()) = m;
    m = x;
  }
  return t;
}

// XBODY from the .out, when there is one: the point the rigid modes refer to (BEMIO's CG).
void read_reference_point(const std::filesystem::path& stem, HydroDatabase& db) {
  if (std::ifstream out(with_ext(stem, ".out")); out) {
    std::string line;
    while (std::getline(out, line)) {
      if (line.find("XBODY =") == std::string::npos) continue;
      const std::vector<std::string> t = tp::split_ws(line);
      double x = 0, y = 0, z = 0;
      if (t.size() >= 9 && tp::parse_double(t[2], x) && tp::parse_double(t[5], y) &&
          tp::parse_double(t[8], z))
        db.reference_point = {x, y, z};
      break;
    }
  }
}

// The .hst: C = Cbar rho g L^k, n x n (zero without the file).
Eigen::MatrixXd read_restoring(const std::filesystem::path& stem, const WamitReadOptions& o,
                               int n) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  if (!std::filesystem::exists(with_ext(stem, ".hst"))) return c;
  const std::filesystem::path ph = with_ext(stem, ".hst");
  for (const NumericRow& r : numeric_rows(ph, 3)) {
    const int i = mode_index(r.v[0], ph, r.line), j = mode_index(r.v[1], ph, r.line);
    if (i >= n || j >= n)
      throw InputError(ph.string() + ":" + std::to_string(r.line),
                       "mode " + std::to_string(std::max(i, j) + 1) + " beyond the " +
                           std::to_string(n) + " modes of the .1 file");
    require_unit_length(o, std::max(i, j), ph);
    c(i, j) = r.v[2] * o.water_density * o.gravity *
              length_power(o.length_scale, 2 + (rot(i) ? 1 : 0) + (rot(j) ? 1 : 0));
  }
  return c;
}

}  // namespace

HydroDatabase read_wamit(const std::filesystem::path& path, const WamitReadOptions& o) {
  std::filesystem::path stem = path;
  stem.replace_extension();
  const std::filesystem::path p1 = with_ext(stem, ".1");
  if (!std::filesystem::exists(p1))
    throw InputError(p1.string(), "not found", "a WAMIT reference needs at least its .1 file");
  WamitGrid grid;
  grid.omega_first = frequencies_first(stem);
  HydroDatabase db;
  db.body_name = stem.filename().string();
  db.water_density = o.water_density;
  db.gravity = o.gravity;
  const std::vector<AddedMassEntry> ab = read_added_mass(p1, o, grid);
  if (grid.n < 6) grid.n = 6;

  // .3 (else .2), .4: periods must be those of .1.
  std::vector<Eigen::MatrixXcd> haskind, pressure, motion;
  const std::size_t np1 = grid.periods.size();
  if (std::filesystem::exists(with_ext(stem, ".2")))
    haskind = read_forces(with_ext(stem, ".2"), o, false, grid);
  if (std::filesystem::exists(with_ext(stem, ".3")))
    pressure = read_forces(with_ext(stem, ".3"), o, false, grid);
  if (std::filesystem::exists(with_ext(stem, ".4")))
    motion = read_forces(with_ext(stem, ".4"), o, true, grid);
  if (grid.periods.size() != np1)
    throw InputError(stem.string() + ".*",
                     "the force or RAO files have periods that the .1 file does not have");
  const int n = grid.n;
  db.mode_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int j = 6; j < n; ++j) db.mode_names.push_back("mode_" + std::to_string(j + 1));
  db.periods = grid.periods;
  db.headings_deg = grid.headings;
  fill_added_mass(db, ab, n);
  db.excitation_haskind = padded(std::move(haskind), n, grid.headings.size());
  db.excitation_pressure = padded(std::move(pressure), n, grid.headings.size());
  db.motion = padded(std::move(motion), n, grid.headings.size());
  read_reference_point(stem, db);
  db.restoring = read_restoring(stem, o, n);
  db.mass = Eigen::MatrixXd::Zero(n, n);
  return db;
}

int CsvRows::column(const std::string& name) const {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return static_cast<int>(k);
  return -1;
}

int CsvRows::require(const std::string& name) const {
  const int c = column(name);
  if (c < 0)
    throw InputError(file.string() + ":1", "has no column '" + name + "'",
                     "the header must name the columns of docs/REFERENCE_FORMAT.md");
  return c;
}

double CsvRows::number(std::size_t row, int c) const {
  const std::string where = file.string() + ":" + std::to_string(lines[row]);
  if (c < 0 || static_cast<std::size_t>(c) >= rows[row].size())
    throw InputError(where, "has too few fields");
  return tp::to_double(tp::trim(rows[row][static_cast<std::size_t>(c)]), where,
                       "'" + header[static_cast<std::size_t>(c)] + "'");
}

CsvRows read_csv_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open the file");
  CsvRows out;
  out.file = path;
  tp::LineReader r(in, path.string());
  std::string line;
  while (r.next(line)) {
    if (tp::trim(line).empty() || tp::trim(line)[0] == '#') continue;
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
      const char ch = line[k];
      if (quoted) {
        if (ch == '"' && k + 1 < line.size() && line[k + 1] == '"') {
          cell += '"';
          ++k;
        } else if (ch == '"') {
          quoted = false;
        } else {
          cell += ch;
        }
      } else if (ch == '"') {
        quoted = true;
      } else if (ch == ',') {
        cells.push_back(tp::trim(cell));
        cell.clear();
      } else {
        cell += ch;
      }
    }
    cells.push_back(tp::trim(cell));
    if (out.header.empty()) {
      out.header = cells;
      continue;
    }
    if (cells.size() != out.header.size())
      throw InputError(r.where(), "has " + std::to_string(cells.size()) + " fields, the header " +
                                      std::to_string(out.header.size()));
    out.rows.push_back(std::move(cells));
    out.lines.push_back(r.line_number());
  }
  if (out.header.empty()) throw InputError(path.string(), "is empty (no header line)");
  return out;
}

ReferenceSet read_reference_csv(const std::filesystem::path& path, double gravity) {
  (void)gravity;
  const CsvRows t = read_csv_rows(path);
  const int c_period = t.column("period_s"), c_omega = t.column("omega_rad_s");
  if (c_period < 0 && c_omega < 0)
    throw InputError(path.string() + ":1", "has neither a 'period_s' nor an 'omega_rad_s' column");
  const int c_q = t.require("quantity");
  int c_item = t.column("mode");
  if (c_item < 0) c_item = t.column("point");
  if (c_item < 0) throw InputError(path.string() + ":1", "has no 'mode' (or 'point') column");
  const int c_abs = t.require("abs");
  const int c_phase = t.column("phase_deg"), c_heading = t.column("heading_deg");
  static const std::set<std::string> known = {"added_mass", "damping",      "excitation",
                                              "rao",        "displacement", "stress"};
  ReferenceSet out;
  out.source = path.filename().string();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string where = path.string() + ":" + std::to_string(t.lines[r]);
    ReferenceValue v;
    v.line = t.lines[r];
    v.quantity = lower(t.rows[r][static_cast<std::size_t>(c_q)]);
    if (!known.count(v.quantity))
      throw InputError(where, "quantity '" + v.quantity + "' is unknown",
                       "use added_mass, damping, excitation, rao, displacement or stress");
    v.period = c_period >= 0 ? t.number(r, c_period) : 2.0 * kPi / t.number(r, c_omega);
    if (!(v.period > 0.0) || !std::isfinite(v.period))
      throw InputError(where, "the period (or frequency) must be positive");
    v.item = t.rows[r][static_cast<std::size_t>(c_item)];
    v.abs = t.number(r, c_abs);
    const bool has_phase = c_phase >= 0 && !t.rows[r][static_cast<std::size_t>(c_phase)].empty();
    v.phase_deg = has_phase ? t.number(r, c_phase) : kNaN;
    const bool coefficient = v.quantity == "added_mass" || v.quantity == "damping";
    if (coefficient) {
      if (has_phase)
        throw InputError(where, v.quantity + " is real: leave phase_deg empty",
                         "give the signed value in 'abs'");
      const std::size_t dash = v.item.find('-');
      long long i = 0, j = 0;
      const bool ok = dash == std::string::npos ? tp::parse_integer(v.item, i) && (j = i) > 0
                                                : tp::parse_integer(v.item.substr(0, dash), i) &&
                                                      tp::parse_integer(v.item.substr(dash + 1), j);
      if (!ok || i < 1 || j < 1)
        throw InputError(where, "mode '" + v.item + "' is not a mode or a pair i-j");
      v.item = std::to_string(i) + "-" + std::to_string(j);
      v.heading_deg = kNaN;
    } else {
      if (c_heading < 0 || t.rows[r][static_cast<std::size_t>(c_heading)].empty())
        throw InputError(where, v.quantity + " needs a heading_deg");
      v.heading_deg = t.number(r, c_heading);
      if (v.abs < 0.0) throw InputError(where, "abs must not be negative for " + v.quantity);
      long long i = 0;
      const bool point = v.quantity == "displacement" || v.quantity == "stress";
      if (point ? v.item.find(':') == std::string::npos : !tp::parse_integer(v.item, i) || i < 1)
        throw InputError(where, point ? "'" + v.item + "' is not <point>:<component>"
                                      : "mode '" + v.item + "' is not a mode number");
    }
    out.values.push_back(std::move(v));
  }
  if (out.values.empty()) throw InputError(path.string(), "holds no reference values");
  return out;
}

ReferenceSet reference_from_database(const HydroDatabase& db, const std::string& source) {
  ReferenceSet out;
  out.source = source;
  const int n = db.modes();
  double largest = 0.0;
  for (const auto& a : db.added_mass) largest = std::max(largest, a.cwiseAbs().maxCoeff());
  double largest_b = 0.0;
  for (const auto& b : db.damping) largest_b = std::max(largest_b, b.cwiseAbs().maxCoeff());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double pa = 0.0, pb = 0.0;
      for (std::size_t k = 0; k < db.periods.size(); ++k) {
        pa = std::max(pa, std::abs(db.added_mass[k](i, j)));
        pb = std::max(pb, std::abs(db.damping[k](i, j)));
      }
      const std::string item = std::to_string(i + 1) + "-" + std::to_string(j + 1);
      for (std::size_t k = 0; k < db.periods.size(); ++k) {
        if (pa > 1e-6 * largest)
          out.values.push_back(
              {db.periods[k], kNaN, "added_mass", item, db.added_mass[k](i, j), kNaN, 0});
        if (pb > 1e-6 * largest_b)
          out.values.push_back(
              {db.periods[k], kNaN, "damping", item, db.damping[k](i, j), kNaN, 0});
      }
    }
  const auto forces = [&](const std::vector<Eigen::MatrixXcd>& t, const char* q, bool motion) {
    if (t.empty()) return;
    double largest_f = 0.0;
    for (const auto& x : t) largest_f = std::max(largest_f, x.cwiseAbs().maxCoeff());
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      for (int i = 0; i < n; ++i) {
        double peak = 0.0;
        for (const auto& x : t) peak = std::max(peak, std::abs(x(i, static_cast<Eigen::Index>(h))));
        if (peak <= 1e-9 * largest_f) continue;
        const double s = motion && rot(i) ? 180.0 / kPi : 1.0;
        for (std::size_t k = 0; k < db.periods.size(); ++k) {
          const std::complex<double> z = t[k](i, static_cast<Eigen::Index>(h));
          out.values.push_back({db.periods[k], db.headings_deg[h], q, std::to_string(i + 1),
                                s * std::abs(z), -std::arg(z) * 180.0 / kPi, 0});
        }
      }
  };
  forces(db.excitation_pressure.empty() ? db.excitation_haskind : db.excitation_pressure,
         "excitation", false);
  forces(db.motion, "rao", true);
  return out;
}

}  // namespace flexwave
