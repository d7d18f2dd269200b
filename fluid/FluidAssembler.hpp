#pragma once
// The fluid's kernels in the generic cell loop (core/fem/CellLoop.hpp): the stateless kernels
// (NavierStokesElement, TractionFace) with tabulations cached per block, the cell loop gathering
// element values from the global state and scattering the results. It owns no state of the flow:
// the field passes the state each time.
//
// Calling order:
//   FluidAssembler as(mesh, dofs, technology, quadrature_degree);   // tabulations built here
//   as.set_condensation(&sc);                             // optional (StaticCondensation.hpp)
//   as.assemble(params, state, K, r);                     // free equations only (Newton)
//   as.add_traction(face_set, h, t, r.data(), nullptr);   // Neumann data
//   as.cell_residuals(params, state, cells, r_all);       // all DOFs (reaction forces)
//   as.cell_jacobians(...), as.cell_shape_derivatives(...) // monolithic coupling
//
// Supported cells: stabilized tri3, tri6, quad4, quad9, tet4, tet10, hex8, hex27 (equal order);
// taylor-hood tri6/tri3, quad9/quad4, tet10/tet4, hex27/hex8.
#include <Eigen/Dense>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/expr/Expression.hpp"
#include "core/fem/CellLoop.hpp"
#include "core/fem/DofMap.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/la/MatrixBlock.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/mesh/Mesh.hpp"
#include "fluid/CellBlocks.hpp"
#include "fluid/FluidParams.hpp"

namespace fsci::fluid {

// The pressure cell type that goes with a velocity cell type.
core::CellType pressure_cell_type(ElementTechnology tech, core::CellType velocity);
// Whether the technology supports the cell type (and why not, for error messages).
bool supports_cell_type(ElementTechnology tech, core::CellType t, std::string* why = nullptr);

class StaticCondensation;

class FluidAssembler {
 public:
  struct State {
    const Eigen::VectorXd* x = nullptr;     // all DOFs (velocity and pressure)
    const Eigen::VectorXd* hist = nullptr;  // all DOFs; velocity entries = h (nullptr: zero)
    // ALE: all DOFs; velocity entries = grid velocity w (nullptr: fixed mesh).
    const Eigen::VectorXd* grid_velocity = nullptr;
    double time = 0.0;                                    // for the body force
    const std::vector<core::Expression>* body = nullptr;  // D components, or nullptr
  };

  FluidAssembler(const core::Mesh& mesh, const core::DofMap& dofs, ElementTechnology tech,
                 int quadrature_degree);

  // K over free equations (pattern from core::build_pattern, core/fem/CellPattern.hpp; the field's
  // matrix or its block of a global one; empty: residual only), r over free equations. Both are
  // added to.
  void assemble(const KernelParams& kp, const State& s, const core::MatrixBlock& K,
                Eigen::Ref<Eigen::VectorXd> r) const;
  // Element residuals of the listed cells (block, cell), added into r_all indexed by global DOF.
  void cell_residuals(const KernelParams& kp, const State& s,
                      const std::vector<std::pair<int, int>>& cells, Eigen::VectorXd& r_all) const;
  // -(v, h) over the faces; h = value (D expressions of x, y, z, t) at time t. Into r_eq (by
  // equation) and/or r_all (by global DOF); either may be null.
  void add_traction(const core::CellBlock& faces, const std::vector<core::Expression>& value,
                    double t, double* r_eq, double* r_all) const;

  // Integral of div u_h over the mesh, i.e. the net outflow of the discrete velocity in x.
  double divergence_integral(const Eigen::VectorXd& x) const;
  // Integral of every pressure shape function, added into w_all indexed by global DOF.
  void add_pressure_integrals(Eigen::VectorXd& w_all) const;

  // Monolithic coupling (CellBlocks.hpp). The element Jacobians dR_e/dx_e of the listed cells,
  // rows and columns the cell's global DOFs (all of them, constrained ones included).
  void cell_jacobians(const KernelParams& kp, const State& s,
                      const std::vector<std::pair<int, int>>& cells, CellBlocks& out) const;
  // Shape derivatives of every cell: dR_e / d(node displacement), columns node * D + i, by
  // central differences of the element kernel (steps 1e-6 x the cell size). Moving a node
  // moves the current coordinates and, on a moving mesh, the node's grid velocity by
  // grid_factor times the displacement (w = alpha0 d - h). Traction faces are not
  // differentiated (their nodes do not move under the mesh motion).
  void cell_shape_derivatives(const KernelParams& kp, const State& s, double grid_factor,
                              CellBlocks& out) const;

  int quadrature_degree() const { return degree_; }
  // Condense the cell-interior DOFs in assemble() (nullptr: off). Not owned.
  void set_condensation(StaticCondensation* sc) { condensation_ = sc; }

 private:
  struct BlockTab {
    core::Tabulation u, p;
  };
  const core::Mesh& mesh_;
  const core::DofMap& dofs_;
  ElementTechnology tech_;
  int degree_ = 0;
  std::vector<BlockTab> tabs_;                            // per mesh block
  std::map<core::CellType, core::Tabulation> face_tabs_;  // per face cell type
  StaticCondensation* condensation_ = nullptr;

  // The Navier-Stokes kernel of one block in the generic cell loop (subset empty: all cells);
  // post(cell, Re, Ke) (the core::Cell: index, DOFs) runs between the kernel and the scatter into
  // target.
  template <core::CellType TU, core::CellType TP, class Post>
  void loop(int block, const KernelParams& kp, const State& s, std::span<const int> subset,
            const core::CellTarget& target, Post&& post) const;
  template <core::CellType TU, core::CellType TP>
  void shape_loop(int block, const KernelParams& kp, const State& s, double grid_factor,
                  CellBlocks& out) const;
  template <core::CellType TF, int D>
  void traction_loop(const core::CellBlock& faces, const std::vector<core::Expression>& value,
                     double t, const core::CellTarget& target) const;
};

}  // namespace fsci::fluid
