// WAMIT-format files (io/WamitWriter.hpp) read back by re-implementations of the reading rules of
// BEMIO (WEC-Sim readWAMIT.m) and BEMRosetta (wamit.cpp Load_out, Load_1, Load_Forces, Load_hst,
// Load_cfg) as docs FORMATS.md section 1 records them: marker lines, the CG from XBODY, A(0) and
// A(inf) blocks and rows, periods descending, ULEN = 1 nondimensionalisation, conjugated phases.
// Each parser gives back our dimensional numbers to the precision written. Also the round trip
// through io/ReferenceReader's read_wamit and the move of the rigid modes to the CG.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "hydrostatics/ClassicalRestoring.hpp"
#include "io/ReferenceReader.hpp"
#include "io/WamitWriter.hpp"
#include "pipeline/HydroExport.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace {

using flexwave::HydroDatabase;
using cd = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

// A database with n modes, periods given in ascending order (the writer must sort), two headings,
// A(0) and A(inf), random values of realistic size.
HydroDatabase sample(int n, bool limits) {
  std::mt19937 gen(42 + n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  HydroDatabase db;
  db.body_name = "sample";
  db.water_density = 1025.0;
  db.gravity = 9.80665;
  db.centre_of_gravity = {0.5, -0.25, -3.0};
  db.reference_point = db.centre_of_gravity;
  db.centre_of_buoyancy = {0.5, -0.25, -4.5};
  db.volume = 1234.5;
  db.waterplane_area = 321.0;
  db.mode_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int j = 6; j < n; ++j) db.mode_names.push_back("mode_0" + std::to_string(j + 1));
  db.periods = {4.5, 6.0, 9.25, 14.0};
  db.headings_deg = {0.0, 135.0};
  const auto mat = [&](double s) {
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = s * (i == j ? 1.0 + 0.5 * u(gen) : 0.2 * u(gen));
    return m;
  };
  const auto cmat = [&](double s) {
    Eigen::MatrixXcd m(n, 2);
    for (int i = 0; i < n; ++i)
      for (int h = 0; h < 2; ++h) m(i, h) = s * cd(u(gen), u(gen));
    return m;
  };
  for (std::size_t k = 0; k < db.periods.size(); ++k) {
    db.added_mass.push_back(mat(1e6));
    db.damping.push_back(mat(1e5));
    db.excitation_pressure.push_back(cmat(3e6));
    db.excitation_haskind.push_back(db.excitation_pressure.back() + cmat(1e3));
    db.excitation_froude_krylov.push_back(cmat(2e6));
    db.motion.push_back(cmat(0.8));
  }
  if (limits) {
    db.added_mass_zero_frequency = mat(1.2e6);
    db.added_mass_infinite_frequency = mat(0.8e6);
  }
  db.restoring = mat(1e7);
  db.mass = mat(1e6);
  db.external_damping = mat(1e4);
  db.external_stiffness = mat(1e8);
  return db;
}

std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}
std::vector<std::string> tokens(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> t;
  std::string x;
  while (is >> x) t.push_back(x);
  return t;
}
std::vector<double> numbers(const std::string& s) {  // textscan(s, '%f'): stops at a non-number
  std::istringstream is(s);
  std::vector<double> v;
  double x;
  while (is >> x) v.push_back(x);
  return v;
}
bool has(const std::string& s, const char* what) { return s.find(what) != std::string::npos; }
std::string after_colon(const std::string& s) { return s.substr(s.find(':') + 1); }
bool blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

// ---- BEMIO readWAMIT.m rules (raw = the file without blank lines) ----
struct Bemio {
  std::string body;
  double g = 0, h = 0;
  Eigen::Vector3d cg = Eigen::Vector3d::Constant(NAN), cb = Eigen::Vector3d::Constant(NAN);
  double vo = 0;
  Eigen::MatrixXd khs = Eigen::MatrixXd::Zero(6, 6);
  std::map<int, Eigen::MatrixXd> a, b;  // by period index
  Eigen::MatrixXd a0, ainf;
  std::vector<double> t;
  std::vector<double> theta;
  std::map<std::tuple<int, int, int>, std::pair<double, double>> ex;  // (mode, heading, period)
  int dof = 6;
  Eigen::MatrixXd gbm_m, gbm_b, gbm_c, gbm_h;
};

