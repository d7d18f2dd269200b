#pragma once
// Dirichlet-Neumann coupling of a structure and a fluid: a fixed-point iteration on the
// structure's interface displacement d (serial) or on (d, f) with the interface forces f
// (parallel), accelerated by one of the schemes of coupling/acceleration/.
//
//   serial   (Gauss-Seidel):  f~ = F(d_k)  fluid with the interface at d_k (Dirichlet data)
//                             d~ = S(f~)   structure under the fluid's forces (Neumann data)
//                             r  = d~ - d_k,        d_k+1 = accelerate(d~, r)
//   parallel (Jacobi):        f~ = F(d_k), d~ = S(f_k) from the same iterate (the two solves are
//                             independent: preCICE's parallel-implicit coupling)
//                             r  = (d~, f~) - (d_k, f_k), (d, f)_k+1 = accelerate((d~, f~), r)
// Displacements and velocities go from the structure's interface nodes to the fluid's by the
// consistent mapping M, forces back by its transpose (coupling/mapping/InterfaceMapping.hpp).
// The fluid gets the positions X_f + M d and the velocities M v, v the structure's interface
// velocities of its last solve (of the predictor in the first iteration); at convergence these
// are the structure's velocities of the converged displacement. An ALE fluid may instead take
// the grid velocity of its interface nodes (fluid.ale.interface_velocity).
//
// Convergence: |r| <= tolerance |x~| (each block on its own in the parallel scheme) or
// |r| <= absolute_tolerance. The step fails, keeping the last accepted state, when a field
// solve fails, when max_iterations pass, or when the residual grows by divergence_factor over
// the first one (or stops being finite): the message then names the added-mass effect as the
// likely cause and Aitken, IQN-ILS or the monolithic algorithm as the remedies.
//
// State kept between steps (and in checkpoints): the predictor's history of converged
// interface values and the acceleration's (omega, IQN columns, IMVJ Jacobian).
#include <memory>

#include "core/field/Field.hpp"
#include "coupling/CouplingAlgorithm.hpp"
#include "coupling/CouplingParams.hpp"
#include "coupling/mapping/InterfaceMapping.hpp"
#include "coupling/predictor/Predictor.hpp"

namespace fsci::coupling {

class DirichletNeumann final : public CouplingAlgorithm {
 public:
  // map: consistent from the structure's interface (source) to the fluid's (target).
  DirichletNeumann(core::Field& structure, core::Field& fluid, const CouplingParams& params,
                   InterfaceMapping map, int dim);
  std::string name() const override;
  void initialize(double t_start) override;
  CouplingReport solve_step(double t_new, double dt) override;
  void commit_step() override;
  void reject_step() override;
  void save(core::Checkpoint& cp) const override;
  void load(const core::Checkpoint& cp) override;

 private:
  core::Field& structure_;
  core::Field& fluid_;
  CouplingParams p_;
  InterfaceMapping map_;
  int dim_;
  int ns_ = 0;  // structure interface nodes
  std::unique_ptr<Acceleration> acc_;
  Predictor predictor_, velocity_predictor_;
  Eigen::Matrix3Xd Xs_, Xf_;  // reference positions of the interface nodes
  double t_new_ = 0;
  Eigen::VectorXd x_final_, v_final_;
  core::InterfaceData fluid_in_, fluid_out_, structure_in_, structure_out_;

  bool parallel() const { return p_.scheme == PartitionedScheme::parallel; }
  // One evaluation of the fixed-point map from (d, f, v); false with report.failure set when a
  // field fails. Outputs x~ (d~ or (d~, f~)) and the structure's velocities.
  bool evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& xt,
                Eigen::VectorXd& vt, CouplingReport& report, int iteration);
  std::string divergence_message(int iteration, double first, double last,
                                 const std::string& field_failure) const;
  Eigen::VectorXd pack(const Eigen::Matrix3Xd& m) const;
  Eigen::Matrix3Xd unpack(const Eigen::VectorXd& v, Eigen::Index offset) const;
};

}  // namespace fsci::coupling
