/*!
\ingroup PkgWitnessComplexConcepts
\cgalConcept

The concept `WitnessComplexTraits` describes what the witness complexes and
the landmark selection of the package need from the space the points live
in: only distances between points, given by index. Witness complexes compare
distances and nothing else, so any metric space will do; a function of the
distance that keeps its order (such as the squared Euclidean distance) gives
the same complexes, but the insertion radii are then in its units.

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
};
