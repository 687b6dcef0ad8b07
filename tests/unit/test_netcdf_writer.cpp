// NetCDF in Capytaine's xarray layout (io/NetcdfWriter.hpp), read back with libnetcdf: the
// dimensions and coordinates BEMIO's readCAPYTAINE requires, the positional dimension order
// BEMRosetta's CapyNC_Load checks ([omega, dof, dof] and [2, omega, dir, dof]), the values
// (e^{-i omega t} phasors, not conjugated; excitation = diffraction + Froude-Krylov), and a
// rigid-only file of 6 dof beside the full one.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include "io/NetcdfWriter.hpp"
#include "support/TempDir.hpp"
#include "support/TestSupport.hpp"

namespace {

using cd = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

flexwave::HydroDatabase sample(int n) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  flexwave::HydroDatabase db;
  db.body_name = "barge";
  db.mode_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int j = 6; j < n; ++j) db.mode_names.push_back("mode_0" + std::to_string(j + 1));
  db.periods = {12.0, 5.0, 8.0};
  // Not omega^2 / g (deep water: 0.0280, 0.161, 0.0629 1/m): the writer writes what it is given.
  db.wavenumbers = {0.0301, 0.1702, 0.0703};
  db.headings_deg = {0.0, 90.0, 180.0};
  for (std::size_t k = 0; k < db.periods.size(); ++k) {
    db.added_mass.push_back(Eigen::MatrixXd::NullaryExpr(n, n, [&] { return 1e5 * u(gen); }));
    db.damping.push_back(Eigen::MatrixXd::NullaryExpr(n, n, [&] { return 1e4 * u(gen); }));
    const auto c = [&] {
      return Eigen::MatrixXcd::NullaryExpr(n, 3, [&] { return cd(u(gen), u(gen)) * 1e5; }).eval();
    };
    db.excitation_pressure.push_back(c());
    db.excitation_froude_krylov.push_back(c());
    db.excitation_haskind.push_back(c());
    db.motion.push_back(c() * 1e-5);
  }
  db.restoring = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return 1e6 * u(gen); });
  db.mass = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return 1e6 * u(gen); });
  return db;
}

struct Nc {
  int id = -1;
  explicit Nc(const std::filesystem::path& p) {
    EXPECT_EQ(nc_open(p.c_str(), NC_NOWRITE, &id), NC_NOERR);
  }
  ~Nc() { nc_close(id); }
  std::size_t dim(const char* name) const {
    int d;
    EXPECT_EQ(nc_inq_dimid(id, name, &d), NC_NOERR) << name;
    std::size_t n = 0;
    nc_inq_dimlen(id, d, &n);
    return n;
  }
  int var(const char* name) const {
    int v = -1;
    EXPECT_EQ(nc_inq_varid(id, name, &v), NC_NOERR) << "variable " << name;
    return v;
  }
  std::vector<std::string> dims_of(const char* name) const {
    const int v = var(name);
    int nd = 0;
    nc_inq_varndims(id, v, &nd);
    std::vector<int> d(static_cast<std::size_t>(nd));
    nc_inq_vardimid(id, v, d.data());
    std::vector<std::string> out;
    for (int x : d) {
      char buf[NC_MAX_NAME + 1];
      nc_inq_dimname(id, x, buf);
      out.emplace_back(buf);
    }
    return out;
  }
  std::vector<double> doubles(const char* name) const {
    const int v = var(name);
    int nd = 0;
    nc_inq_varndims(id, v, &nd);
    std::vector<int> d(static_cast<std::size_t>(nd));
    nc_inq_vardimid(id, v, d.data());
    std::size_t total = 1;
    for (int x : d) {
      std::size_t n;
      nc_inq_dimlen(id, x, &n);
      total *= n;
    }
    std::vector<double> out(total);
    EXPECT_EQ(nc_get_var_double(id, v, out.data()), NC_NOERR);
    return out;
  }
  std::vector<std::string> strings(const char* name) const {
    const int v = var(name);
    nc_type t;
    nc_inq_vartype(id, v, &t);
    EXPECT_EQ(t, NC_STRING) << name;
    int nd = 0;
    nc_inq_varndims(id, v, &nd);
    std::size_t total = 1;
    if (nd == 1) {
      int d;
      nc_inq_vardimid(id, v, &d);
      nc_inq_dimlen(id, d, &total);
    }
    std::vector<char*> p(total);
    nc_get_var_string(id, v, p.data());
    std::vector<std::string> out(p.begin(), p.end());
    nc_free_string(total, p.data());
    return out;
  }
};

}  // namespace

