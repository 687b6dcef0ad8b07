// Helpers shared by the benchmark programs of bench/: the process's peak resident memory and the
// median of repeated timings.
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <vector>

namespace flexwave::bench {

// Peak resident set size of this process so far, MB (getrusage's ru_maxrss is in kB on Linux).
inline double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// The median (the mean of the middle two for an even count); 0 for none.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

}  // namespace flexwave::bench
