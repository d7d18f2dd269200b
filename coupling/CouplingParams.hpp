#pragma once
// The parsed `coupling` section (docs/config/coupling.md): which algorithm couples the fields,
// with which acceleration, predictor, tolerances and interface mapping. parse_coupling()
// raises every InputError (an unknown word, a number out of range) before any field is built.
#include <string>

#include "core/config/Config.hpp"
#include "coupling/acceleration/Acceleration.hpp"
#include "coupling/mapping/InterfaceMapping.hpp"
#include "coupling/predictor/Predictor.hpp"

namespace fsci::coupling {

enum class CouplingAlgorithmKind { dirichlet_neumann, monolithic };

// Partitioned schemes: serial (fluid, then structure with the fluid's forces: Gauss-Seidel)
// or parallel (both fields from the same iterate: Jacobi, as preCICE's parallel-implicit).
enum class PartitionedScheme { serial, parallel };

// The monolithic coupling's linear solve: one factorization of the whole block system (UMFPACK),
// or GMRES preconditioned block by block (structure, fluid, mesh motion; each block factorized
// on its own), Gauss-Seidel or Jacobi over the blocks (core/la/BlockKrylovSolver.hpp).
enum class MonolithicLinearSolver { direct, block_gauss_seidel, block_jacobi };

struct CouplingParams {
  CouplingAlgorithmKind algorithm = CouplingAlgorithmKind::dirichlet_neumann;
  PartitionedScheme scheme = PartitionedScheme::serial;
  AccelerationParams acceleration;
  PredictorKind predictor = PredictorKind::linear;
  // Convergence: |r| <= tolerance |x~| (relative interface residual, per block in the parallel
  // scheme), or |r| <= absolute_tolerance.
  double tolerance = 1e-6;
  double absolute_tolerance = 0.0;
  int max_iterations = 50;
  // The iteration diverges when |r_k| > divergence_factor |r_0| (or r is not finite).
  double divergence_factor = 1e6;
  MappingParams mapping;
  // Monolithic: Newton on the coupled system; with shape derivatives (the fluid residual's
  // derivative with respect to the mesh motion) it converges quadratically, without linearly.
  bool shape_derivatives = true;
  int newton_max_iterations = 15;
  double newton_tolerance = 1e-8;  // relative residual of the coupled Newton
  MonolithicLinearSolver linear_solver = MonolithicLinearSolver::direct;
  double linear_tolerance = 1e-10;  // block GMRES: relative residual of each linear solve
  int linear_max_iterations = 500;  // block GMRES
  core::SourceLocation where;       // of the section, for errors found later
};

CouplingParams parse_coupling(const core::ConfigNode& section);

const char* algorithm_word(CouplingAlgorithmKind k);
const char* scheme_word(PartitionedScheme s);

}  // namespace fsci::coupling