bool bemio_stop(const std::string& s) {
  return has(s, "*******************************") || has(s, "EXCITING FORCES AND MOMENTS") ||
         has(s, "RESPONSE AMPLITUDE OPERATORS");
}

Bemio read_bemio(const std::filesystem::path& out, const char* ex_marker, int n) {
  std::vector<std::string> raw;
  for (const auto& l : lines_of(out))
    if (!blank(l)) raw.push_back(l);
  Bemio r;
  r.a0 = r.ainf = Eigen::MatrixXd::Zero(n, n);
  int nf = 0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string& s = raw[i];
    if ((has(s, "Input from Geometric Data File") || has(s, "N=")) &&
        (has(s, ".GDF") || has(s, ".gdf"))) {
      std::string x = s;
      std::replace(x.begin(), x.end(), '.', ' ');
      const auto t = tokens(x);
      r.body = t[t.size() - 2];
    }
    if (has(s, "Gravity:")) r.g = std::stod(tokens(s)[1]);
    if (has(s, "Water depth:")) {
      const auto t = tokens(s);
      r.h = t[2] == "infinite" ? INFINITY : std::stod(t[2]);
    }
    if (has(s, "XBODY =")) {
      const auto t = tokens(s);
      r.cg = {std::stod(t[2]), std::stod(t[5]), std::stod(t[8])};
    }
    if (has(s, "Volumes (VOLX,VOLY,VOLZ):")) {
      auto v = numbers(after_colon(s));
      std::sort(v.begin(), v.end());
      r.vo = v[v.size() / 2];
    }
    if (has(s, "Center of Buoyancy (Xb,Yb,Zb):")) {
      const auto v = numbers(after_colon(s));
      r.cb = r.cg + Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (has(s, "Hydrostatic and gravitational")) {
      auto v = numbers(after_colon(raw[i + 1]));
      for (int k = 0; k < 3; ++k)
        r.khs(2, 2 + k) = r.khs(2 + k, 2) = v[static_cast<std::size_t>(k)];
      v = numbers(after_colon(raw[i + 2]));
      for (int k = 0; k < 3; ++k) r.khs(3, 3 + k) = v[static_cast<std::size_t>(k)];
      r.khs(4, 3) = v[1];
      v = numbers(after_colon(raw[i + 3]));
      for (int k = 0; k < 2; ++k) r.khs(4, 4 + k) = v[static_cast<std::size_t>(k)];
    }
    if (has(s, "Wave period")) {
      int kind = -1;
      if (has(s, "Wave period = infinite")) kind = 0;
      if (has(s, "Wave period = zero")) kind = 1;
      if (has(s, "Wave period (sec)")) {
        kind = 2;
        ++nf;
        r.t.push_back(numbers(s.substr(s.find('=') + 1))[0]);
        r.a[nf] = r.b[nf] = Eigen::MatrixXd::Zero(n, n);
      }
      for (std::size_t k = i + 4; k < raw.size() && !bemio_stop(raw[k]); ++k) {
        const auto v = numbers(raw[k]);
        const int ii = static_cast<int>(v[0]) - 1, jj = static_cast<int>(v[1]) - 1;
        if (kind == 0) r.a0(ii, jj) = v[2];
        if (kind == 1) r.ainf(ii, jj) = v[2];
        if (kind == 2) {
          r.a[nf](ii, jj) = v[2];
          r.b[nf](ii, jj) = v[3];
        }
      }
    }
    if (has(s, ex_marker)) {
      int nh = 0;
      std::size_t k = i + 1;
      r.theta.clear();
      while (k < raw.size() && has(raw[k], "Wave Heading")) {
        ++nh;
        r.theta.push_back(numbers(after_colon(raw[k]))[0]);
        k += 2;
        while (k < raw.size() && !bemio_stop(raw[k]) && !has(raw[k], "Wave Heading")) {
          const auto v = numbers(raw[k]);
          r.ex[{std::abs(static_cast<int>(v[0])), nh, nf}] = {v[1], v[2] * kPi / 180.0};
          ++k;
        }
      }
    }
  }
  // Generalized modes: NEWMDS in the .cfg, then .mmx and .hst (from line 2).
  std::filesystem::path stem = out;
  stem.replace_extension();
  for (const auto& l : lines_of(stem.string() + ".cfg"))
    if (has(l, "NEWMDS")) {
      std::string x = l;
      for (char& c : x)
        if (c == '(' || c == ')' || c == '=') c = ' ';
      const auto t = tokens(x);
      if (l.size() > 6 && l[6] == '(')
        r.dof += std::stoi(t[2]);
      else
        r.dof += std::stoi(t[1]);
    }
  if (r.dof > 6) {
    r.gbm_m = r.gbm_b = r.gbm_c = r.gbm_h = Eigen::MatrixXd::Zero(r.dof, r.dof);
    std::vector<std::string> mmx;
    for (const auto& l : lines_of(stem.string() + ".mmx"))
      if (!blank(l)) mmx.push_back(l);
    for (std::size_t i = 0; i < mmx.size(); ++i)
      if (has(mmx[i], "External force matrices"))
        for (int k = 1; k <= r.dof * r.dof; ++k) {
          const auto v = numbers(mmx[i + static_cast<std::size_t>(k) + 1]);
          const int ii = static_cast<int>(v[0]) - 1, jj = static_cast<int>(v[1]) - 1;
          r.gbm_m(ii, jj) = v[2];
          r.gbm_b(ii, jj) = v[3];
          r.gbm_c(ii, jj) = v[4];
        }
    std::vector<std::string> hst;
    for (const auto& l : lines_of(stem.string() + ".hst"))
      if (!blank(l)) hst.push_back(l);
    for (std::size_t i = 1; i < hst.size(); ++i) {  // BEMIO drops line 1
      const auto v = numbers(hst[i]);
      r.gbm_h(static_cast<int>(v[0]) - 1, static_cast<int>(v[1]) - 1) = v[2];
    }
  }
  return r;
}

