#include "pipeline/FrequencyScheduler.hpp"

#include <exception>

#include "pipeline/Format.hpp"

namespace flexwave {

std::vector<FrequencyFailure> run_frequency_tasks(
    const std::vector<FrequencyTask>& tasks, const std::function<void(const FrequencyTask&)>& work,
    Log& log, const std::string& stage) {
  std::vector<FrequencyFailure> failures;
  log.begin_loop(stage);
  const int n = static_cast<int>(tasks.size());
  for (int i = 0; i < n; ++i) {
    const FrequencyTask& t = tasks[static_cast<std::size_t>(i)];
    try {
      work(t);
    } catch (const std::exception& e) {
      failures.push_back({t.index, t.period, e.what()});
      log.warning(stage, "period " + detail::fmt("%.6g", t.period) +
                             " s failed and is left out of the results: " + e.what());
    }
    log.progress(stage, i + 1, n);
  }
  return failures;
}

std::vector<FrequencyTask> tasks_for_periods(const std::vector<double>& periods) {
  std::vector<FrequencyTask> tasks;
  const double two_pi = 2.0 * 3.14159265358979323846;
  for (std::size_t k = 0; k < periods.size(); ++k)
    tasks.push_back({static_cast<int>(k), periods[k], two_pi / periods[k]});
  return tasks;
}

}  // namespace flexwave
