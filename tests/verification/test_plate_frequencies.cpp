// Natural frequencies of square plates against published values (tests/reference_data):
//  - NAFEMS FV12 free-free thin square plate (10 m x 10 m x 0.05 m, E = 200 GPa, nu = 0.3,
//    rho = 8000 kg/m^3), plate_free_square_nafems_fv12.csv;
//  - the simply supported square plate of the same material, plate_ss_square_nafems.csv.
// Meshes of n x n quadrilaterals (each four triangles about its centre), n = 8, 16, 32; the finest
// must be within 1 % for the lowest six elastic modes; the observed rate is printed and checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/generators/PlateGenerator.hpp"
#include "solver/structure/ModalAnalysis.hpp"
#include "support/TestSupport.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
const flexwave::ShellSection kSteel{0.05, 200e9, 0.3, 8000.0};

std::vector<double> plate_frequencies(int n, bool simply_supported, int count,
                                      bool triangles = false) {
  flexwave::SurfaceMesh mesh = flexwave::generate_plate(10.0, 10.0, n, n, triangles);
  const flexwave::ShellModel model = flexwave::assemble_shell_model(mesh, {kSteel});
  flexwave::ModalOptions o;
  o.flexible_modes = count;
  if (simply_supported) {
    // As the reference states: in-plane translations and drilling held at every node, w = 0 on
    // the edges, the rotation about the edge normal held on each edge.
    o.rigid_modes = 0;
    for (int i = 0; i < model.fe_nodes.rows(); ++i) {
      const double x = model.fe_nodes(i, 0), y = model.fe_nodes(i, 1);
      o.fixed_dofs.insert(o.fixed_dofs.end(), {6 * i + 0, 6 * i + 1, 6 * i + 5});
      const bool ex = std::abs(x) < 1e-9 || std::abs(x - 10.0) < 1e-9;
      const bool ey = std::abs(y) < 1e-9 || std::abs(y - 10.0) < 1e-9;
      if (ex || ey) o.fixed_dofs.push_back(6 * i + 2);
      if (ex) o.fixed_dofs.push_back(6 * i + 3);  // theta_x = w,y = 0 along x = const edges
      if (ey) o.fixed_dofs.push_back(6 * i + 4);  // theta_y = -w,x = 0 along y = const edges
    }
  }
  const flexwave::ModalResult r = flexwave::run_modal_analysis(model, o);
  std::vector<double> f;
  for (int j = o.rigid_modes; j < r.omega.size(); ++j) f.push_back(r.omega(j) / (2 * kPi));
  return f;
}

std::vector<double> column(const flexwave::test::CsvData& d, const std::string& name) {
  const int c = d.column(name);
  std::vector<double> v;
  for (const auto& row : d.rows)
    v.push_back(row[static_cast<std::size_t>(c)].empty()
                    ? NAN
                    : std::stod(row[static_cast<std::size_t>(c)]));
  return v;
}

}  // namespace

TEST(PlateFrequencies, NafemsFreeSquarePlateFV12) {
  const auto ref = flexwave::test::read_reference_csv(flexwave::test::reference_data_dir() /
                                                      "plate_free_square_nafems_fv12.csv");
  const std::vector<double> a = column(ref, "f_setA_Hz"), b = column(ref, "f_setB_Hz");
  const int sizes[3] = {8, 16, 32};
  std::vector<std::vector<double>> f;
  for (int n : sizes) f.push_back(plate_frequencies(n, false, 6));
  std::printf(
      "FV12 free plate (Hz)     n=8       n=16      n=32    set A   set B   err A(32)  err B(32)  "
      "rate\n");
  for (int m = 0; m < 6; ++m) {
    const double ea = flexwave::test::relative_error(f[2][static_cast<std::size_t>(m)],
                                                     a[static_cast<std::size_t>(m)]);
    const double eb = flexwave::test::relative_error(f[2][static_cast<std::size_t>(m)],
                                                     b[static_cast<std::size_t>(m)]);
    // Observed rate from three meshes (Richardson): log2(|f8 - f16| / |f16 - f32|).
    const double rate =
        std::log2(std::abs(f[0][static_cast<std::size_t>(m)] - f[1][static_cast<std::size_t>(m)]) /
                  std::abs(f[1][static_cast<std::size_t>(m)] - f[2][static_cast<std::size_t>(m)]));
    std::printf(
        "  elastic mode %d      %8.4f  %8.4f  %8.4f  %6.3f  %6.3f  %8.3f %%  %8.3f %%  %5.2f\n",
        m + 1, f[0][static_cast<std::size_t>(m)], f[1][static_cast<std::size_t>(m)],
        f[2][static_cast<std::size_t>(m)], a[static_cast<std::size_t>(m)],
        b[static_cast<std::size_t>(m)], 100 * ea, 100 * eb, rate);
    // Sets A and B agree for the first three modes and differ by 1-2 % above: within 1 % of A for
    // modes 1-3, within 1 % of one of the published sets above.
    if (m < 3) {
      EXPECT_LT(ea, 0.01) << "mode " << m + 1;
      const double e8 = flexwave::test::relative_error(f[0][static_cast<std::size_t>(m)],
                                                       a[static_cast<std::size_t>(m)]);
      EXPECT_LT(ea, e8) << "mode " << m + 1 << ": the error must fall with refinement";
    } else {
      EXPECT_LT(std::min(ea, eb), 0.01) << "mode " << m + 1;
    }
    // The sequence converges: successive changes shrink (rate > 0). The free-edge twisting mode 1
    // converges at about first order (the shear-relaxed MIN3 behaves like a plate of thickness ~h
    // in the free-edge boundary layer), the others at about second order (docs/VERIFICATION.md).
    EXPECT_GT(rate, m == 0 ? 0.3 : 1.5) << "mode " << m + 1;
  }
}

TEST(PlateFrequencies, SimplySupportedSquarePlate) {
  const auto ref = flexwave::test::read_reference_csv(flexwave::test::reference_data_dir() /
                                                      "plate_ss_square_nafems.csv");
  const std::vector<double> fr = column(ref, "f_ref_Hz");
  const int sizes[3] = {8, 16, 32};
  std::vector<std::vector<double>> f;
  for (int n : sizes) f.push_back(plate_frequencies(n, true, 6));
  std::printf(
      "SS plate (Hz)            n=8       n=16      n=32    ref     err(8)    err(16)   err(32)  "
      "rate\n");
  for (int m = 0; m < 6; ++m) {
    double e[3];
    for (int k = 0; k < 3; ++k)
      e[k] = flexwave::test::relative_error(
          f[static_cast<std::size_t>(k)][static_cast<std::size_t>(m)],
          fr[static_cast<std::size_t>(m)]);
    const double rate = flexwave::test::observed_rate(10.0 / 8, e[0], 10.0 / 32, e[2]);
    std::printf(
        "  mode %d              %8.4f  %8.4f  %8.4f  %6.3f  %7.3f %%  %7.3f %%  %7.3f %%  %5.2f\n",
        m + 1, f[0][static_cast<std::size_t>(m)], f[1][static_cast<std::size_t>(m)],
        f[2][static_cast<std::size_t>(m)], fr[static_cast<std::size_t>(m)], 100 * e[0], 100 * e[1],
        100 * e[2], rate);
    EXPECT_LT(e[2], 0.01) << "mode " << m + 1;
    EXPECT_LT(e[2], e[0]) << "mode " << m + 1 << ": the error must fall with refinement";
  }
}