// ---- BEMRosetta wamit.cpp rules ----
struct Rosetta {
  int nb = 0;
  std::string name;
  double g = 0, len = 0, rho = 0;
  Eigen::Vector3d c0 = Eigen::Vector3d::Constant(NAN), cg = c0;
  bool dimensioned = false;
  Eigen::MatrixXd mass;
  std::vector<double> head;
  std::vector<double> t;
  std::vector<Eigen::MatrixXd> a, b;
  Eigen::MatrixXd a0, ainf;
  std::map<std::tuple<int, int, int>, cd> ex;  // (heading, period, mode)
};

Rosetta read_rosetta_out(const std::filesystem::path& out, int n) {
  const std::vector<std::string> l = lines_of(out);
  Rosetta r;
  std::size_t i = 0;
  for (; i < l.size(); ++i) {
    const std::string& s = l[i];
    if (has(s, "N=") && !has(s, "Body number:")) {
      ++r.nb;  // a multibody .gdf line; must not occur here
    } else if (has(s, "Input from Geometric Data File:")) {
      r.nb = 1;
      r.name = tokens(after_colon(s))[0];
    } else if (has(s, "POTEN run date and starting time:")) {
      r.dimensioned = true;
    } else if (has(s, "Gravity:")) {
      const auto t = tokens(s);
      r.g = std::stod(t[1]);
      r.len = std::stod(t[4]);
    } else if (has(s, "Water depth:")) {
      r.rho = std::stod(tokens(s)[5]);
    } else if (has(s, "XBODY =")) {
      EXPECT_TRUE(r.dimensioned) << "c0 matrix is not dimensioned (no POTEN line before XBODY)";
      const auto t = tokens(s);
      r.c0 = {std::stod(t[2]), std::stod(t[5]), std::stod(t[8])};
    } else if (has(s, "Center of Gravity  (Xg,Yg,Zg):")) {
      const auto t = tokens(s);
      r.cg = {std::stod(t[4]), std::stod(t[5]), std::stod(t[6])};
    } else if (has(s, "Global body and external mass matrix:")) {
      r.mass.resize(6, 6);
      for (int row = 0; row < 6; ++row) {
        const auto v = numbers(l[++i]);
        for (int c = 0; c < 6; ++c) r.mass(row, c) = v[static_cast<std::size_t>(c)];
      }
    } else if (has(s, "Output from  WAMIT")) {
      break;
    }
  }
  // Headings: up to the first "FORCES AND MOMENTS" or "****" after headings were found.
  for (std::size_t k = i; k < l.size(); ++k) {
    if (!r.head.empty() && (has(l[k], "*********************") || has(l[k], "FORCES AND MOMENTS")))
      break;
    if (has(l[k], "Wave Heading (deg) :")) r.head.push_back(std::stod(tokens(l[k])[4]));
  }
  const auto load_a = [&](const char* marker, Eigen::MatrixXd& a) {
    for (std::size_t k = i; k < l.size(); ++k)
      if (has(l[k], marker)) {
        a = Eigen::MatrixXd::Constant(n, n, NAN);
        for (k += 7; k < l.size() && !blank(l[k]); ++k) {  // GetLine(6), then rows to a blank
          const auto v = numbers(l[k]);
          a(static_cast<int>(v[0]) - 1, static_cast<int>(v[1]) - 1) = v[2];
        }
        return;
      }
  };
  load_a("Wave period = infinite", r.a0);
  load_a("Wave period = zero", r.ainf);
  int ifr = -1;
  for (std::size_t k = i; k < l.size(); ++k) {
    if (!has(l[k], "Wave period (sec)")) continue;
    ++ifr;
    r.t.push_back(std::stod(tokens(l[k])[4]));
    r.a.push_back(Eigen::MatrixXd::Constant(n, n, NAN));
    r.b.push_back(Eigen::MatrixXd::Constant(n, n, NAN));
    for (++k; k < l.size(); ++k) {
      if (has(l[k], "ADDED-MASS AND DAMPING COEFFICIENTS")) {
        for (k += 3; k < l.size() && !blank(l[k]); ++k) {
          const auto v = numbers(l[k]);
          const int ii = static_cast<int>(v[0]) - 1, jj = static_cast<int>(v[1]) - 1;
          EXPECT_LT(ii, n);
          r.a.back()(ii, jj) = v[2];
          r.b.back()(ii, jj) = v[3];
        }
      } else if (has(l[k], "DIFFRACTION EXCITING FORCES AND MOMENTS")) {
        int ih = 0;
        for (++k; k < l.size(); ++k) {
          if (!has(l[k], "Wave Heading (deg) :")) continue;
          const double hd = std::stod(tokens(l[k])[4]);
          const auto it = std::find_if(r.head.begin(), r.head.end(),
                                       [&](double x) { return std::abs(x - hd) < 1e-3; });
          if (it != r.head.end())
            for (k += 4; k < l.size() && !blank(l[k]); ++k) {
              const auto v = numbers(l[k]);
              r.ex[{ih, ifr, std::abs(static_cast<int>(v[0])) - 1}] =
                  std::polar(v[1], v[2] * kPi / 180.0);
            }
          if (++ih >= static_cast<int>(r.head.size())) break;
        }
      } else if (has(l[k], "*************************************")) {
        --k;
        break;
      }
    }
  }
  return r;
}

