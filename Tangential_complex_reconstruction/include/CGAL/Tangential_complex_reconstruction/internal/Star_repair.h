// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Repair of the inconsistencies the weights and moves leave: each region of
// inconsistent simplices (a long one joins only the vertices whose stars
// have it, in_hole_of()) is cut out of the complex, and the hole is filled
// (internal/Hole_filling.h) with simplices that some of the stars proposed,
// or, failing that, with new ones on the hole's vertices, or the region is
// widened by a ring of simplices and tried again. The last try retriangulates
// the region: the kept simplices at its pinched vertices go too (and for
// k = 2 the islands it encloses, internal/Rim_parts.h); for k = 2 the hole is
// first filled from a chart (internal/Chart_filling.h), else from the
// chart's short triangles, the removed simplices and the local Delaunay
// faces (internal/Local_delaunay_faces.h), smallest circumradius first. The stars of
// the hole's vertices become their stars in the filled complex, so they
// agree, and the stars of all other points are untouched.
//
// With Parallel_tag every region is first tried in parallel against the
// stars as they are, with the cheap tries only (no widening), noting what it
// read of them (whole stars, and whether a star has a simplex); then, in
// order, a region whose reads no region before it changed keeps what they
// gave, which is what the sequential run finds (and goes on to the costly
// tries if they did not repair it), and any other region is repaired anew:
// the result does not depend on the threads. (The costly tries wait for
// their turn: near regions change each other's holes, and a costly try on a
// hole that a region before it then changes is wasted.)

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_REPAIR_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_REPAIR_H

#include <CGAL/Tangential_complex_reconstruction/internal/Chart_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Flat_simplex_list.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Hole_candidates.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Hole_filling.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Inconsistent_regions.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Long_simplex.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Patch_orientability.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Removal_types.h>
#include <CGAL/Tangential_complex_reconstruction/internal/Rim_parts.h>

#include <CGAL/Simplicial_complex_d/Point_cloud_d.h>
#include <CGAL/Simplicial_complex_d/internal/Parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

struct Repair_settings
{
  // The manifold has no boundary: regions at the sample's boundary (with a
  // truncated star) are repaired too, and regions may be retriangulated.
  bool closed_manifold = false;
  const std::vector<char>* truncated = nullptr;  // stars with cells left out (nullptr: none)
  // Without the closed hint, whether regions inside the sample may be
  // retriangulated (k = 2): the last repair only, once weights and moves
  // have done what they can (a try within the rounds that retriangulates
  // would end them early).
  bool retriangulate_inside = false;
  // Each point's squared local spacing, for that retriangulation: it may join
  // two rims (an annulus) only with simplices that are not long
  // (Statistics::long_simplex_factor): a band around a tube, not a bridge
  // between two sheets.
  const std::vector<double>* squared_spacing = nullptr;
  // For k = 2, whether a point looks like a boundary point (the core's
  // angular gap, internal/Angular_gap.h), asked of the vertices of holes
  // with a truncated star only; empty: every truncated star is at the boundary.
  std::function<bool(std::uint32_t)> looks_like_boundary;
};

class Star_repair
{
public:
  // `go_on` stops the repair (cancellation); `may_retriangulate`, if set, the
  // retriangulations (a time limit); `settings` say where it may close holes.
  Star_repair(const Simplicial_complex_d::Point_cloud_d& points, std::vector<std::vector<std::uint32_t>>& stars, int k,
              std::function<bool()> go_on, std::function<bool()> may_retriangulate, Repair_settings settings)
    : points_(points), stars_(stars), k_(k), width_(std::size_t(k) + 1), go_on_(std::move(go_on)),
      may_retriangulate_(std::move(may_retriangulate)), settings_(settings)
  {}

