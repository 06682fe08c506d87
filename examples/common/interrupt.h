// Ctrl-C (SIGINT) and SIGTERM cancel a tool's computation through the
// library's progress callback, so that the tool stops cleanly and writes
// nothing; a second signal ends the process at once.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_INTERRUPT_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_INTERRUPT_H

#include <CGAL/Simplicial_complex_d/Progress.h>

#include <csignal>

namespace manifold_tools {

inline volatile std::sig_atomic_t& interrupt_flag()
{
  static volatile std::sig_atomic_t flag = 0;
  return flag;
}

extern "C" inline void manifold_tools_on_interrupt(int signal)
{
  interrupt_flag() = 1;
  std::signal(signal, SIG_DFL);
}

inline void catch_interrupts()
{
  std::signal(SIGINT, manifold_tools_on_interrupt);
  std::signal(SIGTERM, manifold_tools_on_interrupt);
}

inline bool interrupted() { return interrupt_flag() != 0; }

// Before the outputs are written: a signal that came after the last
// callback still cancels.
inline void throw_if_interrupted(const char* phase)
{
  if(interrupted()) throw CGAL::Simplicial_complex_d::Cancelled(phase);
}

// The exit code of a process ended by SIGINT, as shells report it.
constexpr int interrupted_exit_code = 130;

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_INTERRUPT_H
