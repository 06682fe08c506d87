// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lists of k-simplices stored flat: `width` = k + 1 sorted vertex ids a
// simplex, one simplex after the other, the list sorted lexicographically.
// Stars are kept this way: no allocation per simplex.

#ifndef CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_FLAT_SIMPLEX_LIST_H
#define CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_FLAT_SIMPLEX_LIST_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Tangential_complex_reconstruction {
namespace internal {

// A flat list seen as a range of simplices: each element is a pointer to
// the first of its `width` vertex ids.
class Flat_simplices
{
public:
  class iterator
  {
  public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = const std::uint32_t*;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = const std::uint32_t*;

    iterator(const std::uint32_t* at, std::size_t width) : at_(at), width_(width) {}
    const std::uint32_t* operator*() const { return at_; }
    iterator& operator++() { at_ += width_; return *this; }
    iterator operator++(int) { iterator old = *this; at_ += width_; return old; }
    bool operator==(const iterator& o) const { return at_ == o.at_; }
    bool operator!=(const iterator& o) const { return at_ != o.at_; }

  private:
    const std::uint32_t* at_;
    std::size_t width_;
  };

  Flat_simplices(const std::vector<std::uint32_t>& flat, std::size_t width)
    : begin_(flat.data()), size_(flat.size() / width), width_(width)
  {}

  iterator begin() const { return iterator(begin_, width_); }
  iterator end() const { return iterator(begin_ + size_ * width_, width_); }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::size_t width() const { return width_; }
  const std::uint32_t* operator[](std::size_t i) const { return begin_ + i * width_; }

private:
  const std::uint32_t* begin_;
  std::size_t size_, width_;
};

inline void sort_flat_simplices(std::vector<std::uint32_t>& flat, std::size_t width)
{
  const std::size_t n = flat.size() / width;
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::lexicographical_compare(flat.begin() + a * width, flat.begin() + (a + 1) * width,
                                        flat.begin() + b * width, flat.begin() + (b + 1) * width);
  });
  std::vector<std::uint32_t> sorted;
  sorted.reserve(flat.size());
  for(std::size_t i : order) sorted.insert(sorted.end(), flat.begin() + i * width, flat.begin() + (i + 1) * width);
  flat.swap(sorted);
}

// The end of the sorted list once repeated simplices are removed, as std::unique.
inline std::vector<std::uint32_t>::iterator unique_flat(std::vector<std::uint32_t>& flat, std::size_t width)
{
  std::size_t kept = 0;
  for(std::size_t i = 0; i < flat.size(); i += width) {
    if(kept > 0 && std::equal(flat.begin() + std::ptrdiff_t(i), flat.begin() + std::ptrdiff_t(i + width),
                              flat.begin() + std::ptrdiff_t(kept - width)))
      continue;
    std::copy(flat.begin() + std::ptrdiff_t(i), flat.begin() + std::ptrdiff_t(i + width), flat.begin() + std::ptrdiff_t(kept));
    kept += width;
  }
  return flat.begin() + std::ptrdiff_t(kept);
}

inline bool flat_contains(const std::vector<std::uint32_t>& flat, const std::uint32_t* simplex, std::size_t width)
{
  std::size_t lo = 0, hi = flat.size() / width;
  while(lo < hi) {
    std::size_t mid = (lo + hi) / 2;
    const std::uint32_t* s = flat.data() + mid * width;
    if(std::lexicographical_compare(s, s + width, simplex, simplex + width)) lo = mid + 1;
    else hi = mid;
  }
  return lo < flat.size() / width && std::equal(simplex, simplex + width, flat.data() + lo * width);
}

} // namespace internal
} // namespace Tangential_complex_reconstruction
} // namespace CGAL

#endif // CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INTERNAL_FLAT_SIMPLEX_LIST_H
