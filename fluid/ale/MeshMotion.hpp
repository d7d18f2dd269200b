#pragma once
// Mesh motion of the ALE fluid: the interior nodes follow the interface nodes by
// pseudo-elasticity, a linear elastic pseudo-solid on the reference mesh whose local stiffness
// is scaled up near the interface and, optionally, in small cells:
//   E(x) ~ (h / dist(x, interface))^beta * (J_mean / J(x))^chi
// (distance-based stiffening as in solids4foam's and OpenFOAM's inverse-distance mesh motion;
// Jacobian-based stiffening: Stein, Tezduyar & Benney, "Mesh moving techniques for
// fluid-structure interactions with large displacements", J. Appl. Mech. 70, 2003).
//
// Why pseudo-elasticity and not harmonic extension: the components of a harmonic extension are
// independent, so a flag that swings sideways shears the thin cells along it without
// resistance; the pseudo-solid's shear and volumetric stiffness spread the motion over the
// domain. Why stiffening by distance by default (beta = 1, chi = 0): measured on the Turek-Hron
// channel with the flag bent like a cantilever (tests/fluid/ale/mesh_motion_test.cpp), the cells
// just above the flag's tip invert at a tip deflection of 6 cm with Jacobian-based stiffening
// (chi = 1; chi = 2: at 8 cm), because the tip's corner sees the flag move while the thin wake
// row behind it lags; stiffening by distance makes the cells around the whole flag move nearly
// rigidly with it and pushes the deformation out to the large cells near the walls: the
// smallest det J / det J_0 stays 0.46 at 8 cm (FSI2's amplitude) and 0.33 at 10 cm, on every
// mesh level. Why linear and on the reference mesh (total, not incremental): the matrix never
// changes, so it is factorized once per run and every coupling iteration costs one
// back-substitution; the map is reversible (a structure that comes back restores the original
// mesh, no drift over periods of oscillation). The fluid checks every cell after each solve
// (min_jacobian_ratio) and stops the step cleanly when one inverts.
//
// Boundary conditions: the interface nodes take the prescribed displacement; every other
// boundary node is fixed (channel walls, inflow, outflow, rigid obstacles).
//
// Calling order: MeshMotion mm(mesh, interface_nodes, params);  (assembles and factorizes)
//   per coupling iteration: mm.solve(interface_displacement, d);  then a quality check with
//   min_jacobian_ratio(mesh, d, &cell).
// Monolithic access: the matrix over the interior equations (interior_matrix) and its columns
// of the interface DOFs (interface_coupling): K_II d_I + K_IG d_G = 0.
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "core/fem/DofMap.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::fluid {

struct MeshMotionParams {
  double poisson = 0.3;              // nu of the pseudo-solid
  double distance_stiffening = 1.0;  // beta: stiffness ~ (h / distance to the interface)^beta
  double jacobian_stiffening = 0.0;  // chi: stiffness ~ (J_mean / J)^chi
};

class MeshMotion {
 public:
  MeshMotion(const core::Mesh& mesh, const std::vector<int>& interface_nodes,
             const MeshMotionParams& params);
  ~MeshMotion();
  MeshMotion(const MeshMotion&) = delete;
  MeshMotion& operator=(const MeshMotion&) = delete;

  // Displacement of every node (dim per node, node-major: d[node * dim + i]) for the interface
  // nodes' displacement (column k = interface node k, rows x, y, z).
  void solve(const Eigen::Matrix3Xd& interface_displacement, Eigen::VectorXd& d);

  int dim() const { return dim_; }
  const std::vector<int>& interface_nodes() const { return interface_nodes_; }
  // DOFs d[node * dim + i]; interior equations = the free DOFs.
  const core::DofMap& dofs() const { return dofs_; }
  const core::SparseMatrix& interior_matrix() const { return K_; }
  // Rows: interior equations; columns: interface DOFs k * dim + i.
  const Eigen::SparseMatrix<double>& interface_coupling() const { return K_ig_; }

 private:
  const core::Mesh& mesh_;
  int dim_;
  std::vector<int> interface_nodes_;
  core::DofMap dofs_;
  core::SparseMatrix K_;
  Eigen::SparseMatrix<double> K_ig_;
  std::unique_ptr<core::LinearSolver> solver_;
  Eigen::VectorXd rhs_, sol_;
};

// Smallest ratio det J(current) / det J(reference) over the nodes and quadrature points of all
// cells, with the current coordinates X + d (d as in MeshMotion::solve); <= 0 means a cell has
// inverted. `worst` receives (block, cell) of the minimum.
double min_jacobian_ratio(const core::Mesh& reference, const Eigen::VectorXd& d,
                          std::pair<int, int>* worst = nullptr);

}  // namespace fsci::fluid