// BEMRosetta Load_1 / Load_Forces / Load_hst / Load_cfg: leading non-numeric lines skipped, first
// column T when IPEROUT = 1 (or, without .cfg, when it decreases), PER < 0 = A(0), PER = 0 =
// A(inf).
struct RosettaNumeric {
  int iperout = 0;
  std::vector<double> t;                                                 // in file order
  std::map<std::tuple<double, int, int>, std::pair<double, double>> ab;  // (T, i, j) -> (A, B)
  std::map<std::pair<int, int>, double> a0, ainf, hst;
  std::map<std::tuple<double, double, int>, cd> f3;  // (T, beta, i) -> Re + i Im (cols 6, 7)
};
std::vector<std::vector<double>> rows_skipping_header(const std::filesystem::path& p) {
  std::vector<std::vector<double>> out;
  bool header = true;
  for (const auto& l : lines_of(p)) {
    const auto v = numbers(l);
    if (header && v.empty()) continue;
    header = false;
    if (!v.empty()) out.push_back(v);
  }
  return out;
}
RosettaNumeric read_rosetta_numeric(const std::filesystem::path& stem) {
  RosettaNumeric r;
  for (const auto& l : lines_of(stem.string() + ".cfg")) {
    std::string x = l;
    std::replace(x.begin(), x.end(), '=', ' ');
    const auto t = tokens(x);
    if (t.size() >= 2 && t[0] == "IPEROUT") r.iperout = std::stoi(t[1]);
  }
  for (const auto& v : rows_skipping_header(stem.string() + ".1")) {
    const int i = static_cast<int>(v[1]), j = static_cast<int>(v[2]);
    if (v[0] < 0)
      r.a0[{i, j}] = v[3];
    else if (v[0] == 0)
      r.ainf[{i, j}] = v[3];
    else {
      if (std::find(r.t.begin(), r.t.end(), v[0]) == r.t.end()) r.t.push_back(v[0]);
      r.ab[{v[0], i, j}] = {v[3], v[4]};
    }
  }
  for (const auto& v : rows_skipping_header(stem.string() + ".3"))
    r.f3[{v[0], v[1], static_cast<int>(v[2])}] = cd(v[5], v[6]);
  for (const auto& v : rows_skipping_header(stem.string() + ".hst"))
    r.hst[{static_cast<int>(v[0]), static_cast<int>(v[1])}] = v[2];
  return r;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

void check_bemio(const HydroDatabase& db, const std::filesystem::path& dir) {
  const int n = db.modes();
  const double rho = db.water_density, g = db.gravity;
  const Bemio r = read_bemio(dir / "sample.out", "DIFFRACTION EXCITING FORCES AND MOMENTS", n);
  EXPECT_EQ(r.body, "sample");
  EXPECT_NEAR(r.g, g, 1e-6);
  EXPECT_TRUE(std::isinf(r.h));
  EXPECT_LT((r.cg - db.centre_of_gravity).norm(), 1e-6);  // CG from XBODY
  EXPECT_LT((r.cb - db.centre_of_buoyancy).norm(), 1e-5);
  EXPECT_LT(rel(r.vo, db.volume), 1e-6);
  // Restoring (nondimensional in .out), BEMIO's fill of the upper triangle.
  for (auto [i, j] : {std::pair{2, 2}, {2, 3}, {2, 4}, {3, 3}, {3, 4}, {3, 5}, {4, 4}, {4, 5}})
    EXPECT_LT(rel(r.khs(i, j) * rho * g, db.restoring(i, j)), 2e-6) << i << "," << j;
  // Periods descending; A and B dimensional again.
  std::vector<double> sorted = db.periods;
  std::sort(sorted.rbegin(), sorted.rend());
  ASSERT_EQ(r.t.size(), sorted.size());
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    EXPECT_NEAR(r.t[k], sorted[k], 1e-5 * sorted[k]);
    const std::size_t src = static_cast<std::size_t>(
        std::find(db.periods.begin(), db.periods.end(), sorted[k]) - db.periods.begin());
    const double w = 2 * kPi / sorted[k];
    const Eigen::MatrixXd& a = r.a.at(static_cast<int>(k) + 1);
    const Eigen::MatrixXd& b = r.b.at(static_cast<int>(k) + 1);
    EXPECT_LT((a * rho - db.added_mass[src]).norm(), 1e-6 * db.added_mass[src].norm());
    EXPECT_LT((b * rho * w - db.damping[src]).norm(), 1e-6 * db.damping[src].norm());
    // Diffraction (= pressure) exciting forces: modulus and phase give back conj of ours.
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      for (int i = 0; i < n; ++i) {
        const auto& [ma, ph] = r.ex.at({i + 1, static_cast<int>(h) + 1, static_cast<int>(k) + 1});
        const cd ours = db.excitation_pressure[src](i, static_cast<Eigen::Index>(h));
        const cd back = std::conj(std::polar(ma, ph)) * rho * g;
        EXPECT_LT(std::abs(back - ours), 2e-6 * std::abs(ours)) << "mode " << i + 1;
      }
  }
  EXPECT_EQ(r.theta, db.headings_deg);
  if (db.added_mass_zero_frequency) {
    EXPECT_LT((r.a0 * rho - *db.added_mass_zero_frequency).norm(),
              1e-6 * db.added_mass_zero_frequency->norm());
    EXPECT_LT((r.ainf * rho - *db.added_mass_infinite_frequency).norm(),
              1e-6 * db.added_mass_infinite_frequency->norm());
  }
  EXPECT_EQ(r.dof, n);
  if (n > 6) {  // .mmx dimensional, .hst nondimensional (BEMIO loses line 1: C(1,1))
    EXPECT_LT((r.gbm_m - db.mass).norm(), 1e-9 * db.mass.norm());
    EXPECT_LT((r.gbm_b - db.external_damping).norm(), 1e-9 * db.external_damping.norm());
    EXPECT_LT((r.gbm_c - db.external_stiffness).norm(), 1e-9 * db.external_stiffness.norm());
    Eigen::MatrixXd c = db.restoring / (rho * g);
    c(0, 0) = 0.0;
    EXPECT_LT((r.gbm_h - c).norm(), 1e-9 * c.norm());
  }
}

