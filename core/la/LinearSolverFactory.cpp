// make_linear_solver and the config words of the solver kinds (declared in LinearSolver.hpp).
#include <array>
#include <string_view>
#include <utility>

#include "core/la/CholmodSolver.hpp"
#include "core/la/EigenSolvers.hpp"
#include "core/la/KluSolver.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/la/UmfpackSolver.hpp"

namespace fsci::core {

namespace {

constexpr std::array<std::pair<LinearSolverKind, const char*>, 7> kNames{{
    {LinearSolverKind::umfpack, "umfpack"},
    {LinearSolverKind::cholmod, "cholmod"},
    {LinearSolverKind::klu, "klu"},
    {LinearSolverKind::sparse_lu, "sparse-lu"},
    {LinearSolverKind::bicgstab, "bicgstab"},
    {LinearSolverKind::gmres, "gmres"},
    {LinearSolverKind::cg, "cg"},
}};

constexpr std::array<std::pair<Ordering, const char*>, 6> kOrderings{{
    {Ordering::automatic, "auto"},
    {Ordering::amd, "amd"},
    {Ordering::metis, "metis"},
    {Ordering::nesdis, "nesdis"},
    {Ordering::best, "best"},
    {Ordering::natural, "natural"},
}};

}  // namespace

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverParams& params) {
  switch (params.kind) {
    case LinearSolverKind::umfpack:
      return std::make_unique<UmfpackSolver>(params.ordering);
    case LinearSolverKind::cholmod:
      return std::make_unique<CholmodSolver>(params.ordering);
    case LinearSolverKind::klu:
      return std::make_unique<KluSolver>();
    case LinearSolverKind::sparse_lu:
      return std::make_unique<SparseLuSolver>();
    case LinearSolverKind::bicgstab:
      return std::make_unique<BicgstabSolver>(params);
    case LinearSolverKind::gmres:
      return std::make_unique<GmresSolver>(params);
    case LinearSolverKind::cg:
      return std::make_unique<CgSolver>(params);
  }
  throw LinearSolverError("make_linear_solver: unknown solver kind");
}

bool linear_solver_kind_from_name(const std::string& word, LinearSolverKind& out) {
  for (const auto& [kind, name] : kNames)
    if (word == name) {
      out = kind;
      return true;
    }
  return false;
}

const char* linear_solver_name(LinearSolverKind kind) {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "unknown";
}

bool ordering_from_name(const std::string& word, Ordering& out) {
  for (const auto& [o, name] : kOrderings)
    if (word == name) {
      out = o;
      return true;
    }
  return false;
}

const char* ordering_name(Ordering ordering) {
  for (const auto& [o, name] : kOrderings)
    if (o == ordering) return name;
  return "unknown";
}

}  // namespace fsci::core
