// Peak resident memory of this process, for the tools' reports.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_PEAK_MEMORY_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_PEAK_MEMORY_H

#include <cstddef>
#include <sys/resource.h>

namespace manifold_tools {

inline std::size_t peak_memory_bytes()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return std::size_t(usage.ru_maxrss) * 1024;  // Linux reports kilobytes
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_PEAK_MEMORY_H