void check_rosetta(const HydroDatabase& db, const std::filesystem::path& dir) {
  const int n = db.modes();
  const double rho = db.water_density, g = db.gravity;
  const Rosetta r = read_rosetta_out(dir / "sample.out", n);
  EXPECT_EQ(r.nb, 1);
  EXPECT_EQ(r.name, "sample.gdf");
  EXPECT_DOUBLE_EQ(r.len, 1.0);
  EXPECT_NEAR(r.rho, rho, 1e-6);
  EXPECT_LT((r.c0 - db.reference_point).norm(), 1e-6);
  EXPECT_LT((r.c0 + r.cg - db.centre_of_gravity).norm(), 1e-6);  // Xg relative to XBODY
  EXPECT_LT((r.mass - db.mass.topLeftCorner(6, 6)).norm(), 1e-6 * db.mass.norm());
  EXPECT_EQ(r.head, db.headings_deg);
  ASSERT_EQ(r.t.size(), db.periods.size());
  EXPECT_TRUE(std::is_sorted(r.t.rbegin(), r.t.rend()));
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    const std::size_t src = static_cast<std::size_t>(
        std::find_if(db.periods.begin(), db.periods.end(),
                     [&](double t) { return std::abs(t - r.t[k]) < 1e-5 * t; }) -
        db.periods.begin());
    ASSERT_LT(src, db.periods.size());
    const double w = 2 * kPi / db.periods[src];
    EXPECT_LT((r.a[k] * rho - db.added_mass[src]).norm(), 1e-6 * db.added_mass[src].norm());
    EXPECT_LT((r.b[k] * rho * w - db.damping[src]).norm(), 1e-6 * db.damping[src].norm());
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      for (int i = 0; i < n; ++i) {
        const cd ours = db.excitation_pressure[src](i, static_cast<Eigen::Index>(h));
        const cd back = std::conj(r.ex.at({static_cast<int>(h), static_cast<int>(k), i})) * rho * g;
        EXPECT_LT(std::abs(back - ours), 2e-6 * std::abs(ours));
      }
  }
  if (db.added_mass_zero_frequency) {
    EXPECT_LT((r.a0 * rho - *db.added_mass_zero_frequency).norm(),
              1e-6 * db.added_mass_zero_frequency->norm());
    EXPECT_LT((r.ainf * rho - *db.added_mass_infinite_frequency).norm(),
              1e-6 * db.added_mass_infinite_frequency->norm());
  }

  // Numeric files.
  const RosettaNumeric q = read_rosetta_numeric(dir / "sample");
  EXPECT_EQ(q.iperout, 1);
  ASSERT_GE(q.t.size(), 2u);
  EXPECT_TRUE(std::is_sorted(q.t.rbegin(), q.t.rend())) << "periods must be descending";
  EXPECT_EQ(q.a0.empty(), !db.added_mass_zero_frequency.has_value());
  EXPECT_EQ(q.ainf.empty(), !db.added_mass_infinite_frequency.has_value());
  for (std::size_t k = 0; k < db.periods.size(); ++k) {
    const double t = db.periods[k], w = 2 * kPi / t;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const auto& [a, b] = q.ab.at({t, i + 1, j + 1});
        EXPECT_LT(std::abs(a * rho - db.added_mass[k](i, j)), 1e-9 * db.added_mass[k].norm());
        EXPECT_LT(std::abs(b * rho * w - db.damping[k](i, j)), 1e-9 * db.damping[k].norm());
        if (db.added_mass_zero_frequency) {
          EXPECT_NEAR(q.a0.at({i + 1, j + 1}) * rho, (*db.added_mass_zero_frequency)(i, j),
                      1e-9 * db.added_mass_zero_frequency->norm());
          EXPECT_NEAR(q.ainf.at({i + 1, j + 1}) * rho, (*db.added_mass_infinite_frequency)(i, j),
                      1e-9 * db.added_mass_infinite_frequency->norm());
        }
        EXPECT_NEAR(q.hst.at({i + 1, j + 1}) * rho * g, db.restoring(i, j),
                    1e-9 * db.restoring.norm());
      }
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      for (int i = 0; i < n; ++i) {
        const cd ours = db.excitation_pressure[k](i, static_cast<Eigen::Index>(h));
        const cd back = std::conj(q.f3.at({t, db.headings_deg[h], i + 1})) * rho * g;
        EXPECT_LT(std::abs(back - ours), 1e-9 * std::abs(ours));
      }
  }
}

}  // namespace

