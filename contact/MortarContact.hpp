#pragma once
// Frictionless dual mortar contact as a term of the structure's Newton loop
// (core::NewtonContribution): the paper's section 4 and Algorithm 1. For every slave/master
// pair (ContactPair) each iteration
//   searches (bounding-volume tree) and computes the slave nodal normals at the current
//   configuration, integrates D, M and the weighted gaps (MortarIntegrator, values pass),
//   updates the active set A = {j : z_j - c_n g_j > 0} from the multipliers of the last
//   increment (the semi-smooth Newton step of eq. 80),
//   linearizes exactly (Dual numbers) where a multiplier is nonzero or a node is active, adds
//   the contact stiffness to J, and condenses the multipliers (Condensation.hpp): the field
//   solves for displacements only; recover() computes z from the increment.
// The tangent is not symmetric (symmetric() = false: the field picks UMFPACK).
//
// Calling order: the field's (core/nonlinear/NewtonContribution.hpp). A predictor's evaluation
// (ctx.iteration < 0, the field's linearized response to prescribed increments) gets no contact
// term and its increment moves no multiplier: the predictor sees the bodies alone, the first
// Newton iteration then finds the active set from the committed multipliers. Results of the last
// evaluation (monitor, output) are the state after the last converged step once committed.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "contact/Condensation.hpp"
#include "contact/ContactPair.hpp"
#include "contact/ContactParams.hpp"
#include "core/nonlinear/NewtonContribution.hpp"

namespace fsci::contact {

class MortarContact final : public core::NewtonContribution {
 public:
  explicit MortarContact(ContactParams params);
  ~MortarContact() override;

  std::string name() const override { return "contact"; }
  void extend_pattern(core::SparsityBuilder& pattern, const core::NewtonContext& ctx) override;
  void begin_step(const core::NewtonContext& ctx) override;
  bool needs_new_pattern(const core::NewtonContext& ctx) override;
  void evaluate(const core::NewtonContext& ctx, Eigen::VectorXd& r, core::SparseMatrix* J) override;
  bool discrete_state_changed() const override { return changed_; }
  void recover(const core::NewtonContext& ctx, const Eigen::VectorXd& dx) override;
  void commit(const core::NewtonContext& ctx) override;
  void reject() override;
  void save(core::Checkpoint& cp, const std::string& prefix) const override;
  void load(const core::Checkpoint& cp, const std::string& prefix) override;
  bool symmetric() const override { return false; }
  int num_unknowns() const override;
  double unknowns_increment_norm() const override { return dz_norm_; }
  double unknowns_norm() const override;
  std::vector<std::string> monitor_columns() const override;
  void monitor(std::map<std::string, double>& row) const override;
  void output_fields(const core::NewtonContext& ctx,
                     std::vector<core::OutputField>& point_data) const override;

  // ---- inspection (tests, diagnostics), state of the last evaluation ----
  int num_pairs() const { return static_cast<int>(pairs_.size()); }
  const ContactPair& pair(int i) const { return pairs_[i]; }
  int active_nodes() const;
  // Sum over slave nodes of z_j D_j n_j: minus the force the obstacles exert on the slaves.
  Eigen::Vector3d contact_force() const;
  double max_penetration() const;  // max over eligible slave nodes of -g_j (>= 0)
  double max_contact_pressure() const;
  int pattern_rebuilds() const { return pattern_rebuilds_; }
  const ContactParams& params() const { return params_; }

  // CPU time of the calling thread spent in each part since construction (bench/bench_contact):
  // geometry = current positions and nodal normals, search = boxes and the bounding-volume tree,
  // integrate = mortar values (D, M, gaps) and the active set, linearize = the Dual-number pass
  // into J, condense = the condensation data, the row operations and the multipliers' recovery.
  struct Timings {
    double geometry = 0, search = 0, integrate = 0, linearize = 0, condense = 0;
    int evaluations = 0, tangent_evaluations = 0;
    double total() const { return geometry + search + integrate + linearize + condense; }
  };
  const Timings& timings() const { return timings_; }

 private:
  ContactParams params_;
  std::vector<ContactPair> pairs_;
  bool ready_ = false;
  int dim_ = 2;
  Condensation cond_;
  // The condensation of the last evaluation with a tangent (the Newton direction's): recover()
  // accumulates s_j . dx over every change of the iterate until the next such evaluation.
  std::vector<CondensedNode> nodes_, trial_nodes_;
  std::vector<double> sdx_;
  std::vector<int> eq_to_dof_;
  int numbering_version_ = -1;
  Eigen::VectorXd f_committed_;  // contact force over all DOFs at t_n (weight_old term)
  bool changed_ = false;
  double dz_norm_ = 0.0;
  int pattern_rebuilds_ = 0;
  Timings timings_;
  // The configuration the geometry (positions, normals, search) was last computed for.
  Eigen::VectorXd geometry_x_;
  double geometry_t_ = 0.0;
  bool geometry_valid_ = false;
  std::vector<std::vector<std::vector<int>>> neighbours_;  // per pair, slave node: field nodes

  void setup(const core::NewtonContext& ctx);
  void update_geometry(const core::NewtonContext& ctx);
  void build_neighbours(const core::Mesh& mesh);
  void contact_force_vector(Eigen::VectorXd& f, int num_dofs) const;
};

}  // namespace fsci::contact
