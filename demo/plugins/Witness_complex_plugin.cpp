// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The witness complex plugin: the multi-scale reconstruction of the
// selected point set; shows its landmarks, the plateau's complex, for k = 2
// the surface at the plateau's landmarks (as the tool hands it out), and the
// Betti diagram, where a click on a scale shows that scale's complex.

#include "Betti_plot_widget.h"
#include "Plugin_support.h"
#include "Witness_dialog.h"
#include "plateau_surface.h"

#include <Lab/Plugin_interface.h>
#include <Lab/Run_in_worker.h>
#include <Lab/Scene_complex_item.h>
#include <Lab/Scene_points_item.h>

#include <CGAL/Simplicial_complex_d/Homology.h>
#include <CGAL/Witness_complex.h>

#include <QDockWidget>
#include <QElapsedTimer>

#include <memory>
#include <optional>

namespace Lab {

namespace SC = CGAL::Simplicial_complex_d;
namespace WC = CGAL::Witness_complex;

class Witness_complex_plugin : public QObject, public Point_set_plugin
{
  Q_OBJECT
  Q_INTERFACES(Lab::Plugin_interface)
  Q_PLUGIN_METADATA(IID Lab_plugin_interface_iid)

public:
  void init(QMainWindow* main_window, Scene_interface* scene, Messages_interface* messages) override
  {
    set_up(main_window, scene, messages, "Witness complex reconstruction (multi-scale)...", "witness");
    connect(action_, &QAction::triggered, this, &Witness_complex_plugin::run);
  }
  void closure() override { delete dock_; dock_ = nullptr; }

private:
  using Reconstruction = WC::Multiscale_witness_reconstruction<WC::Euclidean_metric, CGAL::Parallel_tag>;

  // The named parameters of the dialog's settings, with `callback`.
  static auto parameters_of(const Witness_settings& s, const SC::Progress_callback& callback)
  {
    const WC::Multiscale_complex kind = s.complex == "strong" ? WC::Multiscale_complex::strong
                                        : s.complex == "lazy" ? WC::Multiscale_complex::lazy
                                                              : WC::Multiscale_complex::weak;
    return WC::parameters::witness_complex_kind(kind)
      .relaxation(s.relaxation)
      .growth(s.growth)
      .closed_manifold(s.closed)
      .callback(callback);
  }

