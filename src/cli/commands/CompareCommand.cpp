#include "cli/commands/CompareCommand.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/ReferenceReader.hpp"
#include "io/TableWriter.hpp"
#include "pipeline/HydroExport.hpp"
#include "render/Plot.hpp"

namespace flexwave {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// One of our curves: a quantity at one item, heading and path, against the period.
struct Series {
  std::vector<double> period;
  std::vector<cd> value;  // our CSV units; real for added mass and damping
};
struct Key {
  std::string quantity, item, heading, path;
  auto operator<=>(const Key&) const = default;
};

std::string heading_key(double h) {
  if (std::isnan(h)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%g", h);
  return b;
}

cd from_polar_lead(double abs, double phase_deg) {  // value(t) = abs cos(omega t + phase)
  return std::polar(abs, -phase_deg * kPi / 180.0);
}

bool is_rotation(const std::string& item) { return item == "4" || item == "5" || item == "6"; }

std::string unit_of(const std::string& q, const std::string& item) {
  if (q == "added_mass" || q == "damping") {
    const std::size_t d = item.find('-');
    const int i = std::stoi(item.substr(0, d)), j = std::stoi(item.substr(d + 1));
    if (i > 6 || j > 6) return "SI (generalized)";
    const int r = (i >= 4) + (j >= 4);
    if (q == "added_mass") return r == 0 ? "kg" : r == 1 ? "kg m" : "kg m^2";
    return r == 0 ? "N s/m" : r == 1 ? "N s" : "N m s";
  }
  if (q == "excitation") return is_rotation(item) ? "N m/m" : "N/m";
  if (q == "rao") return is_rotation(item) ? "deg/m" : "m/m";
  if (q == "displacement") return "m/m";
  return "Pa/m";
}

void add(std::map<Key, Series>& s, Key k, double period, cd v) {
  Series& x = s[std::move(k)];
  x.period.push_back(period);
  x.value.push_back(v);
}

// Our tables of out/<case>/hydro/ (path "fluid") or out/<case>/response/ (paths fluid and
// structure).
std::map<Key, Series> read_ours(const std::filesystem::path& dir, bool response) {
  std::map<Key, Series> s;
  const auto path_of = [&](const CsvRows& t, std::size_t r) {
    return response ? t.rows[r][static_cast<std::size_t>(t.require("path"))] : std::string("fluid");
  };
  {
    const CsvRows t = read_csv_rows(dir / "coefficients.csv");
    const int cp = t.require("period_s"), ci = t.require("i"), cj = t.require("j"),
              ca = t.require("added_mass"), cb = t.require("damping");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const std::string item =
          t.rows[r][static_cast<std::size_t>(ci)] + "-" + t.rows[r][static_cast<std::size_t>(cj)];
      const double per = t.number(r, cp);
      add(s, {"added_mass", item, "", path_of(t, r)}, per, t.number(r, ca));
      add(s, {"damping", item, "", path_of(t, r)}, per, t.number(r, cb));
    }
  }
  {
    const CsvRows t = read_csv_rows(dir / "excitation.csv");
    const int cp = t.require("period_s"), ch = t.require("heading_deg"), cm = t.require("mode"),
              cre = t.require("re"), cim = t.require("im"), cmeth = t.column("method");
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (cmeth >= 0 && t.rows[r][static_cast<std::size_t>(cmeth)] != "pressure") continue;
      add(s,
          {"excitation", t.rows[r][static_cast<std::size_t>(cm)], heading_key(t.number(r, ch)),
           path_of(t, r)},
          t.number(r, cp), cd(t.number(r, cre), t.number(r, cim)));
    }
  }
  const auto polar_table = [&](const char* file, const char* quantity, bool point) {
    if (!std::filesystem::exists(dir / file)) return;
    const CsvRows t = read_csv_rows(dir / file);
    const int cp = t.require("period_s"), ch = t.require("heading_deg"), ca = t.require("abs"),
              cph = t.require("phase_deg");
    const int cm = point ? t.require("point") : t.require("mode");
    const int cc = point ? t.require("component") : -1;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      std::string item = t.rows[r][static_cast<std::size_t>(cm)];
      if (point) item += ":" + t.rows[r][static_cast<std::size_t>(cc)];
      add(s, {quantity, item, heading_key(t.number(r, ch)), path_of(t, r)}, t.number(r, cp),
          from_polar_lead(t.number(r, ca), t.number(r, cph)));
    }
  };
  if (response) {
    polar_table("normal_coordinates.csv", "rao", false);
    polar_table("displacements.csv", "displacement", true);
    polar_table("stresses.csv", "stress", true);
  } else {
    polar_table("rao.csv", "rao", false);
  }
  // Sort each series by omega (ascending) for the interpolation.
  for (auto& [k, x] : s) {
    std::vector<std::size_t> o(x.period.size());
    for (std::size_t i = 0; i < o.size(); ++i) o[i] = i;
    std::sort(o.begin(), o.end(), [&](auto a, auto b) { return x.period[a] > x.period[b]; });
    Series y;
    for (std::size_t i : o) {
      y.period.push_back(x.period[i]);
      y.value.push_back(x.value[i]);
    }
    x = std::move(y);
  }
  return s;
}

