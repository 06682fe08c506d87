// Runs one side of a side-by-side benchmark in a forked child, so that the
// child's peak resident memory is its own; shared by the benchmarks.
#ifndef MANIFOLD_RECONSTRUCTION_BENCHMARK_RUN_IN_CHILD_H
#define MANIFOLD_RECONSTRUCTION_BENCHMARK_RUN_IN_CHILD_H

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

// `Measure` is trivially copyable with members `bool ran` and `long peak_kb`.
// Returns a default Measure (ran == false) when the side failed.
template <class Measure>
Measure run_in_child(const std::function<Measure()>& side)
{
  int fd[2];
  if(pipe(fd) != 0) std::exit(1);
  pid_t pid = fork();
  if(pid == 0) {
    close(fd[0]);
    Measure r;
    try {
      r = side();
    } catch(const std::exception& e) {
      std::fprintf(stderr, "  failed: %s\n", e.what());
      _exit(1);
    }
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    r.peak_kb = usage.ru_maxrss;
    r.ran = true;
    if(write(fd[1], &r, sizeof r) != ssize_t(sizeof r)) _exit(1);
    _exit(0);
  }
  close(fd[1]);  // so that read() sees the end if the child dies without writing
  Measure r;
  if(read(fd[0], &r, sizeof r) != ssize_t(sizeof r)) r = Measure();
  waitpid(pid, nullptr, 0);
  close(fd[0]);
  return r;
}

#endif // MANIFOLD_RECONSTRUCTION_BENCHMARK_RUN_IN_CHILD_H