  void run()
  {
    Scene_item* item = selected_point_set(*scene_);
    if(!item) return;
    const Shared_points input = item->shared_points();
    const std::size_t D = input->dimension(), n = input->size();
    Witness_settings s;
    const Estimated_dimension estimated = default_intrinsic_dimension(*input, std::min(27, int(D) - 1));  // k < D, as the tool
    s.k = estimated.k;
    s.landmarks = int(std::min<std::size_t>(n, 200));
    s.relaxation = WC::default_relaxation(WC::Multiscale_complex::weak, s.k + 1);  // as the tool
    if(!scripted_run()) {
      Witness_dialog dialog(s, D, n, main_window_);
      if(dialog.exec() != QDialog::Accepted) return;
      s = dialog.settings();
    } else if(const QString e = check_witness_settings(s, D, n); !e.isEmpty()) {
      messages_->error("witness complex of " + item->name() + ": " + e);
      return;
    }
    WC::Multiscale_result r;
    std::unique_ptr<SC::Point_cloud_d> witnesses;
    std::unique_ptr<WC::Euclidean_metric> metric;
    std::unique_ptr<Reconstruction> reconstruction;
    std::optional<manifold_tools::Surface_choice> surface;
    std::optional<SC::Boundary_point_chains> rims;  // for a closed k = 2 answer: the sample's evidence of holes
    QElapsedTimer timer;
    timer.start();
    const QString error = run_in_worker(main_window_, "Witness complex of " + item->name(), [&](const SC::Progress_callback& callback) {
      // As the tool: witnesses added on the tangent planes, landmarks among the sample's points.
      witnesses = std::make_unique<SC::Point_cloud_d>(WC::tangent_plane_witnesses<CGAL::Parallel_tag>(
          *input, s.k, WC::default_tangent_plane_witnesses_per_point(n, std::size_t(s.landmarks))));
      metric = std::make_unique<WC::Euclidean_metric>(*witnesses);
      reconstruction = std::make_unique<Reconstruction>(*metric, s.k + 1, parameters_of(s, callback).landmark_candidates(n));
      reconstruction->insert_landmarks(std::size_t(s.landmarks));
      if(reconstruction->stopped()) throw SC::Cancelled("landmarks");
      r = reconstruction->result();
      if(s.k == 2 && manifold_tools::surface_possible(r.plateau)) {
        std::vector<double> weights;
        surface = manifold_tools::choose_surface(*metric, r, false, [&](const std::vector<std::size_t>& at, double radius)
                                                                       -> const std::vector<double>& {
          weights = WC::weighted_witness_complex(WC::Euclidean_metric(*input), at, 2,
                                                 manifold_tools::plateau_weighting(s.relaxation, radius, callback).parameters()).weights;
          return weights;
        });
      }
      // Only a closed answer needs the evidence (the plateau taken: the runner-up when two surfaces confirm it).
      const std::vector<std::size_t>& taken =
          surface && surface->runner_up_taken ? r.runner_up.betti_numbers : r.plateau.betti_numbers;
      if(s.k == 2 && WC::closed_manifold_betti_numbers(taken))
        rims = SC::boundary_point_chains(*input, SC::Neighbor_search_d(*input));
    });
    if(!error.isEmpty()) {
      messages_->error("witness complex of " + item->name() + ": " + error);
      return;
    }
    const double seconds = double(timer.elapsed()) / 1000;
    std::string runner_up_warning;
    if(surface && surface->runner_up_taken) {  // as the tool: two surfaces confirm the runner-up
      runner_up_warning = manifold_tools::runner_up_taken_warning(r.plateau, r.runner_up);
      std::swap(r.plateau, r.runner_up);
      r.complex = SC::Abstract_simplicial_complex();  // show_step() finds the new plateau's
    }
    input_ = input;
    settings_ = s;
    result_ = std::move(r);
    reconstruction_ = std::move(reconstruction);  // before its metric: it refers to it
    metric_ = std::move(metric);
    witnesses_ = std::move(witnesses);  // after the metric that refers to them
    name_ = item->name();
    item->set_visible(false);  // the landmarks and the complex show it
    scene_->item_changed(scene_->main_selection_index());
    shown_ = shown_landmarks_ = surface_ = nullptr;
    show_step(result_.plateau.last_step, std::move(result_.complex));
    const WC::Betti_plateau& p = result_.plateau;
    const WC::Betti_plateau& q = result_.runner_up;
    messages_->information(QString("witness complex of %1: %2, k = %3, %4 landmarks, %5 scales recorded, plateau Z/2 Betti numbers %6 "
                                   "from %7 to %8 landmarks (length %9 in log scale)%10, %11 s")
                             .arg(name_).arg(s.complex).arg(s.k).arg(result_.landmarks.size()).arg(result_.steps.size())
                             .arg(numbers(p.betti_numbers)).arg(p.landmarks_from).arg(p.landmarks_to).arg(p.length, 0, 'f', 2)
                             .arg(q.found ? QString(", runner-up %1 from %2 to %3 landmarks (length %4)").arg(numbers(q.betti_numbers))
                                              .arg(q.landmarks_from).arg(q.landmarks_to).arg(q.length, 0, 'f', 2)
                                          : QString())
                             .arg(seconds, 0, 'f', 2));
    if(s.k == estimated.k && !estimated.warning.empty())
      messages_->warning("witness complex of " + name_ + ": " + QString::fromStdString(estimated.warning));
    for(const std::string& w : result_.warnings) messages_->warning("witness complex of " + name_ + ": " + QString::fromStdString(w));
    if(!runner_up_warning.empty()) messages_->warning("witness complex of " + name_ + ": " + QString::fromStdString(runner_up_warning));
    if(rims && rims->chains.size() >= manifold_tools::chains_that_say_holes)
      messages_->warning("witness complex of " + name_ + ": " +
                         QString::fromStdString(manifold_tools::closed_over_holes_warning(*rims, result_.plateau.betti_numbers, manifold_tools::witness_closed_holes)));
    if(surface) show_surface(surface->surface);
    show_plot();
  }

