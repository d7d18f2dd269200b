#pragma once
// Finds the volume cell containing a physical point and its reference coordinates, so nodal
// fields can be evaluated anywhere (Cook's tip displacement, DFG point pressures, probes).
//
// Calling order: PointLocator loc(mesh); then any number of loc.locate(x) and loc.evaluate(...).
// The mesh must outlive the locator and keep its coordinates while it is used.
//
// Candidates come from a uniform bucket grid over the cells' bounding boxes (boxes are widened a
// little because curved quadratic cells may bulge past their nodes); each candidate is tested by
// a Newton inversion of its isoparametric map, so curved cells are handled exactly.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "core/mesh/Mesh.hpp"

namespace fsci::core {

struct PointLocation {
  int block = -1, cell = -1;
  std::array<double, 3> xi{};  // reference coordinates (unused ones 0)
};

class PointLocator {
 public:
  // `tolerance`: how far outside the reference cell (in reference units) still counts as inside,
  // so points on faces and nodes are found.
  explicit PointLocator(const Mesh& mesh, double tolerance = 1e-10);

  // x[0..dim-1] are used. Empty when no cell contains the point.
  std::optional<PointLocation> locate(const std::array<double, 3>& x) const;

  // Interpolates nodal values (values[node * components + c]) at a located point: out[c].
  void evaluate(const PointLocation& where, std::span<const double> values, int components,
                double* out) const;
  // locate + evaluate; empty when the point lies outside the mesh.
  std::optional<std::vector<double>> evaluate_at(const std::array<double, 3>& x,
                                                 std::span<const double> values,
                                                 int components) const;

  // Newton inversion of one cell's map: true and xi when x lies in the cell (within tolerance).
  bool inverse_map(int block, int cell, const std::array<double, 3>& x,
                   std::array<double, 3>& xi) const;

 private:
  const Mesh& mesh_;
  double tolerance_;
  int dim_;
  std::array<double, 3> lo_{}, width_{};
  std::array<int, 3> nb_{1, 1, 1};
  std::vector<int> cell_start_;                   // per block: global index of its first cell
  std::vector<int> bucket_start_, bucket_cells_;  // CSR: bucket -> global cell ids
  std::vector<double> boxes_;                     // per global cell: lo[3], hi[3]

  int bucket_index(int i, int j, int k) const { return i + nb_[0] * (j + nb_[1] * k); }
};

}  // namespace fsci::core