  // Repairs the regions of the inconsistent simplices `inconsistent` (flat),
  // one after the other, from the one with the smallest vertex.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  Repair_outcome run(const std::vector<std::uint32_t>& inconsistent)
  {
    Repair_outcome outcome;
    const std::vector<std::vector<std::uint32_t>> regions =
        inconsistent_regions(inconsistent, width_, points_.size(), [this](const std::uint32_t* s, std::uint32_t v) {
          return in_hole_of(s, v);
        });
    std::vector<char> handled(points_.size(), 0), rewritten;
    std::vector<Region_repair> ahead;  // found in parallel, on the stars as they were
    if constexpr(std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
      if(regions.size() > 1) {
        ahead.resize(regions.size());
        rewritten.assign(points_.size(), 0);
        // Each call takes the next region, so that the regions are tried
        // ahead in their order: a time limit cuts the last ones, as it
        // would in the sequential run.
        std::atomic<std::size_t> next{0};
        Simplicial_complex_d::internal::parallel_for<ConcurrencyTag>(regions.size(), [&](std::size_t) {
          const std::size_t i = next++;
          ahead[i] = attempt(regions[i], cheap_tries);
        }, 1);
        for(const Region_repair& r : ahead) outcome.regions_ahead += r.answered ? 1 : 0;
      }
    }
    for(std::size_t i = 0; i < regions.size(); ++i) {
      const std::vector<std::uint32_t>& seed = regions[i];
      if(std::all_of(seed.begin(), seed.end(), [&](std::uint32_t v) { return handled[v] != 0; })) continue;
      const bool still_valid = !ahead.empty() && !ahead[i].stopped && reads_unchanged(ahead[i].reads, rewritten);
      // What was found ahead and holds is kept even past the time limit:
      // the limit stops new work only.
      if((!still_valid || !ahead[i].answered) && go_on_ && !go_on_()) {
        ++outcome.untried_regions;
        continue;
      }
      if(!ahead.empty() && !still_valid) ++outcome.redone_regions;
      Region_repair r = still_valid ? std::move(ahead[i]) : attempt(seed, all_tries);
      if(!r.answered) {  // the cheap tries, which had the same reads as now, failed: the costly ones
        r.answered = true;
        r.repaired = repair(seed, r, all_tries);
      }
      ++outcome.regions;
      if(r.repaired) ++outcome.repaired_regions;
      outcome.add(r.counts);
      for(auto& e : r.stars) {
        if(!rewritten.empty()) rewritten[e.first] = 1;
        stars_[e.first] = std::move(e.second);
      }
      for(std::uint32_t v : r.touched) handled[v] = 1;
    }
    return outcome;
  }

private:
  // What a repair read of the stars: the repair is a function of it.
  struct Star_reads
  {
    struct Question
    {
      std::uint32_t star, simplex;  // simplex: its offset in `simplices`
      bool answer;                  // whether the star had it
    };
    std::vector<std::uint32_t> whole;      // stars read whole, sorted
    std::vector<std::uint32_t> simplices;  // flat
    std::vector<Question> questions;
  };

  // The repair of one region, found without writing any star.
  struct Region_repair
  {
    bool answered = true;  // false: it needs the tries from next_try on
    int next_try = 0;
    bool stopped = false;  // the time limit or a cancellation cut it short
    bool repaired = false;
    Repair_outcome counts;               // of this region (its regions and repaired_regions unset)
    std::vector<std::uint32_t> touched;  // the vertices it handled
    Star_reads reads;                    // when asked
    std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> stars;  // the new stars of the hole's vertices
  };

  // The tries of a region: with star candidates (0), new ones (1), widened
  // (2, 3), retriangulated (4).
  static constexpr int widenings = 2;
  static constexpr int cheap_tries = 1, all_tries = widenings + 2;

  // The repair of `seed` with the tries up to `last_try`, noting its reads unless it has them all.
  Region_repair attempt(const std::vector<std::uint32_t>& seed, int last_try) const
  {
    Region_repair r;
    Star_repair reader(*this);
    if(last_try < all_tries) reader.reads_ = &r.reads;
    r.repaired = reader.repair(seed, r, last_try);
    std::vector<std::uint32_t>& whole = r.reads.whole;
    std::sort(whole.begin(), whole.end());
    whole.erase(std::unique(whole.begin(), whole.end()), whole.end());
    return r;
  }

