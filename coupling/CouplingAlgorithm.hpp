#pragma once
// What the time loop of a coupled scene drives: one algorithm that advances the structure and
// a fluid together through one time step (partitioned: Dirichlet-Neumann, or monolithic).
// The partitioned algorithms see the fields through core::Field and their interface surfaces
// only; the monolithic one asks the structure and the ALE fluid for their blocks through the
// fields' typed access (StructureField, FluidField).
//
// Calling order:
//   initialize(t_start)                   once, after the fields are built (initial interface
//                                         state into the predictor; a restart then load()s)
//   per time step: solve_step(t_new, dt)  prepares both fields and iterates to convergence
//                  commit_step() | reject_step()
//                  monitor(row)
//   save(cp) / load(cp)                   the coupling state (fields save their own)
#include <map>
#include <string>
#include <vector>

#include "core/io/Checkpoint.hpp"

namespace fsci::coupling {

struct CouplingReport {
  bool converged = false;
  int iterations = 0;     // coupling iterations (partitioned) or Newton iterations (monolithic)
  double residual = 0.0;  // the last relative interface (or coupled Newton) residual
  std::string failure;    // why, when not converged
  std::vector<double> residuals;  // per iteration
  int fluid_solves = 0, structure_solves = 0;
};

class CouplingAlgorithm {
 public:
  virtual ~CouplingAlgorithm() = default;
  virtual std::string name() const = 0;  // e.g. "dirichlet-neumann serial, iqn-ils"
  virtual void initialize(double t_start) = 0;
  virtual CouplingReport solve_step(double t_new, double dt) = 0;
  virtual void commit_step() = 0;
  virtual void reject_step() = 0;
  // Columns: coupling_iterations, coupling_residual, field_solves (fluid + structure solver
  // calls in the step; monolithic: coupled linear solves), and what the algorithm adds.
  virtual std::vector<std::string> monitor_columns() const;
  virtual void monitor(std::map<std::string, double>& row) const;
  virtual void save(core::Checkpoint& cp) const = 0;
  virtual void load(const core::Checkpoint& cp) = 0;
  const CouplingReport& last_report() const { return last_; }

 protected:
  CouplingReport last_;  // of the last solve_step
};

}  // namespace fsci::coupling
