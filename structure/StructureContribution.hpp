#pragma once
// Additional terms that enter the structure's Newton loop next to the internal forces
// (contact, later springs or penalties), registered with StructureField::add_contribution().
//
// Calling order, driven by the field:
//   extend_pattern(b, dofs)         when the tangent pattern is (re)built; add the couplings
//                                   the term creates (equation numbers, dofs.equation(dof))
//   begin_step(state)               once per time step, before the first iteration
//   evaluate(state, f, K, k_scale)  every Newton iteration, at the current displacement:
//                                   add the term's force (same sign as the internal force,
//                                   i.e. it enters the residual with +) into f over all DOFs,
//                                   and k_scale * d(force)/d(displacement) into K over
//                                   equations, if K is not null
//   after_iteration(state)          after each Newton update; return true if the term changed
//                                   (e.g. the active set), which forbids convergence now
//   needs_new_pattern()             polled before each iteration; true makes the field rebuild
//                                   the pattern (extend_pattern is called again) and the linear
//                                   solver redo its symbolic analysis
//   symmetric()                     whether the term keeps a symmetric tangent symmetric
#include <Eigen/Dense>

#include "core/fem/DofMap.hpp"
#include "core/la/SparseMatrix.hpp"
#include "core/mesh/Mesh.hpp"

namespace fsci::structure {

// What a contribution sees of the field's state. Vectors are over all DOFs
// (dofs.dof(0, node, component)).
struct StructureState {
  const core::Mesh& mesh;  // all bodies, reference coordinates
  const core::DofMap& dofs;
  const Eigen::VectorXd& displacement;
  const Eigen::VectorXd& velocity;
  double time = 0.0;
  int dim = 2;
};

class StructureContribution {
 public:
  virtual ~StructureContribution() = default;
  virtual void extend_pattern(core::SparsityBuilder& pattern, const core::DofMap& dofs) = 0;
  virtual void begin_step(const StructureState& /*state*/) {}
  virtual void evaluate(const StructureState& state, Eigen::VectorXd& force, core::SparseMatrix* K,
                        double k_scale) = 0;
  virtual bool after_iteration(const StructureState& /*state*/) { return false; }
  virtual bool needs_new_pattern() const { return false; }
  virtual bool symmetric() const { return true; }
};

}  // namespace fsci::structure
