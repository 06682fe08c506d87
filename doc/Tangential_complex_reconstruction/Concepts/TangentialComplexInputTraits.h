/*!
\ingroup PkgTangentialComplexReconstructionConcepts
\cgalConcept

The concept `TangentialComplexInputTraits` (named for what it is: the traits
of the input, not of the geometry) describes what
`CGAL::Tangential_complex_reconstruction::Tangential_complex` and
`CGAL::Tangential_complex_reconstruction::reconstruct_with_tangential_complex()`
need from their `Traits` parameter: the type of the input points, the type of
the tangent vectors given through the named parameter `tangent_space_map`,
and access to the Cartesian coordinates of both.

The traits are used only to read the input: the points are copied once into a
`CGAL::Simplicial_complex_d::Point_cloud_d` (rows of `double`), and all the
geometry, in R<sup>D</sup> and in the `k`-dimensional tangent spaces, is
computed by the package with kernels of its own choice (the `k`-dimensional
stars use `CGAL::Epick_d<CGAL::Dimension_tag<k>>` for `k` up to 4 and
`CGAL::Epick_d<CGAL::Dynamic_dimension_tag>` above: the choice follows `k`,
which is known only at run time, not the traits). In particular the
dimension of the traits is the ambient dimension `D`, not the intrinsic
dimension `k`.

The traits class must be default constructible.

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Epick_d<CGAL::Dynamic_dimension_tag>`}
\cgalHasModels{`CGAL::Epick_d<CGAL::Dimension_tag<D>>`}
\cgalHasModelsEnd
*/
class TangentialComplexInputTraits
{
public:
  /// \name Types
  /// @{

  /*!
  The type of the input points: a point of R<sup>D</sup> with Cartesian
  coordinates convertible to `double`. All the points given to one
  tangential complex must have the same dimension.
  */
  typedef unspecified_type Point_d;

  /*!
  The type of the vectors that span a tangent space given with the named
  parameter `tangent_space_map` (the value type of the ranges the property map
  returns). It is needed only when that parameter is used.
  */
  typedef unspecified_type Vector_d;

  /*!
  A functor that gives the Cartesian coordinates of a `Point_d` and of a
  `Vector_d` as a range of `double`:
  - `Construct_cartesian_const_iterator_d::operator()(const Point_d& p)` returns
    an iterator to the first coordinate of `p`, and
    `Construct_cartesian_const_iterator_d::operator()(const Point_d& p, int)`
    its past-the-end iterator;
  - the same two operators for a `Vector_d`, when `tangent_space_map` is used.

  The iterators are input iterators whose value type is convertible to `double`.
  */
  typedef unspecified_type Construct_cartesian_const_iterator_d;

  /*!
  A functor that makes a `Vector_d` from a range of `double`:
  `Construct_vector_d::operator()(const double* first, const double* last)`.
  It is needed only by `Tangential_complex::write_tangent_spaces()`.
  */
  typedef unspecified_type Construct_vector_d;

  /// @}

  /// \name Operations
  /// @{

  /// Returns the coordinate iterator functor.
  Construct_cartesian_const_iterator_d construct_cartesian_const_iterator_d_object() const;

  /// Returns the vector construction functor.
  Construct_vector_d construct_vector_d_object() const;

  /// @}
};