TEST(NetcdfWriter, CapytaineLayoutReadBackWithLibnetcdf) {
  const int n = 8;
  const flexwave::HydroDatabase db = sample(n);
  const flexwave::test::TempDir dir_tmp("netcdf_full");
  const std::filesystem::path& dir = dir_tmp.path();
  flexwave::write_netcdf(db, dir / "barge.nc");
  const Nc f(dir / "barge.nc");
  EXPECT_EQ(f.dim("omega"), 3u);
  EXPECT_EQ(f.dim("wave_direction"), 3u);
  EXPECT_EQ(f.dim("radiating_dof"), static_cast<std::size_t>(n));
  EXPECT_EQ(f.dim("influenced_dof"), static_cast<std::size_t>(n));
  EXPECT_EQ(f.dim("complex"), 2u);
  // Everything BEMIO's readCAPYTAINE stops without.
  for (const char* v : {"complex", "body_name", "g", "rho", "water_depth", "influenced_dof",
                        "radiating_dof", "omega", "wave_direction", "added_mass",
                        "radiation_damping", "diffraction_force", "Froude_Krylov_force"})
    f.var(v);
  EXPECT_EQ(f.strings("complex"), (std::vector<std::string>{"re", "im"}));
  EXPECT_EQ(f.strings("body_name"), std::vector<std::string>{"barge"});
  const std::vector<std::string> dofs = f.strings("radiating_dof");
  EXPECT_EQ(dofs[0], "Surge");
  EXPECT_EQ(dofs[5], "Yaw");
  EXPECT_EQ(dofs[6], "mode_07");
  EXPECT_EQ(f.strings("influenced_dof"), dofs);
  EXPECT_DOUBLE_EQ(f.doubles("rho")[0], 1025.0);
  EXPECT_DOUBLE_EQ(f.doubles("g")[0], 9.80665);
  EXPECT_TRUE(std::isinf(f.doubles("water_depth")[0]));
  // Positional dimension order (BEMRosetta).
  EXPECT_EQ(f.dims_of("added_mass"),
            (std::vector<std::string>{"omega", "radiating_dof", "influenced_dof"}));
  for (const char* v : {"excitation_force", "diffraction_force", "Froude_Krylov_force", "RAO"})
    EXPECT_EQ(f.dims_of(v),
              (std::vector<std::string>{"complex", "omega", "wave_direction", "influenced_dof"}))
        << v;
  EXPECT_EQ(f.dims_of("hydrostatic_stiffness"),
            (std::vector<std::string>{"influenced_dof", "radiating_dof"}));
  EXPECT_EQ(f.dims_of("period"), std::vector<std::string>{"omega"});

  // omega ascending, periods along it, headings in rad.
  const std::vector<double> w = f.doubles("omega"), t = f.doubles("period");
  const std::vector<double> order_t = {12.0, 8.0, 5.0};  // index into db: 0, 2, 1
  const std::size_t src[3] = {0, 2, 1};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(t[k], order_t[k]);
    EXPECT_NEAR(w[k], 2 * kPi / order_t[k], 1e-14);
  }
  const std::vector<double> beta = f.doubles("wave_direction");
  EXPECT_NEAR(beta[1], kPi / 2, 1e-15);
  EXPECT_NEAR(beta[2], kPi, 1e-15);
  const std::vector<double> kw = f.doubles("wavenumber"), lambda = f.doubles("wavelength");
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(kw[k], db.wavenumbers[src[k]]);
    EXPECT_NEAR(lambda[k], 2 * kPi / db.wavenumbers[src[k]], 1e-12);
  }

  // Values: added_mass[k][j][i] = A_ij; forces [part][k][h][i], not conjugated.
  const std::vector<double> a = f.doubles("added_mass"), b = f.doubles("radiation_damping");
  const std::vector<double> ex = f.doubles("excitation_force"),
                            fk = f.doubles("Froude_Krylov_force"),
                            dif = f.doubles("diffraction_force");
  const std::size_t nn = static_cast<std::size_t>(n), nh = 3;
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t j = 0; j < nn; ++j)
      for (std::size_t i = 0; i < nn; ++i) {
        const std::size_t at = (k * nn + j) * nn + i;
        EXPECT_EQ(a[at], db.added_mass[src[k]](static_cast<int>(i), static_cast<int>(j)));
        EXPECT_EQ(b[at], db.damping[src[k]](static_cast<int>(i), static_cast<int>(j)));
      }
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t i = 0; i < nn; ++i) {
        const std::size_t re = ((0 * 3 + k) * nh + h) * nn + i,
                          im = ((1 * 3 + k) * nh + h) * nn + i;
        const cd x = db.excitation_pressure[src[k]](static_cast<int>(i), static_cast<int>(h));
        const cd x_fk =
            db.excitation_froude_krylov[src[k]](static_cast<int>(i), static_cast<int>(h));
        EXPECT_EQ(cd(ex[re], ex[im]), x);
        EXPECT_EQ(cd(fk[re], fk[im]), x_fk);
        EXPECT_LT(std::abs(cd(dif[re] + fk[re], dif[im] + fk[im]) - x), 1e-9 * std::abs(x));
      }
  }
  const std::vector<double> c = f.doubles("hydrostatic_stiffness");
  EXPECT_EQ(c[1 * nn + 2], db.restoring(1, 2));  // [influenced i][radiating j] = C_ij
  EXPECT_EQ(f.doubles("inertia_matrix")[3 * nn + 4], db.mass(3, 4));
}

