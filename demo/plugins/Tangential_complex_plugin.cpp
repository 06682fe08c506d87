// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tangential complex plugin: the reconstruction of the selected point
// set (stars in tangent spaces, inconsistencies removed), shown as a complex
// whose inconsistent simplices are red, with a summary in the messages.

#include "Plugin_support.h"
#include "Tangential_dialog.h"

#include <Lab/Plugin_interface.h>
#include <Lab/Run_in_worker.h>
#include <Lab/Scene_complex_item.h>

#include <CGAL/Simplicial_complex_d/Manifold_report.h>
#include <CGAL/Tangential_complex_reconstruction.h>

#include <normals_option.h>
#include <sparsification_radius.h>

#include <QElapsedTimer>

#include <memory>

namespace Lab {

namespace SC = CGAL::Simplicial_complex_d;
namespace TC = CGAL::Tangential_complex_reconstruction;

class Tangential_complex_plugin : public QObject, public Point_set_plugin
{
  Q_OBJECT
  Q_INTERFACES(Lab::Plugin_interface)
  Q_PLUGIN_METADATA(IID Lab_plugin_interface_iid)

public:
  void init(QMainWindow* main_window, Scene_interface* scene, Messages_interface* messages) override
  {
    set_up(main_window, scene, messages, "Tangential complex reconstruction...", "tangential");
    connect(action_, &QAction::triggered, this, &Tangential_complex_plugin::run);
  }

private:
  struct Result
  {
    std::shared_ptr<SC::Point_cloud_d> points;
    SC::Abstract_simplicial_complex complex;
    std::vector<std::vector<SC::Vertex_id>> inconsistent;
    std::size_t inconsistent_before = 0;
    SC::Manifold_report report;
    std::vector<std::string> warnings;
    int smoothing_passes = 0;
    manifold_tools::Normals_choice tangent_spaces;
    TC::Consistent_part part;  // its regions: where the stars disagree
  };

  // `normals`: the file's (possibly none), which give the tangent spaces where their stars disagree less than PCA's.
  static void compute(const SC::Point_cloud_d& input, const SC::Point_cloud_d& normals, const Tangential_settings& s,
                      const SC::Progress_callback& callback, Result& r)
  {
    using Kernel = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
    const TC::Smoothing_choice smoothing =
      s.smooth ? TC::smooth_if_noisy<Kernel, CGAL::Parallel_tag>(input, s.k) : TC::Smoothing_choice{input};
    const double radius = manifold_tools::sparsification_radius(s.sparsify.toStdString(), smoothing.points);
    SC::Point_cloud_d net, net_normals;
    r.tangent_spaces = manifold_tools::choose_normals("auto", normals, s.k, input.dimension());
    if(radius > 0) {
      const std::vector<std::uint32_t> kept = manifold_tools::sparsified(smoothing.points, radius, s.k);
      net = SC::subset_of(smoothing.points, kept);
      if(r.tangent_spaces.use) net_normals = SC::subset_of(normals, kept);
    }
    const SC::Point_cloud_d& points = radius > 0 ? net : smoothing.points;
    const SC::Point_cloud_d& given = radius > 0 ? net_normals : normals;
    auto run = [&](const auto& np) {
      using Complex = TC::Tangential_complex<Kernel, CGAL::Parallel_tag>;
      auto made = manifold_tools::compute_stars<Complex>(points, given, s.k, np, r.tangent_spaces);
      r.inconsistent_before = made->number_of_inconsistent_simplices();
      auto remove = [&](Complex& c) {
        c.remove_inconsistencies(TC::parameters::inconsistency_removal_strategy(TC::strategy_from_name(s.strategy.toStdString()))
                                   .maximum_running_time(s.time_limit)
                                   .closed_manifold(s.closed));
      };
      remove(*made);
      manifold_tools::retry_with_the_other_tangent_spaces(made, r.inconsistent_before, points, given, s.k, np,
                                                          r.tangent_spaces, remove);
      const Complex& tc = *made;
      r.part = tc.consistent_part(s.closed);
      r.part.complex = SC::Abstract_simplicial_complex();  // the regions only: the whole complex is shown
      r.complex = tc.complex();
      r.inconsistent = tc.inconsistent_simplices();
      r.points = std::make_shared<SC::Point_cloud_d>(tc.points());
      r.warnings = tc.statistics().warnings;
      TC::add_smoothing_warnings(smoothing, r.warnings, "untick 'denoise' to keep the input", "");
      r.smoothing_passes = smoothing.passes;
    };
    const auto np = TC::parameters::callback(callback);
    if(s.neighbors > 0) run(np.number_of_neighbors_for_pca(std::size_t(s.neighbors)));
    else run(np);
    r.report = SC::manifold_report(r.complex, s.k);
  }