  // Shows the complex of step `step` (computed unless given) in place of the one shown.
  void show_step(std::size_t step, SC::Abstract_simplicial_complex complex)
  {
    const WC::Scale_step& st = result_.steps[step];
    const std::vector<std::size_t> landmarks(result_.landmarks.begin(), result_.landmarks.begin() + std::ptrdiff_t(st.landmarks));
    if(complex.number_of_simplices() == 0 && st.landmarks > 0) complex = reconstruction_->complex_at(step);
    // Dimensions 0 to k: the (k+1)-simplices are there to fill k-cycles, and
    // nothing fills theirs, so b_(k+1) means nothing.
    std::vector<std::size_t> betti = SC::betti_numbers(complex);
    betti.resize(std::size_t(settings_.k) + 1, 0);
    const QString name = QString("witness complex of %1, %2 landmarks%3").arg(name_).arg(st.landmarks)
                           .arg(step == result_.plateau.last_step ? " (plateau)" : "");
    auto* item = new Scene_complex_item(name, input_, std::move(complex));
    item->set_summary(QString("%1: radius %2, Z/2 Betti numbers %3 (dimensions 0 to %4; its %5 simplices of dimension %6 fill %4-cycles)")
                        .arg(name).arg(st.radius).arg(numbers(betti)).arg(settings_.k)
                        .arg(complex.number_of_simplices(settings_.k + 1)).arg(settings_.k + 1));
    for(const Scene_item* old : {shown_landmarks_, shown_})
      for(int i = 0; i < scene_->number_of_items(); ++i)
        if(scene_->item(i) == old) { scene_->erase_item(i); break; }
    auto* landmark_item = new Scene_points_item(QString("landmarks of %1 (%2)").arg(name_).arg(st.landmarks), input_, landmarks);
    shown_landmarks_ = landmark_item;
    scene_->add_item(landmark_item);
    shown_ = item;
    scene_->add_item(item);
    messages_->information(item->summary());
  }

  // The surface at the plateau's landmarks, shown when it is a manifold
  // with the plateau's Betti numbers; otherwise the warning the tool gives.
  void show_surface(manifold_tools::Plateau_surface& surface)
  {
    if(!surface.found) {
      messages_->warning("witness complex of " + name_ + ": " +
                         QString::fromStdString(manifold_tools::plateau_surface_warning(surface, result_.plateau.betti_numbers, "shown")));
      return;
    }
    manifold_tools::Tried_surface& t = surface.tried.back();
    const QString name = QString("surface of %1 at the plateau's %2 landmarks%3")
                           .arg(name_).arg(result_.plateau.landmarks_to).arg(t.weighted ? " (weighted)" : "");
    const SC::Manifold_report& m = t.checks;
    auto* item = new Scene_complex_item(name, input_, std::move(t.surface.complex));
    item->set_summary(QString("%1: f-vector %2, Z/2 Betti numbers %3, a combinatorial 2-manifold, boundary: %4")
                        .arg(name).arg(numbers(m.f_vector)).arg(numbers(m.betti_numbers))
                        .arg(m.has_boundary() ? "Z/2 Betti numbers " + numbers(m.boundary_betti_numbers) : QString("none")));
    set_item_visible(shown_, false);  // the plateau's complex stays in the list
    surface_ = item;
    scene_->add_item(item);
    messages_->information(item->summary());
  }

  void set_item_visible(const Scene_item* which, bool visible)
  {
    for(int i = 0; i < scene_->number_of_items(); ++i)
      if(scene_->item(i) == which) {
        scene_->item(i)->set_visible(visible);
        scene_->item_changed(i);
      }
  }

  void show_plot()
  {
    std::vector<Betti_plot_step> steps;
    const WC::Plateau_rule& rule = reconstruction_->plateau_rule();
    for(const WC::Scale_step& s : result_.steps) steps.push_back({s.landmarks, s.radius, s.betti_numbers, WC::coarse_step(s, rule)});
    if(!dock_) {
      dock_ = new QDockWidget("Betti numbers against scale", main_window_);
      plot_ = new Betti_plot_widget(dock_);
      plot_->setObjectName("betti_plot");
      dock_->setWidget(plot_);
      main_window_->addDockWidget(Qt::BottomDockWidgetArea, dock_);
      connect(plot_, &Betti_plot_widget::step_clicked, this, [this](int step) {
        plot_->set_shown_step(std::size_t(step));
        set_item_visible(surface_, false);  // the scale clicked is what is shown
        show_step(std::size_t(step), {});
      });
    }
    plot_->set_steps(std::move(steps), result_.plateau.first_step, result_.plateau.last_step);
    if(result_.runner_up.found) plot_->set_runner_up(result_.runner_up.first_step, result_.runner_up.last_step);
    dock_->show();
  }

  QDockWidget* dock_ = nullptr;
  Betti_plot_widget* plot_ = nullptr;
  // The last run, for the plot's clicks.
  Shared_points input_;
  Witness_settings settings_;
  WC::Multiscale_result result_;
  // The run the steps come from (it finds the complex of any step); it refers to metric_.
  std::unique_ptr<WC::Euclidean_metric> metric_;
  std::unique_ptr<SC::Point_cloud_d> witnesses_;  // the metric's points: the sample's and the added witnesses
  std::unique_ptr<Reconstruction> reconstruction_;
  QString name_;
  // The complex and landmark items shown (the scene owns them).
  const Scene_item *shown_ = nullptr, *shown_landmarks_ = nullptr, *surface_ = nullptr;
};

} // namespace Lab

#include "Witness_complex_plugin.moc"