TEST(NetcdfWriter, RigidOnlyFileHasSixDof) {
  const flexwave::HydroDatabase db = sample(9);
  const flexwave::test::TempDir dir_tmp("netcdf_rigid");
  const std::filesystem::path& dir = dir_tmp.path();
  flexwave::NetcdfOptions o;
  o.rigid_only = true;
  flexwave::write_netcdf(db, dir / "barge_rigid.nc", o);
  const Nc f(dir / "barge_rigid.nc");
  EXPECT_EQ(f.dim("radiating_dof"), 6u);
  EXPECT_EQ(f.dim("influenced_dof"), 6u);
  const std::vector<double> a = f.doubles("added_mass");
  ASSERT_EQ(a.size(), 3u * 36u);
  EXPECT_EQ(a[(0 * 6 + 4) * 6 + 2], db.added_mass[0](2, 4));  // period 12 s is omega's first
  EXPECT_FALSE(std::filesystem::exists(dir / "barge_rigid.nc.tmp"));
}

TEST(NetcdfWriter, UnwritablePathIsAClearError) {
  const flexwave::HydroDatabase db = sample(6);
  const flexwave::test::TempDir dir_tmp("netcdf_bad");
  const std::filesystem::path& dir = dir_tmp.path();
  std::filesystem::create_directories(dir / "taken.nc.tmp" / "x");  // a directory in the way
  const std::string msg =
      flexwave::test::input_error_of([&] { flexwave::write_netcdf(db, dir / "taken.nc"); });
  EXPECT_NE(msg.find("taken.nc"), std::string::npos) << msg;
  EXPECT_NE(msg.find("NetCDF"), std::string::npos) << msg;
}

TEST(NetcdfWriter, NeedsTheWavenumbers) {
  flexwave::HydroDatabase db = sample(6);
  const flexwave::test::TempDir dir_tmp("netcdf_no_k");
  const std::filesystem::path& dir = dir_tmp.path();
  db.wavenumbers.clear();
  EXPECT_NE(flexwave::test::input_error_of([&] {
              flexwave::write_netcdf(db, dir / "a.nc");
            }).find("no wavenumbers"),
            std::string::npos);
  db.wavenumbers = {0.03, 0.17};  // two for three periods
  EXPECT_NE(flexwave::test::input_error_of([&] {
              flexwave::write_netcdf(db, dir / "a.nc");
            }).find("2 wavenumbers for 3 periods"),
            std::string::npos);
}
