#pragma once
// CPU time of this process, for the bench programs: the machine is shared,
// so wall time would measure the neighbours' builds as well.
#include <time.h>

namespace bagnold::bench {

inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace bagnold::bench
