#pragma once
// One slave/master pair of MortarContact: its surfaces, the slave nodal normals, the search
// (bounding-volume tree over the master faces, redone for every configuration), the mortar
// integrals of the last evaluation, and the multipliers and active set of the semi-smooth
// Newton method (Algorithm 1 of the paper).
//
// Calling order (driven by MortarContact): setup(mesh, dofs) once; per configuration
// update(x, t) then search(margin); integrate_values(opt, t); update_active_set();
// integrator->linearize(...).
#include <cstdint>
#include <memory>
#include <vector>

#include "contact/BoundingVolumeTree.hpp"
#include "contact/ContactParams.hpp"
#include "contact/MortarIntegrator.hpp"
#include "contact/NodalNormals.hpp"

namespace fsci::contact {

struct ContactPair {
  ContactPairParams params;
  ContactSurface slave, master;  // master unused against a rigid plane
  bool plane = false;
  NodalNormals normals;
  std::unique_ptr<MortarIntegrator> integrator;
  MortarNodeData data;                         // D, G, M, dG of the last evaluation
  std::vector<Eigen::Vector3d> force_normal;   // n_j of the contact force per slave node
  std::vector<double> full_D;                  // int N_j over the whole slave faces (coverage)
  std::vector<int> cand_offsets, cand_master;  // search candidates per slave face
  std::vector<std::uint64_t> pattern_pairs;    // (slave face, master face) keys in the pattern

  // Semi-smooth Newton state per slave node.
  std::vector<double> z, z_committed;  // normal multiplier (contact pressure) z_n
  std::vector<char> active, active_committed, eligible;

  void setup(const core::Mesh& mesh, const core::DofMap& dofs);
  // After slave/master (and plane) are set directly: normals' patches, integrator, state.
  void init();
  void update(const Eigen::VectorXd& x, double t);
  // Candidates (slave face, master face) whose boxes, inflated by margin times the larger mean
  // face size, overlap; each box holds the face at the current and at the committed positions.
  void search(double margin, std::vector<int>& offsets, std::vector<int>& masters);
  void integrate_values(const MortarOptions& opt, double t);
  // A_{i} = {j eligible : z_j - c_n g_j > 0}; returns whether the set changed. Counts the
  // nodes that entered and left the set in `entered`, `left` (if given).
  bool update_active_set(double min_coverage, int* entered = nullptr, int* left = nullptr);
  double nodal_gap(int j) const { return data.D[j] != 0 ? data.G[j] / data.D[j] : 0.0; }
  IntegrationInput input(const MortarOptions& opt) const;
  // The surfaces' positions at displacement x become the committed ones (an accepted step).
  void commit_positions(const Eigen::VectorXd& x, double t);
  static std::uint64_t key(int s, int m) {
    return (static_cast<std::uint64_t>(s) << 32) | static_cast<std::uint32_t>(m);
  }
  // Whether every current candidate is reserved in the pattern.
  bool candidates_in_pattern() const;

 private:
  BoundingVolumeTree tree_;
  std::vector<Box> slave_boxes_, master_boxes_;
  RigidPlane current_plane_;                    // the plane moved by its motion
  std::unique_ptr<MortarIntegrator> coverage_;  // int N_j (a plane covers every face)
  MortarNodeData coverage_data_;
};

}  // namespace fsci::contact
