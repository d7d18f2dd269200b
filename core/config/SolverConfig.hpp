#pragma once
// Parsing of the `solver:` section shared by all fields (docs/config/README.md, "solver"):
//
//   solver:
//     linear: {type: umfpack}   # umfpack | cholmod | klu | sparse-lu | bicgstab | gmres | cg
//     newton:
//       max_iterations: 25
//       convergence: residual-or-increment   # | residual | residual-and-increment
//       relative_tolerance: 1.0e-8           # |r_b| <= rel * |r_b at iteration 0| ...
//       residual_tolerance: 0                # ... or |r_b| <= this floor
//       relative_increment_tolerance: 1.0e-10  # |dx_b| <= rel * |x_b| ...
//       increment_tolerance: 0               # ... or |dx_b| <= this floor
//       blocks: {pressure: {residual_tolerance: 1.0e-9}}  # per block b, over the above
//       line_search: none, damping: 1.0, reuse_jacobian: false
//       method: full        # | modified (refactor_rate: 0.5) | inexact (forcing_max: 0.1,
//                           #   max_krylov_iterations: 20); line_search: | backtracking | armijo
//     structure: {linear: {type: cholmod}}   # per-field overrides (same keys)
//     fluid: {newton: {max_iterations: 15}}
//
// The process-wide `solver.threads: auto | N` (the threads of the direct solvers' BLAS and
// OpenMP pools, core/la/ThreadPlan.hpp) is read once per scene with parse_threads(ctx.solver).
//
// A field calls parse_linear_solver(ctx, "structure", defaults) and parse_newton(ctx,
// "structure", defaults, {"displacement", "multipliers"}): values come from
// solver.<field>.<key>, else solver.<key>, else the field's defaults. Block names are checked
// against the field's blocks (in the shared section: against every field's).
#include <optional>
#include <string>
#include <vector>

#include "core/field/FieldContext.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/la/ThreadPlan.hpp"
#include "core/nonlinear/NewtonSolver.hpp"

namespace fsci::core {

LinearSolverParams parse_linear_solver(const FieldContext& ctx, const std::string& field,
                                       const LinearSolverParams& defaults);
NewtonParams parse_newton(const FieldContext& ctx, const std::string& field,
                          const NewtonParams& defaults,
                          const std::vector<std::string>& field_blocks);
// solver.threads: "auto" (the default; threads = 0) or a whole number >= 1, with where it was
// given. Not per field: the pools belong to the process.
ThreadRequest parse_threads(const std::optional<ConfigNode>& solver);

}  // namespace fsci::core