  // Whether the stars as they are now give the same reads (only the stars
  // flagged in `rewritten` may have changed).
  bool reads_unchanged(const Star_reads& reads, const std::vector<char>& rewritten) const
  {
    for(std::uint32_t v : reads.whole)
      if(rewritten[v]) return false;
    for(const Star_reads::Question& q : reads.questions)
      if(rewritten[q.star] && flat_contains(stars_[q.star], reads.simplices.data() + q.simplex, width_) != q.answer)
        return false;
    return true;
  }

  // The star of v, read whole.
  const std::vector<std::uint32_t>& star(std::uint32_t v) const
  {
    if(reads_) reads_->whole.push_back(v);
    return stars_[v];
  }

  // Fillings found on SO(3), the flat 3-torus and the bunny took at most 300
  // search nodes; a hole that needs more is rarely filled at all.
  static constexpr std::size_t node_limit = 2000;
  // A widened hole has thousands of candidates, and its nodes cost more: on
  // the dragon (10^4 points) the widened tries that failed took 4.9 of the
  // repair's 6 s share, 146 regions were never tried, and the ones that
  // succeeded took 10 ms each. With 200 nodes every region is tried.
  static constexpr std::size_t widened_node_limit = 200;
  static constexpr std::size_t max_hole_vertices = 2000;
  // The bunny's ears are retriangulated as a hole of about 310 points; the
  // search's nodes cost more with the links checked, so larger holes are not tried.
  static constexpr std::size_t max_retriangulated_vertices = 1000;

  // The simplices of the star of v, each as a Simplex_key.
  template <class F>
  void for_each_key_of_star(std::uint32_t v, F&& f) const
  {
    for(const std::uint32_t* s : Flat_simplices(star(v), width_)) f(Simplex_key(s, s + width_));
  }

  // Stars (of its vertices) that have s.
  std::size_t votes(const Simplex_key& s) const
  {
    std::size_t n = 0;
    const std::uint32_t at = reads_ ? std::uint32_t(reads_->simplices.size()) : 0;
    if(reads_) reads_->simplices.insert(reads_->simplices.end(), s.begin(), s.end());
    for(std::uint32_t v : s) {
      const bool has = flat_contains(stars_[v], s.data(), width_);
      if(reads_) reads_->questions.push_back({v, at, has});
      n += has ? 1 : 0;
    }
    return n;
  }

