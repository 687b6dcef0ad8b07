// The one place that decides where and in what order the frequencies of a run are computed
// (issue 6, item 7). The work of one frequency is an independent task: it reads the frequency and
// shared read-only models (meshes, modes, transfers) and writes only its own result slot, so that
// distributing the tasks over processes or machines changes this scheduler and nothing else.
// Today: one task after another in this process, each parallel inside (OpenMP assembly, threaded
// LU). A task that throws is reported and the others still run.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/Log.hpp"

namespace flexwave {

struct FrequencyTask {
  int index = 0;      // into the case's periods
  double period = 0;  // s
  double omega = 0;   // rad/s
};

struct FrequencyFailure {
  int index = 0;
  double period = 0;  // s
  std::string message;
};

// Runs work(task) for every task with progress lines "stage: i of n, elapsed, remaining". An
// exception (flexwave's errors or any std::exception) in one task is logged as a warning naming
// the period and returned; the others complete.
std::vector<FrequencyFailure> run_frequency_tasks(
    const std::vector<FrequencyTask>& tasks, const std::function<void(const FrequencyTask&)>& work,
    Log& log, const std::string& stage);

// One task per period (s), omega = 2 pi / T.
std::vector<FrequencyTask> tasks_for_periods(const std::vector<double>& periods);

}  // namespace flexwave
