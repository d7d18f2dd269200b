#pragma once
// The element loops of the XFEM fluid, in the generic cell loop (core/fem/CellLoop.hpp) with
// per-cell rules: the Navier-Stokes kernel (fluid/NavierStokesElement.hpp) on every cell that
// holds fluid — with the cell's Gauss rule when it is whole, with the points
// of its fluid part when it is cut (fluid/xfem/CutCellRules.hpp): one kernel for both —, the
// embedded Dirichlet condition on the interface points (stress-based multiplier or Nitsche), and
// the ghost penalty on the faces of cut cells. Residuals and Jacobians over free equations;
// fictitious cells are not visited and the DOFs of nodes without fluid have no equation.
//
// Calling order:
//   XfemAssembler as(mesh, dofs, tech, degree, params);       // tabulations of whole cells
//   after every cut: as.set_cut(cut_data)                      // not owned; valid until next
//   as.pattern(K)  (when the active set changed);  as.assemble(kp, state, &K, &r)
//   as.interface_tractions(kp, state, t)  (forces on the structure, after a solve)
#include <Eigen/Dense>
#include <map>
#include <vector>

#include "core/expr/Expression.hpp"
#include "core/fem/DofMap.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/mesh/Mesh.hpp"
#include "fluid/FluidParams.hpp"
#include "fluid/cut/CutMesh.hpp"
#include "fluid/xfem/CutCellRules.hpp"
#include "fluid/xfem/InteriorFaces.hpp"
#include "fluid/xfem/StressMultiplier.hpp"
#include "fluid/xfem/XfemParams.hpp"

namespace fsci::fluid::xfem {

// What a cut provides to the loops (owned by the field, rebuilt after every cut).
struct CutData {
  const cut::CutMesh* cut = nullptr;
  const CutCellRules* rules = nullptr;
  const std::vector<StressPatch>* patches = nullptr;  // multiplier only
  const std::vector<int>* ghost_faces = nullptr;      // indices into the interior faces
  // Dirichlet velocity at every interface point, per rule (3 per point).
  const StressMultiplier::PointValues* g = nullptr;
};

class XfemAssembler {
 public:
  struct State {
    const Eigen::VectorXd* x = nullptr;     // all DOFs
    const Eigen::VectorXd* hist = nullptr;  // all DOFs (nullptr: stationary)
    double time = 0.0;
    const std::vector<core::Expression>* body = nullptr;
  };

  XfemAssembler(const core::Mesh& mesh, const core::DofMap& dofs, ElementTechnology tech,
                int quadrature_degree, const EmbeddedParams& params);

  const std::vector<InteriorFace>& faces() const { return faces_; }
  const std::vector<std::vector<int>>& cell_faces() const { return cell_faces_; }
  // Also lists, per block, the cells with fluid and those the interface passes through.
  void set_cut(const CutData& d);

  // Pattern of the free equations: cells with fluid, ghost-penalty faces, multiplier patches.
  void pattern(core::SparseMatrix& K) const;
  void assemble(const KernelParams& kp, const State& s, core::SparseMatrix* K, Eigen::VectorXd* r);

  // Force per area of the fluid on the structure at every interface point, per rule (3 per
  // point): n^s . sigma (multiplier) or -t_h (Nitsche), at the state s.
  void interface_tractions(const KernelParams& kp, const State& s,
                           std::vector<std::vector<double>>& t);

  // Integral of div u_h over the fluid (mass defect) and of the pressure shape functions.
  double divergence_integral(const Eigen::VectorXd& x) const;

  int quadrature_degree() const { return degree_; }
  const std::vector<core::Tabulation>& whole_velocity() const { return tab_u_; }

 private:
  const core::Mesh& mesh_;
  const core::DofMap& dofs_;
  ElementTechnology tech_;
  EmbeddedParams params_;
  int degree_ = 0;
  std::vector<int> block_start_;
  std::vector<core::Tabulation> tab_u_, tab_p_;  // whole-cell rules per block
  std::vector<InteriorFace> faces_;
  std::vector<std::vector<int>> cell_faces_;
  struct FacePoints {
    int nq = 0;
    std::vector<double> xi0, xi1, ds;
    double h = 0;
  };
  std::map<int, FacePoints> face_points_;  // ghost-penalty faces met so far (fixed mesh)
  StressMultiplier multiplier_;
  CutData cut_;
  // Per block, local cell indices (set_cut): cells holding fluid; cut cells with interface points.
  std::vector<std::vector<int>> fluid_cells_, boundary_cells_;

  const FacePoints& face_points(int f);
  template <core::CellType TU, core::CellType TP>
  void volume_loop(int block, const KernelParams& kp, const State& s, core::SparseMatrix* K,
                   Eigen::VectorXd* r) const;
  template <core::CellType TU, core::CellType TP>
  void nitsche_loop(int block, const KernelParams& kp, const State& s, core::SparseMatrix* K,
                    Eigen::VectorXd* r, std::vector<std::vector<double>>* tractions) const;
  template <core::CellType TU, core::CellType TP>
  void ghost_loop(const KernelParams& kp, const State& s, core::SparseMatrix* K,
                  Eigen::VectorXd* r);
};

}  // namespace fsci::fluid::xfem
