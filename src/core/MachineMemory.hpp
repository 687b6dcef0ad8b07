// The memory of the machine this process runs on, for the size estimate made before a solve
// (pipeline/SizeEstimate.hpp).
#pragma once

namespace flexwave {

struct MachineMemory {
  double physical_bytes = 0;   // installed memory (0 when unknown)
  double available_bytes = 0;  // what the system could give now (MemAvailable; 0 when unknown)
};

// Physical memory from sysconf, available memory from /proc/meminfo (Linux); a field the system
// does not report stays 0.
MachineMemory machine_memory();

}  // namespace flexwave
