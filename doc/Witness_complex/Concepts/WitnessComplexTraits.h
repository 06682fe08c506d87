/*!
\ingroup PkgWitnessComplexConcepts
\cgalConcept

The concept `WitnessComplexTraits` describes what the witness complexes and
the landmark selection of the package need from the space the points live
in: only distances between points, given by index. Witness complexes compare
distances and nothing else, so any metric space will do. Landmark selection
and the nearest-landmark lists skip far-away witnesses with the triangle
inequality; a dissimilarity without it (such as the squared Euclidean
distance) must say so through `satisfies_triangle_inequality()`, and then
gives the same complexes as the distance whose order it keeps, at the cost
of evaluating every distance.

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Witness_complex::Euclidean_metric`}
\cgalHasModels{`CGAL::Witness_complex::Distance_matrix_metric`}
\cgalHasModels{`CGAL::Witness_complex::Distance_function_metric<DistanceFunction>`}
\cgalHasModelsEnd
*/
class WitnessComplexTraits
{
public:
  /// Number of points; they are `0, ..., number_of_points() - 1`.
  std::size_t number_of_points() const;

  /// The distance between points `i` and `j`: non-negative, symmetric, 0 when `i == j`.
  double distance(std::size_t i, std::size_t j) const;

  /// Optional: whether `distance()` satisfies the triangle inequality; a
  /// model without this member is taken to be a metric.
  bool satisfies_triangle_inequality() const;
};