  // Tries the region of `seed` with star candidates, then new ones, then
  // widened, then retriangulated; on success, rewrites the stars of the hole's vertices.
  // Goes on from result.next_try.
  bool repair(const std::vector<std::uint32_t>& seed, Region_repair& result, int last_try)
  {
    Repair_outcome& outcome = result.counts;
    std::vector<std::uint32_t>& touched = result.touched;
    const int retriangulation = all_tries;
    for(int level = result.next_try; level <= retriangulation; ++level) {
      if(level > last_try) {
        result.answered = false;
        result.next_try = level;
        return false;
      }
      const bool last = level == retriangulation;
      if((go_on_ && !go_on_()) || (last && may_retriangulate_ && !may_retriangulate_())) {
        result.stopped = true;
        break;
      }
      std::set<std::uint32_t> vertices(seed.begin(), seed.end());
      std::set<Simplex_key> removed;
      Hole hole;
      if(!cut_out(vertices, removed, level < 2 || last ? 0 : level - 1, last, hole)) {
        if(last) break;
        level = retriangulation - 1;  // too large to widen: the retriangulation may still do
        continue;
      }
      if(level == 0) {
        touched = hole.vertices;
        if(!settings_.closed_manifold && at_sample_boundary(hole)) {
          ++outcome.boundary_regions;
          return false;
        }
      }
      // Without the closed hint, a region inside the sample (at its boundary it
      // returned above) is retriangulated only for k = 2, into disks or bands
      // of short simplices (is_local_annulus_or_disks()).
      if(last && !settings_.closed_manifold && (k_ != 2 || !settings_.retriangulate_inside)) break;
      // The removed simplices within the hole (a long one whose far ends stay
      // out, in_hole_of(), is only taken away): the candidates' vertices are the hole's.
      std::vector<Simplex_key> from_stars;
      for(const Simplex_key& s : removed)
        if(std::all_of(s.begin(), s.end(), [&](std::uint32_t v) { return vertices.count(v) != 0; })) from_stars.push_back(s);
      if(last) {
        hole.candidates = by_circumradius(points_, from_stars);
        std::vector<Simplex_key> made = delaunay_candidates(points_, hole, removed);
        hole.candidates.insert(hole.candidates.end(), made.begin(), made.end());
      } else {
        hole.candidates = by_preference(from_stars);
        if(level >= 1) {
          std::vector<Simplex_key> made = new_candidates(points_, hole, removed);
          hole.candidates.insert(hole.candidates.end(), made.begin(), made.end());
        }
      }
      Hole_filling_options options;
      options.check_links_on_choice = options.allow_uncovered_vertices = last;
      // Asked at every node and open face: one filling of a large hole (k = 4) can take minutes.
      options.go_on = go_on_;
      if(last) options.go_on = [this] { return (!go_on_ || go_on_()) && (!may_retriangulate_ || may_retriangulate_()); };
      auto acceptable = [&](const std::vector<Simplex_key>& chosen) {
        return is_planar_filling(chosen, k_) && is_orientable_patch(hole.kept, chosen) &&
               (!last || settings_.closed_manifold || is_local_annulus_or_disks(chosen));
      };
      std::vector<Simplex_key> chosen;
      if(last && k_ == 2) chosen = chart_filling(hole, from_stars, removed, outcome, acceptable);
      if(chosen.empty()) {
        Hole_filler filler(hole, level >= 2 && !last ? widened_node_limit : node_limit, options);
        if(filler.solve()) {
          for(std::size_t c : filler.chosen()) chosen.push_back(hole.candidates[c]);
          if(!acceptable(chosen)) {
            ++outcome.refused_fillings;
            chosen.clear();
          }
        }
      }
      if(chosen.empty()) continue;
      if(last) {
        cover_left_out_vertices(points_, hole, chosen, outcome);
        ++outcome.retriangulated_regions;
      }
      apply(hole, chosen, removed, result);
      touched.insert(touched.end(), hole.vertices.begin(), hole.vertices.end());
      return true;
    }
    return false;
  }

  // The last try (k = 2): a filling from a chart of the hole (refused
  // like the others by acceptable()), which the search then need not find;
  // failing that, the charts' short triangles go first in the candidates.
  template <class Acceptable>
  std::vector<Simplex_key> chart_filling(Hole& hole, const std::vector<Simplex_key>& from_stars,
                                         const std::set<Simplex_key>& removed, Repair_outcome& outcome,
                                         const Acceptable& acceptable) const
  {
    const Chart_filling chart(points_, hole, from_stars, settings_.squared_spacing);
    std::vector<Simplex_key> chosen;
    if(!chart.cycles().empty()) chosen = chart.fill(chart.cycles().size() > 1 && !rim_parts().apart(chart.cycles(), removed));
    if(!chosen.empty() && acceptable(chosen)) {
      ++outcome.chart_fillings;
      return chosen;
    }
    if(!chosen.empty()) ++outcome.refused_fillings;
    std::vector<Simplex_key> first = chart.short_triangles();
    const std::set<Simplex_key> seen(first.begin(), first.end());
    for(const Simplex_key& c : hole.candidates)
      if(!seen.count(c)) first.push_back(c);
    hole.candidates.swap(first);
    return {};
  }

