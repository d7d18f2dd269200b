#pragma once
// Static condensation of the dual multipliers in one semi-smooth Newton iteration (Popp et al.
// 2009, 2010; Hueber & Wohlmuth 2005). With D diagonal, the normal component of the slave
// node's equilibrium rows gives its multiplier explicitly,
//   z_j = -(rho_j + s_j . dx) / (w D_j),  rho_j = n_f . r_j / |n_f|^2,  s_j = n_f . J_j / |n_f|^2
// (n_f: the node's normal on its free components, J_j its rows of the tangent with the contact
// stiffness, w the time integrator's weight), so for every active slave node j
//   master rows l  +=  (M_jl / D_j) n_j  (rho_j, s_j)      (the contact force -w M^T z),
//   slave row 0     =  scale_j (G_j, dG_j/dd)              (the weighted gap constraint, eq. 77),
//   slave rows 1..  =  u_m . (r_j, J_j)                    (no tangential traction, eq. 78-79),
// u_m an orthonormal basis of the free components orthogonal to n_f; "row 0" is the row of the
// component n_f is closest to, so every replaced row keeps a dominant diagonal. The system then
// holds displacements only; it is not symmetric (the gap rows are not the transpose of the force
// columns). Inactive nodes keep their rows (z_j = 0, eq. 76).
//
// The row operations run column by column over the compressed columns of J that hold slave
// rows (found once per pattern), with a dense row -> position map per column: no row index,
// no per-entry search.
//
// Calling order: per pattern prepare(J, slave equation mask); per iteration fill the nodes,
// apply(nodes, r, J); after every change dx of the iterate, accumulate s_dot(node, dx).
#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "core/la/SparseMatrix.hpp"

namespace fsci::contact {

struct CondensedNode {
  int nfree = 0;
  int eq[3] = {-1, -1, -1}, dof[3] = {-1, -1, -1};  // the free components
  double nf[3] = {0, 0, 0}, nf2 = 0;                // normal on the free components, |n_f|^2
  double u[2][3] = {{0, 0, 0}, {0, 0, 0}};          // tangential basis (free components)
  double wD = 0;                                    // w D_j
  double G = 0;                                     // weighted gap
  double scale = 1;                                 // of the gap row (set by apply)
  std::vector<std::pair<int, double>> gap_row;      // (column equation, dG/dd)
  std::vector<std::pair<int, int>> master_dofs;     // (master DOF, equation) ...
  std::vector<double> master_coef;                  // ... and (M_jl / D_j) n_j[c]
  // Results of apply(), for the recovery of z_j:
  double rho = 0;
  std::vector<std::pair<int, double>> s;  // (column equation, value)
  int pair = -1, node = -1;               // who this is (for the caller)
  // Fills nfree, eq, dof, nf, nf2, u from the node's DOFs and normal; false if the normal has
  // (almost) no component on the free DOFs (the node cannot carry a contact force).
  bool set_free_basis(const int dofs[3], const int eqs[3], const Eigen::Vector3d& n, int dim);
};

class Condensation {
 public:
  // Columns of J that hold rows of slave equations (slave_eq[eq] != 0); once per pattern.
  void prepare(const core::SparseMatrix& J, const std::vector<char>& slave_eq);
  std::uint64_t pattern_id() const { return pattern_id_; }
  // r over all DOFs, J over equations (may be null: residual only).
  void apply(std::vector<CondensedNode>& nodes, Eigen::VectorXd& r, core::SparseMatrix* J);
  // s_j . dx for an increment dx over all DOFs: z_j = -(rho_j + s_j . dx_total) / (w D_j).
  static double s_dot(const CondensedNode& n, const Eigen::VectorXd& dx,
                      const std::vector<int>& eq_to_dof);

 private:
  std::uint64_t pattern_id_ = 0;
  std::vector<int> columns_;
  std::vector<int> owner_;    // per equation: node index * 4 + free-component slot, or -1
  std::vector<int64_t> pos_;  // per equation: position in the current column, or -1
};

}  // namespace fsci::contact