TEST(WamitWriter, RigidFilesReadByBemioAndBemrosettaRules) {
  const HydroDatabase db = sample(6, true);
  const flexwave::test::TempDir dir_tmp("wamit_rigid");
  const std::filesystem::path& dir = dir_tmp.path();
  const auto files = flexwave::write_wamit(db, dir);
  EXPECT_EQ(files.files.size(), 8u);
  check_bemio(db, dir);
  check_rosetta(db, dir);
  // No generalized modes: no NEWMDS.
  EXPECT_EQ(flexwave::wamit_cfg_text(db).find("NEWMDS"), std::string::npos);
}

TEST(WamitWriter, GeneralizedModesReadByBemioRules) {
  const HydroDatabase db = sample(9, false);
  const flexwave::test::TempDir dir_tmp("wamit_generalized");
  const std::filesystem::path& dir = dir_tmp.path();
  flexwave::write_wamit(db, dir);
  check_bemio(db, dir);
  EXPECT_NE(flexwave::wamit_cfg_text(db).find("NEWMDS=3\n"), std::string::npos);
  // No A(0)/A(inf) rows without the limits.
  for (const auto& l : lines_of(dir / "sample.1")) EXPECT_GT(numbers(l)[0], 0.0);
}

TEST(WamitWriter, RoundTripThroughTheReferenceReader) {
  for (int n : {6, 8}) {
    const HydroDatabase db = sample(n, n == 6);
    const flexwave::test::TempDir dir_tmp("wamit_roundtrip");
    const std::filesystem::path& dir = dir_tmp.path();
    flexwave::write_wamit(db, dir);
    flexwave::WamitReadOptions o;
    o.water_density = db.water_density;
    o.gravity = db.gravity;
    const HydroDatabase r = flexwave::read_wamit(dir / "sample.3", o);
    ASSERT_EQ(r.modes(), n);
    ASSERT_EQ(r.periods.size(), db.periods.size());
    EXPECT_EQ(r.headings_deg, db.headings_deg);
    for (std::size_t k = 0; k < r.periods.size(); ++k) {
      const std::size_t src = static_cast<std::size_t>(
          std::find(db.periods.begin(), db.periods.end(), r.periods[k]) - db.periods.begin());
      ASSERT_LT(src, db.periods.size()) << "period " << r.periods[k] << " not given back exactly";
      EXPECT_LT((r.added_mass[k] - db.added_mass[src]).norm(), 1e-9 * db.added_mass[src].norm());
      EXPECT_LT((r.damping[k] - db.damping[src]).norm(), 1e-9 * db.damping[src].norm());
      EXPECT_LT((r.excitation_pressure[k] - db.excitation_pressure[src]).norm(),
                1e-9 * db.excitation_pressure[src].norm());
      EXPECT_LT((r.excitation_haskind[k] - db.excitation_haskind[src]).norm(),
                1e-9 * db.excitation_haskind[src].norm());
      EXPECT_LT((r.motion[k] - db.motion[src]).norm(), 1e-9 * db.motion[src].norm());
    }
    EXPECT_LT((r.restoring - db.restoring).norm(), 1e-9 * db.restoring.norm());
    EXPECT_LT((r.reference_point - db.reference_point).norm(), 1e-6);  // XBODY from the .out
    EXPECT_EQ(r.added_mass_zero_frequency.has_value(), n == 6);
    if (n == 6) {
      EXPECT_LT((*r.added_mass_zero_frequency - *db.added_mass_zero_frequency).norm(),
                1e-9 * db.added_mass_zero_frequency->norm());
      EXPECT_LT((*r.added_mass_infinite_frequency - *db.added_mass_infinite_frequency).norm(),
                1e-9 * db.added_mass_infinite_frequency->norm());
    }
  }
}