// Cubic Lagrange interpolation in omega through the (up to) four nearest periods; nullopt
// outside the range of the series (1e-9 relative slack).
std::optional<cd> interpolate(const Series& s, double period) {
  const std::size_t n = s.period.size();
  if (n == 0) return std::nullopt;
  const double lo = s.period.back(), hi = s.period.front();
  if (period < lo * (1 - 1e-9) || period > hi * (1 + 1e-9)) return std::nullopt;
  const double w = 2 * kPi / period;
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) {
    return std::abs(2 * kPi / s.period[a] - w) < std::abs(2 * kPi / s.period[b] - w);
  });
  idx.resize(std::min<std::size_t>(4, n));
  cd v = 0.0;
  for (std::size_t a : idx) {
    double l = 1.0;
    const double wa = 2 * kPi / s.period[a];
    for (std::size_t b : idx)
      if (b != a) l *= (w - 2 * kPi / s.period[b]) / (wa - 2 * kPi / s.period[b]);
    v += l * s.value[a];
  }
  return v;
}

struct Group {
  int points = 0;
  double max_abs = 0, sum_abs = 0, max_rel = 0, sum_rel = 0, worst_period = 0;
  int rel_points = 0;
  std::vector<double> ref_t, ref_y;  // for the plot (magnitude or signed value)
};

bool is_real(const std::string& quantity) {
  return quantity == "added_mass" || quantity == "damping";
}

// True to compare the response results (`flexwave run`), false for the hydro ones; throws
// InputError naming the command that makes the results asked for when they are missing.
bool compare_response(const CaseSpec& c, const CompareRequest& req,
                      const std::filesystem::path& dir) {
  const bool have_response = std::filesystem::exists(dir / "response" / "coefficients.csv");
  const bool have_hydro = std::filesystem::exists(dir / "hydro" / "coefficients.csv");
  const bool response = req.results == "response" || (req.results == "auto" && have_response);
  const std::string case_dir = c.file.parent_path().string();
  if (req.results == "auto" && !have_response && !have_hydro)
    throw InputError(dir.string(), "holds no results of case '" + c.name + "'",
                     "run `flexwave hydro " + case_dir +
                         "` (rigid body) or "
                         "`flexwave run " +
                         case_dir + "` first, with the same --out if you gave one");
  if (response && !have_response)
    throw InputError((dir / "response").string(), "holds no response results",
                     "run `flexwave run " + case_dir + "` first");
  if (!response && !have_hydro)
    throw InputError((dir / "hydro").string(), "holds no hydro results",
                     "run `flexwave hydro " + case_dir + "` first");
  return response;
}

// The reference: a CSV (docs/REFERENCE_FORMAT.md) or WAMIT files, whose rigid modes are about
// XBODY (our own files: the CG) and are moved to the origin, where ours are.
ReferenceSet read_reference(const CaseSpec& c, const CompareRequest& req, const Log& log) {
  std::string ext = req.reference.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == ".csv") return read_reference_csv(req.reference);
  WamitReadOptions wo;
  wo.water_density = c.water_density;
  wo.gravity = c.gravity;
  HydroDatabase db = read_wamit(req.reference, wo);
  if (db.reference_point.norm() > 0.0) {
    log.info("compare", "WAMIT reference about XBODY (" + std::to_string(db.reference_point.x()) +
                            ", " + std::to_string(db.reference_point.y()) + ", " +
                            std::to_string(db.reference_point.z()) +
                            ") m: rigid modes moved to the origin");
    move_reference_point(db, Eigen::Vector3d::Zero());
  }
  return reference_from_database(db, req.reference.filename().string());
}

// What is compared: our series, read from `src`, on their paths ("fluid" first, then
// "structure" for response results), and the reference.
struct CompareInputs {
  bool response = false;
  std::filesystem::path src;
  std::map<Key, Series> ours;
  std::vector<std::string> paths;
  ReferenceSet ref;
};

// The differences per group and per value, and the reference values left out.
struct Comparison {
  std::map<Key, Group> groups;
  CsvTable values{{"quantity", "mode", "heading_deg", "path", "period_s", "reference_abs",
                   "reference_phase_deg", "ours_abs", "ours_phase_deg", "abs_difference",
                   "relative_difference", "unit"}};
  int outside = 0, unmatched = 0;
};