  // Whether an inconsistent simplex `s` brings its vertex `v` into a region
  // and its hole: not when `s` is long and the star of `v` lacks it. The far
  // ends of a star's fan of long triangles (across a crease: the femur's and
  // the man's, 10^4 points) agree with their neighbors; joined, a small
  // region and a large one 10 to 25 spacings apart made one hole, never filled.
  bool in_hole_of(const std::uint32_t* s, std::uint32_t v) const
  {
    if(!settings_.squared_spacing ||
       !is_long_simplex(points_, *settings_.squared_spacing, s, width_, Statistics::long_simplex_factor))
      return true;
    const bool has = flat_contains(stars_[v], s, width_);
    if(reads_) {
      reads_->questions.push_back({v, std::uint32_t(reads_->simplices.size()), has});
      reads_->simplices.insert(reads_->simplices.end(), s, s + width_);
    }
    return has;
  }

  // The consistent simplices around a hole's rim (votes of all their vertices).
  Rim_parts rim_parts() const
  {
    return Rim_parts(stars_, width_, [this](const Simplex_key& s) { return votes(s) == width_; });
  }

  // A retriangulation without the closed hint: disks, or planar parts with
  // no long simplex (see Repair_settings::squared_spacing).
  bool is_local_annulus_or_disks(const std::vector<Simplex_key>& chosen) const
  {
    if(is_planar_filling(chosen, k_, true)) return true;
    if(!settings_.squared_spacing) return false;
    for(const Simplex_key& s : chosen)
      if(is_long_simplex(points_, *settings_.squared_spacing, s.data(), width_, Statistics::long_simplex_factor)) return false;
    return true;
  }

  // The hole around `vertices`: the simplices of their stars that are
  // inconsistent, or in `rings` rings around them, are removed, and the
  // vertices grow until every open face and every removed simplex (but a
  // long one, in_hole_of()) has all its vertices in the hole. With
  // `drop_pinched`, so do the kept simplices
  // of a hole vertex where they form several parts (a pinch: at most one
  // part can be right). False when the hole grows too large.
  bool cut_out(std::set<std::uint32_t>& vertices, std::set<Simplex_key>& removed, int rings, bool drop_pinched,
               Hole& hole) const
  {
    for(int r = 0; r < rings; ++r) {
      std::vector<std::uint32_t> ring(vertices.begin(), vertices.end());
      for(std::uint32_t v : ring) {
        for_each_key_of_star(v, [&](const Simplex_key& s) {
          removed.insert(s);
          vertices.insert(s.begin(), s.end());
        });
      }
    }
    std::set<Simplex_key> kept;
    for(bool grew = true; grew;) {
      grew = false;
      if(vertices.size() > (drop_pinched ? max_retriangulated_vertices : max_hole_vertices)) return false;
      kept.clear();
      for(std::uint32_t v : vertices) {
        for_each_key_of_star(v, [&](const Simplex_key& s) {
          if(removed.count(s)) return;
          if(votes(s) == width_) {
            kept.insert(s);
            return;
          }
          removed.insert(s);
          for(std::uint32_t w : s)
            if(in_hole_of(s.data(), w)) grew |= vertices.insert(w).second;
        });
      }
      if(drop_pinched) {  // before the open faces, which it changes
        const std::vector<Simplex_key> pinched = kept_at_pinched_vertices(kept, vertices);
        for(const Simplex_key& s : pinched) {
          kept.erase(s);
          removed.insert(s);
          vertices.insert(s.begin(), s.end());
        }
        if(!pinched.empty()) {
          grew = true;
          continue;
        }
      }
      // Open faces of the kept simplices (a face with a vertex in the hole:
      // all the simplices on it were seen); their vertices join the hole.
      std::map<Simplex_key, int> degree;
      for(const Simplex_key& s : kept)
        for(const Simplex_key& f : facets_of(s))
          if(std::any_of(f.begin(), f.end(), [&](std::uint32_t w) { return vertices.count(w) != 0; })) ++degree[f];
      hole.open_faces.clear();
      for(const auto& f : degree)
        if(f.second == 1) {
          hole.open_faces.push_back(f.first);
          for(std::uint32_t w : f.first) grew |= vertices.insert(w).second;
        }
      if(!grew && drop_pinched && k_ == 2) grew = rim_parts().take_in_islands(hole, vertices, removed);
    }
    hole.k = k_;
    hole.vertices.assign(vertices.begin(), vertices.end());
    hole.kept.assign(kept.begin(), kept.end());
    return true;
  }

