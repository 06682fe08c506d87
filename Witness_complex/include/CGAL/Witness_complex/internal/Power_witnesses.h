// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Witnesses of weighted landmarks: each witness ranks its candidate
// landmarks by power distance d(w, l)^2 - omega(l)^2 and gives the simplices
// the Guibas-Oudot condition allows on those (the weak condition at
// relaxation 0); every simplex keeps the count of the witnesses giving it,
// so that the weights of one landmark can be tried while only the
// witnesses listing it are redone.

#ifndef CGAL_WITNESS_COMPLEX_INTERNAL_POWER_WITNESSES_H
#define CGAL_WITNESS_COMPLEX_INTERNAL_POWER_WITNESSES_H

#include <CGAL/Witness_complex/Nearest_landmarks.h>
#include <CGAL/Witness_complex/Witness_relaxation.h>
#include <CGAL/Witness_complex/internal/Witnessed_positions.h>
#include <CGAL/Witness_complex/internal/Witnessed_simplices.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Witness_complex {
namespace internal {

// The landmarks of `list` ranked by power distance d^2 - omega^2, in its
// `distance` field (squared units, negative inside a landmark's weight).
inline std::vector<Landmark_distance> ranked_by_power(const std::vector<Landmark_distance>& list,
                                                      const std::vector<double>& squared_weight)
{
  std::vector<Landmark_distance> power;
  power.reserve(list.size());
  for(const Landmark_distance& e : list)
    power.push_back({e.landmark, e.distance * e.distance - squared_weight[e.landmark]});
  std::sort(power.begin(), power.end());
  return power;
}

class Power_witnesses
{
public:
  using Vertex = Simplicial_complex_d::Vertex_id;
  using Index = Witnessed_simplices::Table::Index;

  // `lists[w]`: the landmarks witness `w` may rank first, by distance;
  // `vertex_of_landmark[l]`: the vertex of landmark position `l`.
  Power_witnesses(std::vector<std::vector<Landmark_distance>> lists, std::vector<Vertex> vertex_of_landmark,
                  int max_dimension, double relaxation)
    : lists_(std::move(lists)), vertex_(std::move(vertex_of_landmark)), squared_weight_(vertex_.size(), 0.),
      users_(vertex_.size()), given_(lists_.size()), max_dimension_(max_dimension), relaxation_(relaxation)
  {
    for(std::size_t w = 0; w < lists_.size(); ++w)
      for(const Landmark_distance& e : lists_[w]) users_[e.landmark].push_back(std::uint32_t(w));
  }

  std::size_t number_of_witnesses() const { return lists_.size(); }
  const std::vector<Landmark_distance>& list(std::size_t w) const { return lists_[w]; }
  // The witnesses whose lists hold landmark `l`.
  const std::vector<std::uint32_t>& users(std::size_t l) const { return users_[l]; }
  double squared_weight(std::size_t l) const { return squared_weight_[l]; }
  void set_squared_weight(std::size_t l, double x) { squared_weight_[l] = x; }
  Vertex vertex(std::size_t l) const { return vertex_[l]; }

  // Adds what witness `w` gives at the present weights; `added(size, index)`
  // hears of each simplex.
  template <class Added>
  void give(std::size_t w, const Added& added)
  {
    const std::vector<Landmark_distance> ranked = ranked_by_power(lists_[w], squared_weight_);
    for_each_witnessed(ranked, [&](std::uint32_t l) { return vertex_[l]; }, max_dimension_, Witness_condition::guibas_oudot,
                       Relaxation_measure::distance, relaxation_, [&](std::size_t size, const Vertex* s, double) {
                         const Index i = simplices_.index(s, size, 0.);
                         simplices_.number_at(size - 1, i) += 1;
                         given_[w].push_back({std::uint32_t(size), i});
                         added(size, i);
                       });
  }
  void give(std::size_t w) { give(w, [](std::size_t, Index) {}); }

  // Removes what witness `w` gave.
  void take(std::size_t w)
  {
    for(const auto& g : given_[w]) simplices_.number_at(g.first - 1, g.second) -= 1;
    given_[w].clear();
  }

  // Whether simplex `i` of `size` vertices and all its faces are given now;
  // answers are remembered until `forget()`.
  bool in_complex(std::size_t size, Index i)
  {
    if(stamps_.size() < size) { stamps_.resize(size); answers_.resize(size); }
    std::vector<std::uint32_t>& stamp = stamps_[size - 1];
    if(stamp.size() <= i) { stamp.resize(simplices_.table(size - 1).size(), 0); answers_[size - 1].resize(stamp.size()); }
    if(stamp[i] == stamp_) return answers_[size - 1][i] != 0;
    bool in = simplices_.number_at(size - 1, i) > 0;
    if(in && size > 1) {
      const Vertex* v = simplices_.table(size - 1).vertices(i);
      boost::container::small_vector<Vertex, 8> facet(size - 1);
      for(std::size_t drop = 0; drop < size && in; ++drop) {
        std::copy(v, v + drop, facet.begin());
        std::copy(v + drop + 1, v + size, facet.begin() + std::ptrdiff_t(drop));
        const Index j = simplices_.table(size - 2).find(facet.data());
        in = j != Witnessed_simplices::Table::npos && in_complex(size - 1, j);
      }
    }
    stamp[i] = stamp_;
    answers_[size - 1][i] = in;
    return in;
  }
  void forget() { ++stamp_; }

  const Witnessed_simplices& simplices() const { return simplices_; }

private:
  std::vector<std::vector<Landmark_distance>> lists_;
  std::vector<Vertex> vertex_;
  std::vector<double> squared_weight_;
  std::vector<std::vector<std::uint32_t>> users_;
  std::vector<std::vector<std::pair<std::uint32_t, Index>>> given_;
  int max_dimension_;
  double relaxation_;
  Witnessed_simplices simplices_;
  std::vector<std::vector<std::uint32_t>> stamps_;
  std::vector<std::vector<char>> answers_;
  std::uint32_t stamp_ = 1;
};

} // namespace internal
} // namespace Witness_complex
} // namespace CGAL

#endif // CGAL_WITNESS_COMPLEX_INTERNAL_POWER_WITNESSES_H
