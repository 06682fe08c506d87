// libFuzzer harness for the point and complex readers: the bytes are a file
// of the format named by FUZZ_EXTENSION (".off", ".ply", ".txt", ".sc", ".xyz"): a
// macro for libFuzzer (one binary a format), else an environment variable
// (one corpus runner for every format, set by CTest).
// A reader may only succeed or throw Read_error; anything else (a crash, a
// sanitizer report, another exception, a hang) is a finding.
#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

static std::string fuzz_extension()
{
#ifdef FUZZ_EXTENSION
  return FUZZ_EXTENSION;
#else
  const char* e = std::getenv("FUZZ_EXTENSION");
  if(e == nullptr || *e != '.') {
    std::fprintf(stderr, "fuzz_readers: set FUZZ_EXTENSION to .off, .ply, .txt, .sc or .xyz\n");
    std::exit(2);
  }
  return e;
#endif
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // The PLY reader reads files only: every format goes through a file, as the tools do.
  static const std::string path = "/tmp/manifold_fuzz_" + std::to_string(getpid()) + fuzz_extension();
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const CGAL::Simplicial_complex_d::IO::Point_file_content content = CGAL::Simplicial_complex_d::IO::read_point_file(path);
    // What a reader returns must be usable: finite coordinates, faces within range.
    for(std::size_t i = 0; i < content.points.size(); ++i)
      for(std::size_t c = 0; c < content.points.dimension(); ++c)
        if(!std::isfinite(content.points.point(i)[c])) __builtin_trap();
    for(const auto& face : content.faces)
      for(auto v : face)
        if(std::size_t(v) >= content.points.size()) __builtin_trap();
    (void)CGAL::Simplicial_complex_d::IO::complex_of_faces(content);
  } catch(const CGAL::Simplicial_complex_d::IO::Read_error& e) {
    // A CGAL assertion turned into a read error would crash a release build.
    if(std::string(e.what()).find("CGAL ERROR") != std::string::npos) __builtin_trap();
  }
  return 0;
}
