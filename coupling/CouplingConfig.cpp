// Parsing of the `coupling` section (docs/config/coupling.md). Only words and numbers are
// checked here; whether the fields have matching interfaces is checked by the scene builder
// once the fields' sections are parsed (still before any field is built).
#include "coupling/CouplingParams.hpp"

namespace fsci::coupling {

namespace {

template <class Kind>
Kind word_to(const core::ConfigNode& n, const std::string& key,
             const std::vector<std::pair<Kind, std::string>>& table, Kind def) {
  std::vector<std::string> words;
  std::string def_word;
  for (const auto& [k, w] : table) {
    words.push_back(w);
    if (k == def) def_word = w;
  }
  const std::string w = n.get_word(key, words, def_word);
  for (const auto& [k, word] : table)
    if (word == w) return k;
  return def;
}

}  // namespace

const char* algorithm_word(CouplingAlgorithmKind k) {
  return k == CouplingAlgorithmKind::monolithic ? "monolithic" : "dirichlet-neumann";
}
const char* scheme_word(PartitionedScheme s) {
  return s == PartitionedScheme::parallel ? "parallel" : "serial";
}

CouplingParams parse_coupling(const core::ConfigNode& c) {
  CouplingParams p;
  p.where = c.location();
  p.algorithm = word_to<CouplingAlgorithmKind>(
      c, "algorithm",
      {{CouplingAlgorithmKind::dirichlet_neumann, "dirichlet-neumann"},
       {CouplingAlgorithmKind::monolithic, "monolithic"}},
      CouplingAlgorithmKind::dirichlet_neumann);
  p.scheme = word_to<PartitionedScheme>(
      c, "scheme",
      {{PartitionedScheme::serial, "serial"}, {PartitionedScheme::parallel, "parallel"}},
      PartitionedScheme::serial);
  AccelerationParams& a = p.acceleration;
  a.kind = word_to<AccelerationKind>(c, "acceleration",
                                     {{AccelerationKind::none, "none"},
                                      {AccelerationKind::constant, "constant"},
                                      {AccelerationKind::aitken, "aitken"},
                                      {AccelerationKind::iqn_ils, "iqn-ils"},
                                      {AccelerationKind::iqn_imvj, "iqn-imvj"}},
                                     AccelerationKind::aitken);
  a.relaxation = c.get_number("relaxation", a.relaxation, core::Range{0.0, 2.0, true, false});
  a.max_relaxation =
      c.get_number("max_relaxation", a.max_relaxation, core::Range{0.0, 2.0, true, false});
  a.reuse_steps = c.get_int("reuse_steps", a.reuse_steps, core::Range::closed(0, 1000));
  a.filter = c.get_number("filter", a.filter, core::Range{0.0, 1.0, false, true});
  a.max_columns = c.get_int("max_columns", a.max_columns, core::Range::closed(1, 10000));
  a.restart_steps = c.get_int("restart_steps", a.restart_steps, core::Range::closed(0, 100000));
  a.restart = word_to<ImvjRestart>(
      c, "restart", {{ImvjRestart::svd, "svd"}, {ImvjRestart::zero, "zero"}}, ImvjRestart::svd);
  a.restart_truncation =
      c.get_number("restart_truncation", a.restart_truncation, core::Range{0.0, 1.0, true, true});
  p.predictor = word_to<PredictorKind>(c, "predictor",
                                       {{PredictorKind::constant, "constant"},
                                        {PredictorKind::linear, "linear"},
                                        {PredictorKind::quadratic, "quadratic"}},
                                       PredictorKind::linear);
  p.tolerance = c.get_number("tolerance", p.tolerance, core::Range::positive());
  p.absolute_tolerance =
      c.get_number("absolute_tolerance", p.absolute_tolerance, core::Range::non_negative());
  p.max_iterations = c.get_int("max_iterations", p.max_iterations, core::Range::closed(1, 100000));
  p.divergence_factor =
      c.get_number("divergence_factor", p.divergence_factor, core::Range{1.0, {}, true, false});

  // mapping: a word, or {type: word, tolerance: x, support_radius: r}.
  const std::vector<std::pair<MappingKind, std::string>> kinds = {
      {MappingKind::matching, "matching"},
      {MappingKind::nearest_projection, "nearest-projection"},
      {MappingKind::rbf, "rbf"}};
  if (c.has("mapping") && c.yaml()["mapping"].IsMap()) {
    const core::ConfigNode m = c.child("mapping");
    p.mapping.kind = word_to<MappingKind>(m, "type", kinds, MappingKind::matching);
    if (m.has("tolerance"))
      p.mapping.tolerance = m.get_number("tolerance", core::Range::positive());
    if (m.has("support_radius"))
      p.mapping.support_radius = m.get_number("support_radius", core::Range::positive());
  } else {
    p.mapping.kind = word_to<MappingKind>(c, "mapping", kinds, MappingKind::matching);
  }

  if (auto m = c.optional_child("monolithic")) {
    p.shape_derivatives = m->get_bool("shape_derivatives", p.shape_derivatives);
    p.newton_max_iterations =
        m->get_int("max_iterations", p.newton_max_iterations, core::Range::closed(1, 1000));
    p.newton_tolerance = m->get_number("tolerance", p.newton_tolerance, core::Range::positive());
    p.linear_solver = word_to<MonolithicLinearSolver>(
        *m, "linear_solver",
        {{MonolithicLinearSolver::direct, "direct"},
         {MonolithicLinearSolver::block_gauss_seidel, "block-gauss-seidel"},
         {MonolithicLinearSolver::block_jacobi, "block-jacobi"}},
        MonolithicLinearSolver::direct);
    p.linear_tolerance =
        m->get_number("linear_tolerance", p.linear_tolerance, core::Range{0.0, 1.0, true, true});
    p.linear_max_iterations = m->get_int("linear_max_iterations", p.linear_max_iterations,
                                         core::Range::closed(1, 100000));
  }
  return p;
}

}  // namespace fsci::coupling