TEST(WamitWriter, PhaseIsTheLeadAndReIsConjugated) {
  // One value by hand: X = (1 + 1i) rho g in e^{-i omega t} leads the wave by -45 deg; WAMIT's
  // Re, Im = 1, -1 and Pha = -45.
  HydroDatabase db = sample(6, false);
  for (auto& x : db.excitation_pressure) x.setZero();
  db.excitation_pressure[0](2, 0) = cd(1.0, 1.0) * db.water_density * db.gravity;
  const std::string text = flexwave::wamit_force_text(db, 3);
  std::istringstream is(text);
  std::string line;
  bool found = false;
  while (std::getline(is, line)) {
    const auto v = numbers(line);
    if (v[0] == 4.5 && v[1] == 0.0 && v[2] == 3.0) {
      found = true;
      EXPECT_NEAR(v[3], std::sqrt(2.0), 1e-9);
      EXPECT_NEAR(v[4], -45.0, 1e-6);
      EXPECT_NEAR(v[5], 1.0, 1e-9);
      EXPECT_NEAR(v[6], -1.0, 1e-9);
    }
  }
  EXPECT_TRUE(found);
}

TEST(WamitWriter, BadDatabaseIsAClearError) {
  HydroDatabase db = sample(6, false);
  db.periods.resize(1);
  EXPECT_NE(flexwave::test::input_error_of([&] { db.validate(); }).find("two periods"),
            std::string::npos);
  db = sample(6, false);
  db.body_name = "my body.v2";
  EXPECT_NE(flexwave::test::input_error_of([&] { db.validate(); }).find("not a plain name"),
            std::string::npos);
  db = sample(6, false);
  db.damping[1].resize(5, 5);
  EXPECT_NE(flexwave::test::input_error_of([&] { db.validate(); }).find("damping is 5 x 5"),
            std::string::npos);
}

