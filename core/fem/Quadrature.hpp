#pragma once
// Quadrature rules on the reference domains of CellType.hpp.
//
// `degree` is the exactness degree: lines, quadrilaterals and hexahedra use tensor Gauss-Legendre
// rules exact for every monomial of degree <= `degree` in each variable; triangles and
// tetrahedra use rules exact for all polynomials of total degree <= `degree`.
// Rules are built once and cached; the returned reference stays valid for the program's life.
#include <vector>

#include "core/fem/CellType.hpp"

namespace fsci::core {

struct QuadratureRule {
  Shape shape = Shape::point;
  int dim = 0;                  // reference dimension
  int degree = 0;               // exactness degree (see above)
  std::vector<double> points;   // dim coordinates per point, point-major
  std::vector<double> weights;  // sum = reference volume
  int size() const { return static_cast<int>(weights.size()); }
  const double* point(int q) const { return points.data() + q * dim; }
};

// The cheapest rule of this shape exact to at least `degree`. Throws std::invalid_argument
// above max_quadrature_degree(shape).
const QuadratureRule& quadrature(Shape shape, int degree);
inline const QuadratureRule& quadrature(CellType t, int degree) {
  return quadrature(cell_shape(t), degree);
}
int max_quadrature_degree(Shape shape);

// Gauss-Legendre points and weights on [-1, 1] with n points (exact to degree 2n-1).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w);

}  // namespace fsci::core
