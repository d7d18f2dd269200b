#pragma once
// The mortar integrals of a whole contact pair (a slave surface against a master surface or a
// rigid plane), in two passes per Newton iteration:
//   values(in, out)            every slave element against its search candidates in double
//                              arithmetic: D_j, weighted gaps G_j and M_jl per slave node;
//   linearize(in, select, J, out)  the elements with select[e] true again, with derivatives
//                              (2D: Dual arithmetic; 3D: linearize_pair_3d, Dual numbers only
//                              for the per-element and per-pair quantities):
//                              the gap derivatives dG_j (kept per node for the constraint rows)
//                              and the contact stiffness
//                                d/dd [ z_j D_j n_j ] (slave rows),  -d/dd [ z_j M_jl n_j ]
//                              (master rows), weighted by `weight`, added into J, including the
//                              nodal normals' derivatives (chain rule through NodalNormals).
// One virtual call per pair and pass; the loops inside are templated on the face types.
#include <Eigen/Dense>
#include <memory>
#include <utility>
#include <vector>

#include "contact/ContactSurface.hpp"
#include "contact/MortarPair.hpp"
#include "contact/NodalNormals.hpp"
#include "core/fem/DofMap.hpp"
#include "core/la/SparseMatrix.hpp"

namespace fsci::contact {

struct RigidPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  // unit, out of the obstacle
};

struct IntegrationInput {
  const ContactSurface* slave = nullptr;
  const NodalNormals* normals = nullptr;   // slave nodal normals (not used against a plane)
  const ContactSurface* master = nullptr;  // nullptr: rigid plane
  const RigidPlane* plane = nullptr;
  // Search candidates: master faces cand_master[cand_offsets[s] .. cand_offsets[s+1]) per
  // slave face s (not used against a plane).
  const std::vector<int>* cand_offsets = nullptr;
  const std::vector<int>* cand_master = nullptr;
  MortarOptions options;
};

// Per slave node (local numbering), the results of one evaluation.
struct MortarNodeData {
  std::vector<double> D, G;                             // lumped D_j and weighted gap
  std::vector<std::vector<std::pair<int, double>>> M;   // (master local node, M_jl)
  std::vector<std::vector<std::pair<int, double>>> dG;  // (global DOF, dG_j/dd), merged
  void reset(int num_slave_nodes);
};

struct LinearizationInput {
  const core::DofMap* dofs = nullptr;
  const std::vector<double>* z = nullptr;                         // multipliers per slave node
  const std::vector<Eigen::Vector3d>* force_normal = nullptr;     // n_j of the contact force
  const std::vector<Eigen::Matrix3d>* force_normal_dn = nullptr;  // NodalNormals::dn or null
  double weight = 1.0;
};

class MortarIntegrator {
 public:
  virtual ~MortarIntegrator() = default;
  virtual void values(const IntegrationInput& in, MortarNodeData& out) = 0;
  // `select` per slave face. J may be null (gap derivatives only). Uses out.D and out.M of the
  // values pass (the totals the normals' chain-rule terms need).
  virtual void linearize(const IntegrationInput& in, const LinearizationInput& lin,
                         const std::vector<char>& select, core::SparseMatrix* J,
                         MortarNodeData& out) = 0;
};

// For a slave face type against a master face type; master point1 = a rigid plane.
std::unique_ptr<MortarIntegrator> make_mortar_integrator(core::CellType slave,
                                                         core::CellType master);

}  // namespace fsci::contact
