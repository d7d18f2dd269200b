#include "core/config/SolverConfig.hpp"

#include <algorithm>

namespace fsci::core {

namespace {

struct Source {
  ConfigNode node;
  bool own;  // solver.<field>.<key> (else the shared solver.<key>)
};

// The field's own subsection first, then the shared one.
std::vector<Source> tagged_sources(const FieldContext& ctx, const std::string& field,
                                   const std::string& key) {
  std::vector<Source> out;
  if (!ctx.solver) return out;
  const ConfigNode& s = *ctx.solver;
  // Mark the per-field names as known so they are not rejected as unknown keys.
  for (const char* f : {"structure", "fluid", "contact", "coupling"}) (void)s.has(f);
  if (auto own = s.optional_child(field))
    if (auto k = own->optional_child(key)) out.push_back({*k, true});
  if (auto k = s.optional_child(key)) out.push_back({*k, false});
  return out;
}

std::vector<ConfigNode> sources(const FieldContext& ctx, const std::string& field,
                                const std::string& key) {
  std::vector<ConfigNode> out;
  for (auto& s : tagged_sources(ctx, field, key)) out.push_back(s.node);
  return out;
}

const std::vector<std::string> kConvergenceWords = {"residual", "residual-and-increment",
                                                    "residual-or-increment"};
// In the order of the enums LineSearch and NewtonMethod.
const std::vector<std::string> kLineSearchWords = {"none", "backtracking", "armijo", "energy"};
const std::vector<std::string> kMethodWords = {"full", "modified", "inexact"};
const std::vector<std::string> kAllBlocks = {"displacement", "velocity", "pressure", "multipliers"};

const std::vector<std::string> kLinearWords = {"umfpack",  "cholmod", "klu", "sparse-lu",
                                               "bicgstab", "gmres",   "cg"};
const std::vector<std::string> kOrderingWords = {"auto",   "amd",  "metis",
                                                 "nesdis", "best", "natural"};

}  // namespace

LinearSolverParams parse_linear_solver(const FieldContext& ctx, const std::string& field,
                                       const LinearSolverParams& defaults) {
  LinearSolverParams p = defaults;
  auto src = sources(ctx, field, "linear");
  // Later sources are more general: apply them first so the field's own values win.
  for (auto it = src.rbegin(); it != src.rend(); ++it) {
    const ConfigNode& n = *it;
    if (n.has("type")) {
      std::string w = n.get_word("type", kLinearWords);
      linear_solver_kind_from_name(w, p.kind);
    }
    p.tolerance = n.get_number("tolerance", p.tolerance, Range::positive());
    p.max_iterations = n.get_int("max_iterations", p.max_iterations, Range::closed(1, 1e9));
    p.ilut_drop_tolerance =
        n.get_number("ilut_drop_tolerance", p.ilut_drop_tolerance, Range::non_negative());
    p.ilut_fill_factor = n.get_int("ilut_fill_factor", p.ilut_fill_factor, Range::closed(1, 1000));
    p.gmres_restart = n.get_int("gmres_restart", p.gmres_restart, Range::closed(1, 10000));
    if (n.has("ordering")) ordering_from_name(n.get_word("ordering", kOrderingWords), p.ordering);
  }
  return p;
}

NewtonParams parse_newton(const FieldContext& ctx, const std::string& field,
                          const NewtonParams& defaults,
                          const std::vector<std::string>& field_blocks) {
  NewtonParams p = defaults;
  auto src = sources(ctx, field, "newton");
  // Residual and increment tolerances of one block (or of all): read over `t`.
  auto tolerances = [](const ConfigNode& n, NewtonTolerances& t) {
    t.abs_residual = n.get_number("residual_tolerance", t.abs_residual, Range::non_negative());
    t.rel_residual = n.get_number("relative_tolerance", t.rel_residual, Range::non_negative());
    t.abs_increment = n.get_number("increment_tolerance", t.abs_increment, Range::non_negative());
    t.rel_increment =
        n.get_number("relative_increment_tolerance", t.rel_increment, Range::non_negative());
  };
  for (auto it = src.rbegin(); it != src.rend(); ++it) {
    const ConfigNode& n = *it;
    p.max_iterations = n.get_int("max_iterations", p.max_iterations, Range::closed(1, 10000));
    NewtonTolerances t{p.abs_residual, p.rel_residual, p.abs_increment, p.rel_increment};
    tolerances(n, t);
    p.abs_residual = t.abs_residual;
    p.rel_residual = t.rel_residual;
    p.abs_increment = t.abs_increment;
    p.rel_increment = t.rel_increment;
    const std::string test = n.get_word("convergence", kConvergenceWords,
                                        kConvergenceWords[static_cast<size_t>(p.test)]);
    p.test = static_cast<ConvergenceTest>(
        std::find(kConvergenceWords.begin(), kConvergenceWords.end(), test) -
        kConvergenceWords.begin());
    p.damping = n.get_number("damping", p.damping, Range::open_closed(0.0, 1.0));
    const std::string ls = n.get_word("line_search", kLineSearchWords,
                                      kLineSearchWords[static_cast<size_t>(p.line_search)]);
    p.line_search = static_cast<LineSearch>(
        std::find(kLineSearchWords.begin(), kLineSearchWords.end(), ls) - kLineSearchWords.begin());
    p.reuse_jacobian = n.get_bool("reuse_jacobian", p.reuse_jacobian);
    const std::string method =
        n.get_word("method", kMethodWords, kMethodWords[static_cast<size_t>(p.method)]);
    p.method = static_cast<NewtonMethod>(
        std::find(kMethodWords.begin(), kMethodWords.end(), method) - kMethodWords.begin());
    p.refactor_rate = n.get_number("refactor_rate", p.refactor_rate, Range::open_closed(0.0, 1.0));
    p.forcing_max = n.get_number("forcing_max", p.forcing_max, Range::open_closed(0.0, 0.9));
    p.max_krylov_iterations =
        n.get_int("max_krylov_iterations", p.max_krylov_iterations, Range::closed(1, 10000));
  }
  // Per-block tolerances start from the general ones; the field's own section wins.
  const auto tagged = tagged_sources(ctx, field, "newton");
  for (auto it = tagged.rbegin(); it != tagged.rend(); ++it) {
    const auto blocks = it->node.optional_child("blocks");
    if (!blocks) continue;
    // The shared section serves every field: any field's block name is fine there.
    const bool own = it->own;
    const std::vector<std::string>& allowed = own ? field_blocks : kAllBlocks;
    for (const auto& name : blocks->keys()) {
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        const std::string hint = closest_match(name, allowed);
        blocks->error(name, "unknown convergence block '" + name + "' (the " +
                                (own ? field + " field has: " : "fields have: ") + list + ")" +
                                (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
      }
      NewtonTolerances t = p.tolerances(name);
      tolerances(blocks->child(name), t);
      p.blocks[name] = t;
    }
  }
  return p;
}

ThreadRequest parse_threads(const std::optional<ConfigNode>& solver) {
  ThreadRequest r;
  if (!solver) return r;
  const bool given = solver->has("threads");
  const std::string word = solver->get_string("threads", "auto");
  if (!given) return r;
  r.origin = solver->location("threads").str();
  if (word == "auto") return r;
  const bool digits = !word.empty() && word.find_first_not_of("0123456789") == std::string::npos;
  if (!digits)
    solver->error("threads",
                  "expected 'auto' or a whole number of threads >= 1, got '" + word + "'");
  r.threads = solver->get_int("threads", Range::closed(1, 4096));
  return r;
}

}  // namespace fsci::core
