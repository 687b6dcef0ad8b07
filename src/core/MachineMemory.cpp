#include "core/MachineMemory.hpp"

#include <unistd.h>

#include <fstream>
#include <string>

namespace flexwave {

MachineMemory machine_memory() {
  MachineMemory m;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page_size > 0) m.physical_bytes = static_cast<double>(pages) * page_size;
  std::ifstream meminfo("/proc/meminfo");
  std::string name;
  double kib = 0;
  std::string unit;
  while (meminfo >> name >> kib >> unit)
    if (name == "MemAvailable:") {
      m.available_bytes = kib * 1024.0;
      break;
    }
  return m;
}

}  // namespace flexwave
