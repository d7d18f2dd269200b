#pragma once
// Lagrange shape functions on the reference cells of CellType.hpp (Gmsh node ordering).
//
// Hot loops use the compile-time ShapeFunctions<T> (sizes known to the compiler) or, better,
// a Tabulation computed once per (cell type, quadrature rule). The run-time versions dispatch
// once per call and are for setup code (point location, output, tests).
//
// Layouts: N[a]; dN[a*dim + i] = dN_a/dxi_i; d2N[(a*dim + i)*dim + j] = d2N_a/dxi_i dxi_j.
#include <vector>

#include "core/fem/CellType.hpp"
#include "core/fem/Quadrature.hpp"

namespace fsci::core {

template <CellType T>
struct ShapeFunctions {
  static constexpr int num_nodes = cell_num_nodes(T);
  static constexpr int dim = cell_dim(T);
  static void values(const double* xi, double* N);
  static void gradients(const double* xi, double* dN);
  static void hessians(const double* xi, double* d2N);
};

void shape_values(CellType t, const double* xi, double* N);
void shape_gradients(CellType t, const double* xi, double* dN);
void shape_hessians(CellType t, const double* xi, double* d2N);

// Shape values and reference derivatives at every point of a rule, computed once.
struct Tabulation {
  CellType type = CellType::point1;
  int num_points = 0, num_nodes = 0, dim = 0;
  std::vector<double> xi;       // [q*dim + i]
  std::vector<double> weights;  // [q]
  std::vector<double> N;        // [q*num_nodes + a]
  std::vector<double> dN;       // [(q*num_nodes + a)*dim + i]
  std::vector<double> d2N;      // [((q*num_nodes + a)*dim + i)*dim + j]; filled when asked
  const double* values(int q) const { return N.data() + q * num_nodes; }
  const double* gradients(int q) const { return dN.data() + q * num_nodes * dim; }
  const double* hessians(int q) const { return d2N.data() + q * num_nodes * dim * dim; }
};
Tabulation tabulate(CellType t, const QuadratureRule& rule, bool with_hessians = false);
// Tabulation at arbitrary reference points (e.g. the points of a cut-cell rule).
Tabulation tabulate(CellType t, const std::vector<double>& xi, const std::vector<double>& w,
                    bool with_hessians = false);

}  // namespace fsci::core

#include "core/fem/ShapeFunctionsImpl.hpp"  // IWYU pragma: export