  void run()
  {
    Scene_item* item = selected_point_set(*scene_);
    if(!item) return;
    const Shared_points input = item->shared_points();
    const SC::Point_cloud_d& normals = item->normals();
    const std::size_t D = input->dimension(), n = input->size();
    Tangential_settings s;
    const Estimated_dimension estimated = default_intrinsic_dimension(*input, int(D) - 1);
    s.k = estimated.k;
    if(!scripted_run()) {
      Tangential_dialog dialog(s, D, n, main_window_);
      if(dialog.exec() != QDialog::Accepted) return;
      s = dialog.settings();
    } else if(const QString e = check_tangential_settings(s, D, n); !e.isEmpty()) {
      messages_->error("tangential complex of " + item->name() + ": " + e);
      return;
    }
    Result r;
    QElapsedTimer timer;
    timer.start();
    const QString error = run_in_worker(main_window_, "Tangential complex of " + item->name(),
                                        [&](const SC::Progress_callback& callback) { compute(*input, normals, s, callback, r); });
    if(!error.isEmpty()) {
      messages_->error("tangential complex of " + item->name() + ": " + error);
      return;
    }
    const double seconds = double(timer.elapsed()) / 1000;
    const QString name = QString("tangential complex of %1 (k = %2)").arg(item->name()).arg(s.k);
    auto* complex_item = new Scene_complex_item(name, r.points, std::move(r.complex), r.inconsistent,
                                                r.report.pseudomanifold.boundary_facets);
    complex_item->set_summary(QString("%1: %2 of %3 points used, %4 inconsistent simplices (%5 before removal, strategy %6), "
                                      "f-vector %7, Z/2 Betti numbers %8, manifold: %9, boundary: %10, %11 s, "
                                      "smoothing passes: %12")
                                .arg(name).arg(r.points->size()).arg(n).arg(r.inconsistent.size()).arg(r.inconsistent_before)
                                .arg(s.strategy).arg(numbers(r.report.f_vector)).arg(numbers(r.report.betti_numbers))
                                .arg(r.report.is_manifold() ? "yes" : "no")
                                .arg(r.report.has_boundary() ? QString("%1 facets, Z/2 Betti numbers %2")
                                                                 .arg(r.report.pseudomanifold.boundary_facets.size())
                                                                 .arg(numbers(r.report.boundary_betti_numbers))
                                                             : QString("none"))
                                .arg(seconds, 0, 'f', 2)
                                .arg(r.smoothing_passes));
    messages_->information(complex_item->summary());
    messages_->information(name + ": tangent spaces: " + (r.tangent_spaces.use ? "the file's normals" : "local PCA") + " (" +
                           QString::fromStdString(r.tangent_spaces.why) + ")");
    if(s.k == estimated.k && !estimated.warning.empty()) messages_->warning(name + ": " + QString::fromStdString(estimated.warning));
    if(!r.part.regions.empty()) {
      // The regions the tool cuts out of its answer, largest first; their inconsistent simplices are red.
      QString sizes, center;
      for(std::size_t i = 0; i < r.part.regions.size() && i < 10; ++i)
        sizes += QString(i ? ", " : "") + QString::number(r.part.regions[i].simplices);
      if(r.part.regions.size() > 10) sizes += ", ...";
      const TC::Cut_region& largest = r.part.regions.front();
      for(std::size_t c = 0; c < largest.center.size() && c < 3; ++c) center += QString(c ? ", " : "") + QString::number(largest.center[c]);
      messages_->warning(QString("%1: %2 where the stars disagree (simplices each: %3), the largest around (%4%5) "
                                 "within %6, in red (View > Frame the problems, View > Show only the problems)")
                           .arg(name)
                           .arg(r.part.regions.size() == 1 ? QString("1 region") : QString("%1 regions").arg(r.part.regions.size()))
                           .arg(sizes).arg(center)
                           .arg(largest.center.size() > 3 ? ", ..." : "").arg(largest.radius));
    }
    for(const std::string& w : r.warnings) messages_->warning(name + ": " + QString::fromStdString(w));
    item->set_visible(false);  // the complex's vertices show the points
    scene_->item_changed(scene_->main_selection_index());
    scene_->add_item(complex_item);
  }

};

} // namespace Lab

#include "Tangential_complex_plugin.moc"
