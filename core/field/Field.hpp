#pragma once
// The field contract: a field advances in time, solves a step given its interface
// input and returns its interface output, saves and restores its state, writes its output and
// monitored quantities. Only the monolithic mode asks a field for residuals and Jacobian
// blocks (through the field's own typed API, not this interface).
//
// Calling order per time step:
//   prepare_step(t_new, dt)            predictor, boundary values at t_new
//   solve_step(input) -> output        as often as the coupling iterates
//   commit_step()  or  reject_step()   accept (history update) or go back to the step's start
//   monitor(row), write_output(t)      after commit
//
// Coupling: a field that takes part in a coupling describes its interface surface (the face
// sets the config names by boundary tag) in its own numbering; the coupling maps between the two
// fields' surfaces, which are meshed independently. Column k of every InterfaceData matrix
// belongs to node surface.nodes[k]. The structure takes forces and returns positions and
// velocities; a fluid takes positions and velocities (Dirichlet data on its interface) and
// returns the consistent nodal forces it exerts on its interface nodes.
//
// A field whose DOF set changes between steps (XFEM enrichment, contact multipliers) changes it
// in prepare_step() and follows the lifecycle of core/field/DofSetChange.hpp (rebuild, transfer
// history, re-pattern; a new output grid; the DOF set in its checkpoint).
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/field/InterfaceSurface.hpp"
#include "core/io/Checkpoint.hpp"

namespace fsci::core {

class NewtonContribution;

// What crosses an interface, per interface node (3 rows: x, y, z; unused rows zero in 2D).
struct InterfaceData {
  Eigen::Matrix3Xd positions;   // current positions x_Gamma
  Eigen::Matrix3Xd velocities;  // d_dot_Gamma
  Eigen::Matrix3Xd forces;      // consistent nodal forces f_Gamma
};

struct SolveReport {
  bool converged = false;
  int iterations = 0;
  std::string failure;
};

class Field {
 public:
  virtual ~Field() = default;
  virtual std::string name() const = 0;

  virtual void prepare_step(double t_new, double dt) = 0;
  virtual SolveReport solve_step(const InterfaceData& input, InterfaceData& output) = 0;
  virtual void commit_step() = 0;
  virtual void reject_step() = 0;

  // The coupling surface, or nullptr when the field has none. `current` is up to date after
  // every solve_step().
  virtual const InterfaceSurface* interface_surface() const { return nullptr; }

  // Adds a term to the field's Newton loop (contact on the structure, the XFEM multiplier on a
  // fluid; core/nonlinear/NewtonContribution.hpp), before the first step. Fields without a
  // Newton loop of their own refuse.
  virtual void add_contribution(std::shared_ptr<NewtonContribution> /*c*/) {
    throw std::logic_error("field '" + name() + "' takes no Newton contributions");
  }

  // Monitor columns this field contributes (names as the issues give them: uy_tip, c_d, ...).
  virtual std::vector<std::string> monitor_columns() const = 0;
  virtual void monitor(std::map<std::string, double>& row) const = 0;
  // The field's unknowns now, prescribed ones included (the monitor column `dofs` sums them;
  // a field whose DOF set changes reports the current set; 0: the field does not say).
  virtual int num_dofs() const { return 0; }
  // Output to <dir>/<name>.xdmf/.h5; `resume_time` set on restart.
  virtual void open_output(const std::string& dir, bool resume, double resume_time) = 0;
  virtual void write_output(double t) = 0;

  virtual void save(Checkpoint& cp) const = 0;
  virtual void load(const Checkpoint& cp) = 0;
};

}  // namespace fsci::core