// |ours - reference| and |reference|: of the real values for added mass and damping, of the
// complex values when the reference has a phase, of the magnitudes otherwise.
std::pair<double, double> difference(const ReferenceValue& v, cd o) {
  if (is_real(v.quantity)) return {std::abs(o.real() - v.abs), std::abs(v.abs)};
  if (!std::isnan(v.phase_deg)) return {std::abs(o - from_polar_lead(v.abs, v.phase_deg)), v.abs};
  return {std::abs(std::abs(o) - v.abs), v.abs};
}

// Adds a difference to its group; returns it relative to the reference (NaN for a zero one).
double add_difference(Group& g, double diff, double ref_mag, double period) {
  ++g.points;
  g.max_abs = std::max(g.max_abs, diff);
  g.sum_abs += diff;
  double relative = std::numeric_limits<double>::quiet_NaN();
  if (ref_mag > 0) {
    relative = diff / ref_mag;
    if (relative > g.max_rel) {
      g.max_rel = relative;
      g.worst_period = period;
    }
    g.sum_rel += relative;
    ++g.rel_points;
  }
  return relative;
}

// Every reference value against our series of the same quantity, item and heading on each path,
// interpolated to its period.
Comparison compare_values(const CompareInputs& in) {
  Comparison cmp;
  for (const ReferenceValue& v : in.ref.values) {
    const bool real = is_real(v.quantity);
    bool matched = false;
    for (const std::string& p : in.paths) {
      const Key k{v.quantity, v.item, heading_key(v.heading_deg), p};
      const auto it = in.ours.find(k);
      if (it == in.ours.end()) continue;
      matched = true;
      const std::optional<cd> o = interpolate(it->second, v.period);
      if (!o) {
        if (p == in.paths.front()) ++cmp.outside;
        continue;
      }
      const auto [diff, ref_mag] = difference(v, *o);
      Group& g = cmp.groups[k];
      const double relative = add_difference(g, diff, ref_mag, v.period);
      if (p == in.paths.front()) {
        g.ref_t.push_back(v.period);
        g.ref_y.push_back(v.abs);
      }
      cmp.values.add_row({v.quantity, v.item, k.heading, p, v.period, v.abs,
                          std::isnan(v.phase_deg) ? std::string() : CsvTable::Cell(v.phase_deg),
                          real ? o->real() : std::abs(*o),
                          real ? std::string() : CsvTable::Cell(-std::arg(*o) * 180.0 / kPi), diff,
                          std::isnan(relative) ? std::string() : CsvTable::Cell(relative),
                          unit_of(v.quantity, v.item)});
    }
    if (!matched) ++cmp.unmatched;
  }
  return cmp;
}

void write_differences(const std::map<Key, Group>& groups, const std::filesystem::path& path) {
  CsvTable table({"quantity", "mode", "heading_deg", "path", "points", "max_abs_difference",
                  "mean_abs_difference", "max_relative", "mean_relative", "worst_period_s",
                  "unit"});
  for (const auto& [k, g] : groups)
    table.add_row({k.quantity, k.item, k.heading, k.path, static_cast<long long>(g.points),
                   g.max_abs, g.sum_abs / g.points, g.max_rel,
                   g.rel_points ? g.sum_rel / g.rel_points : 0.0, g.worst_period,
                   unit_of(k.quantity, k.item)});
  table.write(path);
}

// Our curves of group k on each path (the fluid path solid, the structural dashed) and the
// reference as markers, ascending in period.
PlotAxes overlay_axes(const CompareInputs& in, const Key& k, const Group& g) {
  const bool real = is_real(k.quantity);
  PlotAxes ax;
  ax.x_label = "wave period T (s)";
  ax.y_label = (real ? k.quantity + " " + k.item : "|" + k.quantity + " " + k.item + "|") + " (" +
               unit_of(k.quantity, k.item) + ")";
  for (std::size_t p = 0; p < in.paths.size(); ++p) {
    const auto it = in.ours.find({k.quantity, k.item, k.heading, in.paths[p]});
    if (it == in.ours.end()) continue;
    PlotSeries s;
    s.label = "flexwave, " + in.paths[p] + " path";
    s.style = p == 0 ? LineStyle::solid : LineStyle::dashed;
    s.color = static_cast<int>(p);
    for (std::size_t i = it->second.period.size(); i-- > 0;) {
      s.x.push_back(it->second.period[i]);
      s.y.push_back(real ? it->second.value[i].real() : std::abs(it->second.value[i]));
    }
    ax.series.push_back(std::move(s));
  }
  PlotSeries r;
  r.label = "reference (" + in.ref.source + ")";
  r.markers = true;
  r.style = LineStyle::dotted;
  r.color = 2;
  std::vector<std::size_t> o(g.ref_t.size());
  for (std::size_t i = 0; i < o.size(); ++i) o[i] = i;
  std::sort(o.begin(), o.end(), [&](auto a, auto b) { return g.ref_t[a] < g.ref_t[b]; });
  for (std::size_t i : o) {
    r.x.push_back(g.ref_t[i]);
    r.y.push_back(g.ref_y[i]);
  }
  ax.series.push_back(std::move(r));
  return ax;
}

