#pragma once
// The quadrature of every cell the interface passes through, as the fluid kernels consume it:
// tabulations of the velocity and pressure shape functions at the points of the cell's fluid
// part (fluid/cut/CutQuadrature.hpp) and at its boundary-cell points, rebuilt after every cut and
// kept until the next one (the Newton iterations of a step reuse them).
//
// Calling order: after CutMesh::cut(), rules.build(cut_mesh, tech, params); then find(cell).
#include <span>
#include <vector>

#include "core/fem/ShapeFunctions.hpp"
#include "fluid/FluidParams.hpp"
#include "fluid/cut/CutMesh.hpp"
#include "fluid/cut/CutQuadrature.hpp"
#include "fluid/xfem/XfemParams.hpp"

namespace fsci::fluid::xfem {

struct CutCellRule {
  int cell = -1;                  // global cell id
  core::Tabulation u, p;          // fluid part: velocity (with Hessians) and pressure shapes
  cut::CutBoundaryRule boundary;  // interface points of the cell
  core::Tabulation ub, pb;        // velocity and pressure shapes at the interface points
  double h = 0;                   // cell size |K|^(1/d) (the whole cell)
  double fluid_fraction = 1;      // |fluid part| / |K|
};

class CutCellRules {
 public:
  void build(const cut::CutMesh& cm, ElementTechnology tech, const EmbeddedParams& params);
  const CutCellRule* find(int cell) const;
  std::span<const CutCellRule> rules() const { return rules_; }

 private:
  std::vector<CutCellRule> rules_;  // sorted by cell
};

// Vertex coordinates (3 per vertex) of a cell of the mesh.
std::vector<double> cell_vertices(const core::Mesh& mesh, int block, int cell);

}  // namespace fsci::fluid::xfem
