#pragma once

// Memory of a child process, for the leak checks of the multi-process tests and for bench_services.

#include <sys/types.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace gbc_test {

/// Private resident memory of a process in kB: Private_Clean + Private_Dirty of
/// /proc/<pid>/smaps_rollup, the pages no other process maps (heap, stacks, its own copies of
/// library pages). What a leak grows; unlike VmRSS it leaves out shared libraries and shared
/// memory segments. -1 when unreadable (the process is gone).
inline long long private_memory_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/smaps_rollup");
  if (!in) return -1;
  long long total = 0;
  bool seen = false;
  std::string line;
  while (std::getline(in, line)) {
    for (const char* field : {"Private_Clean:", "Private_Dirty:"}) {
      const std::string f = field;
      if (line.rfind(f, 0) == 0) {
        total += std::atoll(line.c_str() + f.size());
        seen = true;
      }
    }
  }
  return seen ? total : -1;
}

}  // namespace gbc_test