// Overlay plots (PNG and SVG) of the fluid-path groups, at most max_plots; returns how many.
int write_overlay_plots(const CaseSpec& c, const CompareInputs& in, const Comparison& cmp,
                        int max_plots, const std::filesystem::path& out) {
  int plots = 0;
  for (const auto& [k, g] : cmp.groups) {
    if (k.path != in.paths.front() || plots >= max_plots || g.ref_t.empty()) continue;
    const PlotAxes ax = overlay_axes(in, k, g);
    PlotOptions po;
    po.title = c.name + ": " + k.quantity + " " + k.item +
               (k.heading.empty() ? "" : ", heading " + k.heading + " deg") + " against " +
               in.ref.source;
    char cap[160];
    std::snprintf(cap, sizeof cap, "max difference %.3g %% of the reference (%d points)",
                  100 * g.max_rel, g.points);
    po.caption = cap;
    std::string name = k.quantity + "_" + k.item + (k.heading.empty() ? "" : "_h" + k.heading);
    for (char& ch : name)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
    const std::filesystem::path base = out / "plots" / name;
    write_plot_png({ax}, po, base.string() + ".png");
    write_plot_svg({ax}, po, base.string() + ".svg");
    ++plots;
  }
  return plots;
}

void print_summary(const CaseSpec& c, const CompareInputs& in, const Comparison& cmp, int plots,
                   const std::filesystem::path& table) {
  std::printf("\n== flexwave compare: %s against %s (%s results)\n", c.name.c_str(),
              in.ref.source.c_str(), in.response ? "response" : "hydro");
  for (const auto& [k, g] : cmp.groups)
    std::printf("   %-12s %-6s %-8s %-9s %3d points: max %.4g %%, mean %.4g %% (max |d| %.4g %s)\n",
                k.quantity.c_str(), k.item.c_str(),
                k.heading.empty() ? "" : (k.heading + " deg").c_str(), k.path.c_str(), g.points,
                100 * g.max_rel, g.rel_points ? 100 * g.sum_rel / g.rel_points : 0.0, g.max_abs,
                unit_of(k.quantity, k.item).c_str());
  if (cmp.outside > 0)
    std::printf("   %d reference values outside our periods (skipped)\n", cmp.outside);
  if (cmp.unmatched > 0)
    std::printf("   %d reference values with no matching result (skipped)\n", cmp.unmatched);
  std::printf("   %d plots; table %s\n", plots, table.string().c_str());
}

}  // namespace

void CompareRequest::validate() const {
  if (reference.empty())
    throw InputError("flexwave compare", "--reference PATH is required",
                     "give a reference CSV (docs/REFERENCE_FORMAT.md) or a WAMIT .1/.3/.4 file");
  if (results != "auto" && results != "hydro" && results != "response")
    throw InputError("flexwave compare --results", "'" + results + "' is not a choice",
                     "use auto, hydro or response");
  if (max_plots < 0) throw InputError("flexwave compare --max-plots", "must not be negative");
}

int run_compare(const CaseSpec& c, const CompareRequest& req, const RunOptions& opt) {
  req.validate();
  Log log(opt.quiet);
  const std::filesystem::path dir = output_directory(c, opt);
  CompareInputs in;
  in.response = compare_response(c, req, dir);
  in.src = dir / (in.response ? "response" : "hydro");
  in.ours = read_ours(in.src, in.response);
  in.ref = read_reference(c, req, log);
  log.info("compare", std::to_string(in.ref.values.size()) + " reference values from " +
                          req.reference.string() + " against " + in.src.string());
  in.paths = in.response ? std::vector<std::string>{"fluid", "structure"}
                         : std::vector<std::string>{"fluid"};

  const Comparison cmp = compare_values(in);
  if (cmp.groups.empty())
    throw InputError(req.reference.string(),
                     "none of its values matches our results (" + std::to_string(cmp.unmatched) +
                         " without a matching quantity, mode and heading, " +
                         std::to_string(cmp.outside) + " outside our periods)",
                     "check the modes, headings and periods against " + in.src.string());
  const std::filesystem::path out = dir / "compare";
  write_differences(cmp.groups, out / "differences.csv");
  cmp.values.write(out / "values.csv");
  const int plots = write_overlay_plots(c, in, cmp, req.max_plots, out);
  print_summary(c, in, cmp, plots, out / "differences.csv");
  return 0;
}

}  // namespace flexwave
