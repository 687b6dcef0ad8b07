#include "io/TransferWriter.hpp"

#include <cstdio>

#include "io/JsonWriter.hpp"
#include "io/TableWriter.hpp"
#include "io/VtuWriter.hpp"

namespace flexwave {
namespace {

// The field name of column fld of the generalized forces: radiation_<mode>, diffraction_<heading>.
std::string field_name(const TransferComparisonRecord& r, int fld) {
  char field[48];
  if (fld < r.modes)
    std::snprintf(field, sizeof field, "radiation_%02d", fld + 1);
  else
    std::snprintf(field, sizeof field, "diffraction_%g",
                  r.headings_deg[static_cast<std::size_t>(fld - r.modes)]);
  return field;
}

}  // namespace

nlohmann::json transfer_seconds_json(const TransferSummary& s) {
  nlohmann::json j = {{"modes", s.seconds_modes}};
  if (s.pressure) j["pressure_setup"] = s.pressure->seconds;
  return j;
}

nlohmann::json transfer_summary_json(const TransferSummary& s) {
  nlohmann::json j = {
      {"structural_source_nodes", s.structural_source_nodes},
      {"wetted_structural_elements", s.wetted_structural_elements},
      {"fluid_panels", s.fluid_panels},
      {"mode_smoothing_element_size_m", s.mode_smoothing_element_size},
      {"rigid_mode_normal_error_of_the_transfer", json_array(s.rigid_mode_normal_error)},
      {"rigid_modes_on_the_panels", s.rigid_modes_transferred ? "transferred" : "exact"},
      {"max_fluid_point_distance_m", s.max_fluid_point_distance},
      {"seconds", transfer_seconds_json(s)}};
  if (s.pressure) {
    j["pressure_smoothing_element_size_m"] = s.pressure->smoothing_element_size;
    j["pressure_method"] = s.pressure->method;
    j["lambda"] = s.pressure->lambda;
  }
  return j;
}

void write_fluid_modes_vtu(const std::filesystem::path& path, const SurfaceMesh& fluid,
                           const Eigen::MatrixXd& node_modes, const Eigen::MatrixXd& mode_normals) {
  const int nn = fluid.node_count();
  std::vector<VtuField> points, cells;
  for (int j = 0; j < mode_normals.cols(); ++j) {
    char name[32];
    std::snprintf(name, sizeof name, "mode_%02d", j + 1);
    Eigen::MatrixXd u(nn, 3);
    for (int q = 0; q < nn; ++q) u.row(q) = node_modes.block<3, 1>(3 * q, j).transpose();
    points.push_back({name, u});
    cells.push_back({std::string(name) + "_normal", mode_normals.col(j)});
  }
  write_vtu(path, fluid, points, cells);
}

void write_transfer_forces(const std::filesystem::path& path, const TransferComparisonRecord& r) {
  CsvTable table({"method", "field", "period_s", "heading_deg", "mode", "fluid_re", "fluid_im",
                  "structure_re", "structure_im"});
  for (std::size_t t = 0; t < r.periods.size(); ++t)
    for (const TransferMethodRecord& m : r.methods) {
      if (!m.set_up || t >= m.fluid_forces.size() || m.fluid_forces[t].size() == 0) continue;
      const Eigen::MatrixXcd &fluid = m.fluid_forces[t], &structure = m.structure_forces[t];
      for (int fld = 0; fld < fluid.cols(); ++fld) {
        const CsvTable::Cell heading =
            fld < r.modes ? CsvTable::Cell(std::string())
                          : CsvTable::Cell(r.headings_deg[static_cast<std::size_t>(fld - r.modes)]);
        for (int i = 0; i < fluid.rows(); ++i) {
          const std::complex<double> a = fluid(i, fld), b = structure(i, fld);
          table.add_row({m.name, field_name(r, fld), r.periods[t], heading,
                         static_cast<long long>(i + 1), a.real(), a.imag(), b.real(), b.imag()});
        }
      }
    }
  table.write(path);
}

nlohmann::json transfer_comparison_json(const TransferComparisonRecord& r) {
  nlohmann::json s;
  s["case"] = r.case_name;
  s["command"] = "transfer";
  s["panels"] = r.panels;
  s["modes"] = r.modes;
  s["periods"] = static_cast<int>(r.periods.size());
  s["failed_periods"] = nlohmann::json::array();
  for (const FailedPeriodRecord& f : r.failed_periods)
    s["failed_periods"].push_back({{"period_s", f.period}, {"message", f.message}});
  s["definition"] =
      "worst_generalized_force_difference: max over periods and fields of max_i |F_structure,i - "
      "F_fluid,i| / max_i |F_fluid,i|";
  for (const TransferMethodRecord& m : r.methods)
    s["methods"][m.name] =
        m.set_up
            ? nlohmann::json{{"setup", m.setup}, {"worst_generalized_force_difference", m.worst}}
            : nlohmann::json{{"failed", m.failure}};
  s["transfer"] = transfer_summary_json(r.transfer);
  s["timing_s"] = r.seconds;
  return s;
}

}  // namespace flexwave
