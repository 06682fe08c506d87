// The manual's recipe for shorter builds: the tangential complex's heaviest
// templates instantiated in this one unit, `extern` in the others (the
// project defines CGAL_TANGENTIAL_COMPLEX_RECONSTRUCTION_INSTANCES_COMPILED).
#include <CGAL/Tangential_complex_reconstruction/Explicit_instantiations.h>