TEST(HydroExport, MovingTheRigidModesToTheCgMatchesTheMatricesComputedThere) {
  // The mass and restoring of a body about the origin, moved to its CG, equal those computed
  // about the CG directly (rigid_mass_matrix, classical_restoring with reference_point = CG).
  flexwave::RigidBodyInertia body;
  body.mass = 2.0e6;
  body.centre_of_gravity = {1.5, -0.5, -2.0};
  body.inertia_cog = flexwave::inertia_from_radii(body.mass, {8.0, 12.0, 14.0});
  flexwave::DisplacedVolume dv;
  dv.volume = body.mass / 1025.0;
  dv.centre_of_buoyancy = {1.5, -0.5, -3.0};
  dv.waterplane_area = 600.0;
  dv.waterplane_centroid = {1.5, -0.5};
  dv.i11 = 2.0e4;
  dv.i22 = 5.0e4;
  dv.i12 = 450.0;
  flexwave::ClassicalRestoringInput ri;
  ri.displaced = dv;
  ri.mass = body.mass;
  ri.centre_of_gravity = body.centre_of_gravity;
  HydroDatabase db = sample(6, false);
  db.reference_point.setZero();
  db.mass = flexwave::rigid_mass_matrix(body);
  db.restoring = flexwave::classical_restoring(ri);
  flexwave::move_reference_point(db, body.centre_of_gravity);
  const Eigen::MatrixXd m_cg = flexwave::rigid_mass_matrix(body, body.centre_of_gravity);
  ri.reference_point = body.centre_of_gravity;
  const Eigen::MatrixXd c_cg = flexwave::classical_restoring(ri);
  EXPECT_LT((db.mass - m_cg).norm(), 1e-9 * m_cg.norm());
  EXPECT_LT((db.restoring - c_cg).norm(), 1e-9 * c_cg.norm());
  EXPECT_LT((db.reference_point - body.centre_of_gravity).norm(), 1e-12);
  // Motions: the translation at the CG is u_O + theta x (G - O).
  HydroDatabase m = sample(6, false);
  m.reference_point.setZero();
  const Eigen::VectorXcd xi = m.motion[0].col(0);
  flexwave::move_reference_point(m, body.centre_of_gravity);
  const Eigen::Vector3cd theta = xi.segment<3>(3);
  const Eigen::Vector3d& r = body.centre_of_gravity;
  const Eigen::Vector3cd theta_x_r(theta(1) * r.z() - theta(2) * r.y(),
                                   theta(2) * r.x() - theta(0) * r.z(),
                                   theta(0) * r.y() - theta(1) * r.x());
  const Eigen::Vector3cd u = xi.head<3>() + theta_x_r;
  EXPECT_LT((m.motion[0].col(0).head<3>() - u).norm(), 1e-12 * u.norm());
  EXPECT_LT((m.motion[0].col(0).tail<3>() - theta).norm(), 1e-15 * (1.0 + theta.norm()));
}