  // Whether the hole reaches the boundary of the sample: a vertex of the hole
  // has a truncated star and, when the boundary points are known, at least
  // half the hole's vertices are such points. A star is truncated at the
  // boundary (its cells outside left out) but also where the surface bends
  // back within a few spacings (a flange's edge, an ear's rim), seen
  // foreshortened from T_p. Measured on CGAL's meshes (10^4 points by area):
  // the regions at such bends of the elephant, the pipe and the diplodocus
  // have a quarter to two fifths of their vertices on an angular gap, and
  // were left unrepaired (partial); the rim of a punctured torus's hole, all.
  bool at_sample_boundary(const Hole& hole) const
  {
    if(!settings_.truncated) return false;
    if(std::none_of(hole.vertices.begin(), hole.vertices.end(),
                    [&](std::uint32_t v) { return (*settings_.truncated)[v] != 0; }))
      return false;
    if(!settings_.looks_like_boundary) return true;
    const auto on_gap = std::count_if(hole.vertices.begin(), hole.vertices.end(), settings_.looks_like_boundary);
    return 2 * std::size_t(on_gap) >= hole.vertices.size();
  }

  // Candidates from the stars: the most votes first, then the smallest circumradius.
  std::vector<Simplex_key> by_preference(std::vector<Simplex_key> candidates) const
  {
    std::vector<std::pair<std::pair<long, double>, std::size_t>> key;
    for(std::size_t i = 0; i < candidates.size(); ++i)
      key.push_back({{-long(votes(candidates[i])), circumradius(points_, candidates[i])}, i});
    std::sort(key.begin(), key.end());
    std::vector<Simplex_key> sorted;
    for(const auto& e : key) sorted.push_back(candidates[e.second]);
    return sorted;
  }

  // The new stars of the hole's vertices: the kept and chosen simplices at them.
  void apply(const Hole& hole, const std::vector<Simplex_key>& chosen, const std::set<Simplex_key>& removed,
             Region_repair& result) const
  {
    for(const Simplex_key& s : chosen) result.counts.added_simplices += removed.count(s) ? 0 : 1;
    const std::set<Simplex_key> chosen_set(chosen.begin(), chosen.end());
    for(const Simplex_key& s : removed) result.counts.removed_simplices += chosen_set.count(s) ? 0 : 1;
    result.stars.clear();
    for(std::uint32_t v : hole.vertices) result.stars.emplace_back(v, std::vector<std::uint32_t>());
    auto add = [&](const Simplex_key& s) {
      for(std::uint32_t v : s) {
        const auto at = std::lower_bound(hole.vertices.begin(), hole.vertices.end(), v);
        if(at != hole.vertices.end() && *at == v) {
          std::vector<std::uint32_t>& flat = result.stars[std::size_t(at - hole.vertices.begin())].second;
          flat.insert(flat.end(), s.begin(), s.end());
        }
      }
    };
    for(const Simplex_key& s : hole.kept) add(s);
    for(const Simplex_key& s : chosen) add(s);
    for(auto& e : result.stars) sort_flat_simplices(e.second, width_);
  }

  const Simplicial_complex_d::Point_cloud_d& points_;
  std::vector<std::vector<std::uint32_t>>& stars_;
  int k_;
  std::size_t width_;
  std::function<bool()> go_on_, may_retriangulate_;
  Repair_settings settings_;
  Star_reads* reads_ = nullptr;  // where the reads are noted, if anywhere
};

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_STAR_REPAIR_H
