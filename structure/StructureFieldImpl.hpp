#pragma once
// Private parts of StructureField shared by its .cpp files (StructureField.cpp: setup and
// stepping; StructureAssembly.cpp: element loops; StructureOutput.cpp: monitors, output,
// checkpoints). Not for use outside the field.
#include <vector>

#include "core/fem/ShapeFunctions.hpp"
#include "structure/StructureField.hpp"

namespace fsci::structure {

// One volume block of one body: its law, technology and the tabulations computed once.
struct StructureField::Block {
  int body = 0;
  int mesh_block = 0;  // index into mesh_.blocks
  core::CellType type = core::CellType::quad4;
  Material material;
  Technology tech = Technology::standard;
  double density = 0.0;
  core::Tabulation tab;       // stiffness rule
  core::Tabulation mass_tab;  // mass rule
  core::Tabulation centroid;  // F-bar: the reference centroid
};

// Faces of one Neumann condition, in the combined node numbering.
struct StructureField::SurfaceLoad {
  const NeumannConfig* cfg = nullptr;
  core::CellBlock faces;
  core::Tabulation tab;
};

// The field seen as a Newton system.
class StructureField::NewtonAdapter final : public core::NewtonSystem {
 public:
  explicit NewtonAdapter(StructureField& f) : f_(f) {}
  void evaluate(Eigen::VectorXd& r, core::SparseMatrix* J) override {
    if (J) tangent_states_.push_back(f_.d_);
    f_.evaluate(r, J);
  }
  void begin_solve() override { tangent_states_.clear(); }
  // The displacement at every evaluation with a tangent in the last solve (the factorization
  // the load predictor reuses is one of them; a checkpoint stores it).
  const std::vector<Eigen::VectorXd>& tangent_states() const { return tangent_states_; }
  void apply_increment(const Eigen::VectorXd& dx, double scale) override {
    f_.apply_increment(dx, scale);
  }
  void begin_iteration(int k) override { f_.newton_iteration_ = k; }
  bool discrete_state_changed() const override {
    return f_.contributions_.discrete_state_changed();
  }
  // "displacement" over all equations; "multipliers" for the contributions' condensed unknowns.
  std::vector<core::NewtonBlock> blocks() const override;
  double state_norm(int block) const override;
  double condensed_increment_norm(int block) const override;

 private:
  StructureField& f_;
  std::vector<Eigen::VectorXd> tangent_states_;
};

// Reference coordinates of a cell's nodes, dim per node.
inline void gather_coordinates(const core::Mesh& mesh, std::span<const int> nodes, int dim,
                               double* X) {
  for (size_t a = 0; a < nodes.size(); ++a)
    for (int i = 0; i < dim; ++i) X[a * dim + i] = mesh.node(nodes[a])[i];
}

}  // namespace fsci::structure
