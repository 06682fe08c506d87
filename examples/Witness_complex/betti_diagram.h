// The Betti-versus-scale diagram of a multi-scale reconstruction, as CSV and
// as an SVG plot: Betti numbers against 1/epsilon (log scale), one step
// curve a dimension, the plateau shaded (yellow), the runner-up (blue) and
// the coarse steps (grey), as in the demo.
#ifndef MANIFOLD_RECONSTRUCTION_EXAMPLES_BETTI_DIAGRAM_H
#define MANIFOLD_RECONSTRUCTION_EXAMPLES_BETTI_DIAGRAM_H

#include <CGAL/Witness_complex/Multiscale_reconstruction.h>
#include <CGAL/Simplicial_complex_d/IO/internal/write_file.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

namespace manifold_tools {

inline void write_betti_csv(const std::string& path, const CGAL::Witness_complex::Multiscale_result& r)
{
  CGAL::Simplicial_complex_d::IO::internal::write_file(path, [&](std::ostream& out) {
    out << "landmarks,radius,simplices";
    const std::size_t dims = r.steps.empty() ? 0 : r.steps.front().betti_numbers.size();
    for(std::size_t d = 0; d < dims; ++d) out << ",betti_" << d;
    out << "\n";
    out.precision(10);
    for(const auto& s : r.steps) {
      out << s.landmarks << ',' << s.radius << ',' << s.simplices;
      for(std::size_t b : s.betti_numbers) out << ',' << b;
      out << "\n";
    }
  });
}

inline void write_betti_svg(const std::string& path, const CGAL::Witness_complex::Multiscale_result& r,
                            const CGAL::Witness_complex::Plateau_rule& rule = CGAL::Witness_complex::Plateau_rule())
{
  const double W = 720, H = 400, left = 60, right = 20, top = 20, bottom = 50;
  std::vector<const CGAL::Witness_complex::Scale_step*> steps;
  for(const auto& s : r.steps)
    if(std::isfinite(s.radius) && s.radius > 0) steps.push_back(&s);
  double x0 = 0, x1 = 1, ymax = 1;
  if(!steps.empty()) {
    x0 = std::log10(1 / steps.front()->radius);
    x1 = std::log10(1 / steps.back()->radius);
    if(x1 <= x0) x1 = x0 + 1;
    for(auto s : steps) for(std::size_t b : s->betti_numbers) ymax = std::max(ymax, double(b));
  }
  ymax = std::min(ymax, 10.);  // large counts are clipped: the plateau is what matters
  auto X = [&](double radius) { return left + (W - left - right) * (std::log10(1 / radius) - x0) / (x1 - x0); };
  auto Y = [&](double b) { return H - bottom - (H - top - bottom) * std::min(b, ymax) / ymax; };
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
  CGAL::Simplicial_complex_d::IO::internal::write_file(path, [&](std::ostream& out) {
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    auto band = [&](double from, double to, const char* fill) {
      if(std::isfinite(from) && to > 0)
        out << "<rect x=\"" << X(from) << "\" y=\"" << top << "\" width=\"" << std::max(1., X(to) - X(from)) << "\" height=\""
            << H - top - bottom << "\" fill=\"" << fill << "\"/>\n";
    };
    for(std::size_t i = 0; i + 1 < steps.size(); ++i)
      if(CGAL::Witness_complex::coarse_step(*steps[i], rule)) band(steps[i]->radius, steps[i + 1]->radius, "#e8e8e8");
    if(r.runner_up.found) band(r.runner_up.radius_from, r.runner_up.radius_to, "#c8deff");
    band(r.plateau.radius_from, r.plateau.radius_to, "#ffe9a8");
    out << "<line x1=\"" << left << "\" y1=\"" << H - bottom << "\" x2=\"" << W - right << "\" y2=\"" << H - bottom << "\" stroke=\"black\"/>\n";
    out << "<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << H - bottom << "\" stroke=\"black\"/>\n";
    for(int b = 0; b <= int(ymax); ++b)
      out << "<text x=\"" << left - 8 << "\" y=\"" << Y(b) + 4 << "\" text-anchor=\"end\">" << b << "</text>\n";
    out << "<text x=\"" << (W + left) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">1 / epsilon (log scale): "
        << "landmarks " << (steps.empty() ? 0 : steps.front()->landmarks) << " to " << (steps.empty() ? 0 : steps.back()->landmarks)
        << "; shaded: plateau (yellow), runner-up (blue), coarse steps (grey)</text>\n";
    const std::size_t dims = steps.empty() ? 0 : steps.front()->betti_numbers.size();
    for(std::size_t d = 0; d < dims; ++d) {
      out << "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" << colors[d % 5] << "\" points=\"";
      for(std::size_t i = 0; i < steps.size(); ++i) {
        const double y = Y(double(steps[i]->betti_numbers[d])) + 2. * double(d);  // offset so equal curves stay visible
        out << X(steps[i]->radius) << ',' << y << ' ';
        if(i + 1 < steps.size()) out << X(steps[i + 1]->radius) << ',' << y << ' ';
      }
      out << "\"/>\n<text x=\"" << W - right - 60 << "\" y=\"" << top + 14 * (d + 1) << "\" fill=\"" << colors[d % 5]
          << "\">Betti " << d << "</text>\n";
    }
    out << "</svg>\n";
  });
}

} // namespace manifold_tools

#endif // MANIFOLD_RECONSTRUCTION_EXAMPLES_BETTI_DIAGRAM_H
