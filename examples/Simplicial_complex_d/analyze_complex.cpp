// Command-line tool: reads a complex (OFF or PLY mesh, or the plain dD complex
// format) and reports its f-vector, Euler characteristic, Z/2 Betti numbers
// and manifold checks, on stdout and optionally as JSON. Exit 0 on success,
// 2 with one line `analyze_complex: error: ...` on stderr otherwise.
#include <CGAL/Simplicial_complex_d/IO/read_point_file.h>
#include <CGAL/Simplicial_complex_d/Manifold_report.h>

#include "../common/manifold_report_json.h"

#include <boost/program_options.hpp>

#include <iostream>

namespace SC = CGAL::Simplicial_complex_d;
namespace po = boost::program_options;

int main(int argc, char** argv)
{
  const char* tool = "analyze_complex";
  std::string input, report_path;
  int k = -1;
  bool quiet = false;
  po::options_description options("Usage: analyze_complex --input FILE [options]");
  options.add_options()("help,h", "show this help")
    ("input,i", po::value(&input), "complex file: .off, .ply or .sc (points then maximal simplices)")
    ("intrinsic-dimension,k", po::value(&k), "dimension the manifold should have (default: the complex's)")
    ("report,r", po::value(&report_path), "write the report as JSON to this file")
    ("quiet,q", po::bool_switch(&quiet), "print nothing but errors");
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    po::notify(vm);
    if(vm.count("help")) { std::cout << options; return 0; }
    if(input.empty()) throw po::error("the option '--input' is required");
    if(vm.count("intrinsic-dimension") && k < 0) throw po::error("--intrinsic-dimension must be at least 0");
  } catch(const po::error& e) {
    std::cerr << tool << ": error: " << e.what() << " (see --help)\n";
    return 2;
  }

  try {
    SC::IO::Point_file_content content = SC::IO::read_point_file(input);
    for(const std::string& w : content.warnings) std::cerr << tool << ": warning: " << input << ": " << w << '\n';
    if(content.faces.empty())
      throw std::runtime_error(input + ": the file holds points but no faces or simplices: nothing to analyze");
    SC::Abstract_simplicial_complex complex = SC::IO::complex_of_faces(content);
    SC::Manifold_report report = SC::manifold_report(complex, k < 0 ? complex.dimension() : k);
    if(!quiet) {
      std::cout << input << ": " << content.points.size() << " points in R^" << content.points.dimension() << ", "
                << content.format << " format\n";
      manifold_tools::print_report(std::cout, report);
    }
    if(!report_path.empty()) {
      nlohmann::json j = manifold_tools::report_to_json(report);
      j["input"] = input;
      j["ambient_dimension"] = content.points.dimension();
      j["points"] = content.points.size();
      manifold_tools::write_json_report(report_path, j);
    }
  } catch(const std::exception& e) {
    std::cerr << tool << ": error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
