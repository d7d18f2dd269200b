// StructureField: setup (meshes of all bodies in one numbering, DOFs and constraints, blocks
// with their tabulations, loads, pattern, mass, solvers) and the step cycle.
#include "structure/StructureField.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/fem/Quadrature.hpp"
#include "core/io/XdmfWriter.hpp"
#include "core/log/Log.hpp"
#include "structure/StructureFieldImpl.hpp"
#include "structure/elements/QuadratureDegrees.hpp"

namespace fsci::structure {

StructureField::StructureField(StructureConfig cfg) : cfg_(std::move(cfg)) {
  if (cfg_.bodies.empty()) throw std::invalid_argument("StructureField: no bodies");
  dim_ = cfg_.dim;
  alpha_ = cfg_.integrator.scheme == IntegratorScheme::generalized_alpha
               ? GeneralizedAlpha::chung_hulbert(cfg_.integrator.rho_inf)
               : GeneralizedAlpha::newmark(cfg_.integrator.beta, cfg_.integrator.gamma);
  build_mesh_and_dofs();
  build_blocks();
  build_loads();
  assemble_mass();
  build_pattern();
  core::LinearSolverParams lp = cfg_.linear;
  if (!cfg_.linear_solver_given)
    lp.kind =
        symmetric_tangent() ? core::LinearSolverKind::cholmod : core::LinearSolverKind::umfpack;
  newton_ = std::make_unique<core::NewtonSolver>(cfg_.newton, core::make_linear_solver(lp),
                                                 "structure.newton");
  adapter_ = std::make_unique<NewtonAdapter>(*this);
  initialize_state();
  core::logger("structure")
      ->info("{} bod{}, {} nodes, {} cells, {} equations, {} nonzeros, linear solver {}",
             cfg_.bodies.size(), cfg_.bodies.size() == 1 ? "y" : "ies", mesh_.num_nodes(),
             mesh_.num_cells(), dofs_.num_equations(), K_.nonzeros(),
             newton_->linear_solver().name());
}

StructureField::~StructureField() = default;

void StructureField::build_mesh_and_dofs() {
  mesh_.dim = dim_;
  for (const auto& body : cfg_.bodies) {
    const core::Mesh& m = body.mesh;
    if (m.dim != dim_)
      throw std::invalid_argument("StructureField: body '" + body.name + "' has a " +
                                  std::to_string(m.dim) + "D mesh in a " + std::to_string(dim_) +
                                  "D scene");
    const int offset = mesh_.num_nodes();
    const int block_offset = static_cast<int>(mesh_.blocks.size());
    node_offset_.push_back(offset);
    mesh_.coords.insert(mesh_.coords.end(), m.coords.begin(), m.coords.end());
    const std::string prefix = body.name + "/";
    for (const auto& b : m.blocks) {
      core::CellBlock nb = b;
      nb.name = prefix + b.name;
      for (int& n : nb.connectivity) n += offset;
      mesh_.blocks.push_back(std::move(nb));
    }
    for (const auto& [name, fs] : m.face_sets) {
      core::CellBlock nf = fs;
      nf.name = prefix + name;
      for (int& n : nf.connectivity) n += offset;
      for (int& b : nf.parent_block) b += block_offset;
      mesh_.face_sets[prefix + name] = std::move(nf);
    }
    for (const auto& [name, ns] : m.node_sets) {
      std::vector<int> nn = ns;
      for (int& n : nn) n += offset;
      mesh_.node_sets[prefix + name] = std::move(nn);
    }
  }
  dofs_.add_field({"displacement", dim_, core::NodeSubset::all});
  dofs_.distribute(mesh_);
  for (const auto& dc : cfg_.dirichlet) {
    for (int n : boundary_nodes(dc.boundary)) {
      const double* x = mesh_.node(n);
      for (size_t k = 0; k < dc.components.size(); ++k) {
        const int dof = dofs_.dof(0, n, dc.components[k]);
        if (dof < 0) continue;
        dofs_.constrain(dof);
        dirichlet_.push_back({dof, &dc.values[k], Eigen::Vector3d(x[0], x[1], x[2])});
      }
    }
  }
  dofs_.number_equations();
  if (!cfg_.interface.empty()) {
    std::vector<std::string> sets, tags;
    for (const auto& r : cfg_.interface) {
      sets.push_back(cfg_.bodies.at(r.body).name + "/" + r.name);
      tags.push_back(r.name);
    }
    surface_ = core::make_interface_surface(mesh_, sets, tags);
    interface_nodes_ = surface_.nodes;
  }
  // Index sets for block solvers and the monolithic coupling.
  dofs_.define_index_set("dirichlet", dofs_.constrained_dofs());
  std::vector<int> interface = dofs_.node_dofs(interface_nodes_, 0), interior;
  for (int d : dofs_.free_dofs())
    if (!std::binary_search(interface.begin(), interface.end(), d)) interior.push_back(d);
  dofs_.define_index_set("interface", std::move(interface));
  dofs_.define_index_set("interior", std::move(interior));
}

std::vector<int> StructureField::boundary_nodes(const BoundaryRef& b) const {
  const std::string name = cfg_.bodies.at(b.body).name + "/" + b.name;
  if (b.is_face_set) {
    if (!mesh_.find_face_set(name))
      throw std::invalid_argument("StructureField: no face set '" + name + "'");
    return mesh_.face_set_nodes(name);
  }
  const auto* ns = mesh_.find_node_set(name);
  if (!ns) throw std::invalid_argument("StructureField: no node set '" + name + "'");
  return *ns;
}

void StructureField::build_blocks() {
  int mesh_block = 0;
  for (size_t bi = 0; bi < cfg_.bodies.size(); ++bi) {
    const BodyConfig& body = cfg_.bodies[bi];
    for (size_t k = 0; k < body.mesh.blocks.size(); ++k, ++mesh_block) {
      const core::CellBlock& cells = mesh_.blocks[mesh_block];
      Block b;
      b.body = static_cast<int>(bi);
      b.mesh_block = mesh_block;
      b.type = cells.type;
      if (core::cell_dim(b.type) != dim_)
        throw std::invalid_argument("StructureField: block '" + cells.name +
                                    "' has cells of type " + std::string(core::cell_name(b.type)));
      b.material = make_material(body.material);
      b.tech = body.technology;
      if (!technology_supported(b.type, b.tech))
        throw std::invalid_argument("StructureField: F-bar needs quad4 or hex8 cells, block '" +
                                    cells.name + "' has " + std::string(core::cell_name(b.type)));
      b.density = body.material.density;
      const int deg =
          body.quadrature_degree > 0 ? body.quadrature_degree : default_quadrature_degree(b.type);
      b.tab = core::tabulate(b.type, core::quadrature(b.type, deg));
      b.mass_tab = core::tabulate(
          b.type, core::quadrature(b.type, std::max(deg, mass_quadrature_degree(b.type))));
      if (b.tech == Technology::fbar)
        b.centroid = core::tabulate(b.type, std::vector<double>(dim_, 0.0),
                                    {core::cell_reference_volume(b.type)});
      blocks_.push_back(std::move(b));
    }
  }
}

void StructureField::build_loads() {
  for (const auto& nc : cfg_.neumann) {
    const std::string name = cfg_.bodies.at(nc.boundary.body).name + "/" + nc.boundary.name;
    const core::CellBlock* fs = mesh_.find_face_set(name);
    if (!fs) throw std::invalid_argument("StructureField: no face set '" + name + "'");
    SurfaceLoad sl;
    sl.cfg = &nc;
    sl.faces = *fs;
    if (sl.faces.num_cells() > 0) {
      const core::CellType ft = sl.faces.type;
      sl.tab = core::tabulate(ft, core::quadrature(ft, 2 * core::cell_order(ft)));
    }
    if (nc.type == NeumannType::follower_pressure) {
      follower_.push_back(std::move(sl));
    } else {
      dead_loads_time_dependent_ = dead_loads_time_dependent_ || nc.traction.depends_on_time();
      dead_.push_back(std::move(sl));
    }
  }
  dead_loads_time_dependent_ = dead_loads_time_dependent_ || cfg_.body_force.depends_on_time() ||
                               cfg_.gravity.depends_on_time();
}

bool StructureField::symmetric_tangent() const {
  if (!follower_.empty()) return false;
  for (const auto& b : blocks_)
    if (b.tech == Technology::fbar) return false;
  return contributions_.symmetric();
}

bool StructureField::build_pattern() {
  core::SparsityBuilder builder(dofs_.num_equations());
  add_cell_couplings(builder, core::ScatterBy::equation);
  if (!contributions_.empty()) contributions_.extend_pattern(builder, newton_context());
  K_.set_label("structure tangent");
  const bool changed = builder.build(K_);
  K_.set_symmetric(symmetric_tangent());
  if (!changed) return false;
  // The mass restricted to the free equations, on the tangent's pattern (same value order).
  M_eq_.set_pattern(K_.eigen());
  const auto& M = M_all_.eigen();
  for (int c = 0; c < M.outerSize(); ++c) {
    const int ec = dofs_.equation(c);
    if (ec < 0) continue;
    for (core::SparseMatrixType::InnerIterator it(M, c); it; ++it) {
      const int er = dofs_.equation(static_cast<int>(it.row()));
      if (er >= 0) M_eq_.add_entry(er, ec, it.value());
    }
  }
  return true;
}

void StructureField::add_contribution(std::shared_ptr<core::NewtonContribution> c) {
  const bool was_symmetric = symmetric_tangent();
  contributions_.add(std::move(c));
  factor_current_ = false;
  build_pattern();
  if (!cfg_.linear_solver_given && was_symmetric && !symmetric_tangent()) {
    core::LinearSolverParams lp = cfg_.linear;
    lp.kind = core::LinearSolverKind::umfpack;
    newton_ = std::make_unique<core::NewtonSolver>(cfg_.newton, core::make_linear_solver(lp),
                                                   "structure.newton");
    core::logger("structure")
        ->info("linear solver {}: '{}' makes the tangent unsymmetric",
               newton_->linear_solver().name(), contributions_.items().back()->name());
  }
}

void StructureField::apply_dirichlet(double t) {
  for (const auto& dd : dirichlet_) d_[dd.dof] = (*dd.value)(dd.X.data(), t);
}

void StructureField::initialize_state() {
  const int n = dofs_.num_dofs();
  for (Eigen::VectorXd* v : {&d_, &v_, &a_, &dn_, &vn_, &an_, &fstate_, &fstate_n_, &fext_,
                             &fext_n_, &fcoup_, &fcoup_n_, &R_, &work_})
    v->setZero(n);
  t_ = t_new_ = cfg_.t_start;
  for (int node = 0; node < mesh_.num_nodes(); ++node) {
    if (dofs_.dof(0, node, 0) < 0) continue;
    const double* x = mesh_.node(node);
    const Eigen::Vector3d u0 = cfg_.initial_displacement(x, t_);
    const Eigen::Vector3d v0 = cfg_.initial_velocity(x, t_);
    for (int i = 0; i < dim_; ++i) {
      d_[dofs_.dof(0, node, i)] = u0[i];
      v_[dofs_.dof(0, node, i)] = cfg_.dynamic ? v0[i] : 0.0;
    }
  }
  apply_dirichlet(t_);
  if (cfg_.dynamic) {
    // Prescribed DOFs move with the time derivative of their prescribed value.
    const double h = 1e-6 * std::max(1.0, std::abs(t_));
    for (const auto& dd : dirichlet_)
      v_[dd.dof] = ((*dd.value)(dd.X.data(), t_ + h) - (*dd.value)(dd.X.data(), t_ - h)) / (2 * h);
  }
  set_state(d_, v_);
}

void StructureField::set_state(const Eigen::VectorXd& d, const Eigen::VectorXd& v) {
  factor_current_ = false;
  d_ = d;
  v_ = cfg_.dynamic ? v : Eigen::VectorXd::Zero(d.size());
  a_.setZero();
  assemble_dead_loads(t_, fext_);
  fstate_.setZero();
  assemble_state_forces(fstate_, core::MatrixBlock(), 1.0);
  // Statics needs f(d_0) only as a start value; an inverted initial state (e.g. boundary
  // values not ramped from zero) is reported by the first Newton solve instead.
  if (cfg_.dynamic && !inverted_message_.empty())
    throw std::invalid_argument("StructureField: initial state: " + inverted_message_);
  if (cfg_.dynamic) consistent_acceleration();
  dn_ = d_;
  vn_ = v_;
  an_ = a_;
  fstate_n_ = fstate_;
  fext_n_ = fext_;
  fcoup_n_ = fcoup_;
  update_interface_surface();
}

void StructureField::consistent_acceleration() {
  // M_ff a_f = f_ext + f_Gamma - f(d) (prescribed DOFs start without acceleration).
  const int neq = dofs_.num_equations();
  Eigen::VectorXd b(neq), x(neq);
  for (int dof = 0; dof < dofs_.num_dofs(); ++dof) {
    const int eq = dofs_.equation(dof);
    if (eq >= 0) b[eq] = fext_[dof] + fcoup_[dof] - fstate_[dof];
  }
  core::LinearSolverParams lp;
  lp.kind = core::LinearSolverKind::cholmod;
  auto solver = core::make_linear_solver(lp);
  core::SparseMatrix M = M_eq_;
  M.set_symmetric(true);
  solver->factorize(M);
  solver->solve(b, x);
  a_.setZero();
  for (int dof = 0; dof < dofs_.num_dofs(); ++dof) {
    const int eq = dofs_.equation(dof);
    if (eq >= 0) a_[dof] = x[eq];
  }
}

void StructureField::prepare_step(double t_new, double dt) {
  t_new_ = t_new;
  dt_ = dt;
  d_ = dn_;
  v_ = vn_;
  a_ = an_;
  if (dead_loads_time_dependent_) assemble_dead_loads(t_new, fext_);
  newton_iteration_ = -1;
  contributions_.begin_step(newton_context());
  if (cfg_.tangent_predictor && !dirichlet_.empty()) {
    if (!tangent_predictor()) load_predictor();
  } else {
    apply_dirichlet(t_new);
  }
  // The predictor moved the displacement without a Newton increment.
  if (!contributions_.empty()) {
    work_ = d_ - dn_;
    contributions_.recover(newton_context(), work_);
  }
  factor_current_ = false;
  step_prepared_ = true;
}

void StructureField::begin_contributions_step() {
  if (contributions_.empty()) return;
  contributions_.reject();
  newton_iteration_ = -1;
  const Eigen::VectorXd d = d_;
  d_ = dn_;
  contributions_.begin_step(newton_context());
  d_ = d;
  work_ = d_ - dn_;
  contributions_.recover(newton_context(), work_);
}

void StructureField::load_predictor() {
  // Statics only, and only when the factorization held by the linear solver is the one of the
  // last converged step (its final Newton iteration, at the step's end state up to the last
  // increment): coupling and contributions change the system outside this field's view.
  if (cfg_.dynamic || !contributions_.empty() || !cfg_.interface.empty() || !factor_current_)
    return;
  const int n = dofs_.num_dofs();
  if (fext_ == fext_n_ && fcoup_ == fcoup_n_) return;
  // R(d_n) under the new loads needs no assembly: f(d_n) is the last converged evaluation.
  Eigen::VectorXd& b = pred_r_;
  Eigen::VectorXd& x = pred_x_;
  b.resize(dofs_.num_equations());
  x.resize(dofs_.num_equations());
  for (int dof = 0; dof < n; ++dof) {
    const int eq = dofs_.equation(dof);
    if (eq >= 0) b[eq] = fext_[dof] + fcoup_[dof] - fstate_n_[dof];
  }
  try {
    newton_->linear_solver().solve(b, x);
  } catch (const core::LinearSolverError& e) {
    core::logger("structure")->warn("load predictor skipped: {}", e.what());
    return;
  }
  for (int dof = 0; dof < n; ++dof) {
    const int eq = dofs_.equation(dof);
    if (eq >= 0) d_[dof] += x[eq];
  }
}

bool StructureField::tangent_predictor() {
  const int n = dofs_.num_dofs();
  pred_dd_.setZero(n);
  bool any = false;
  for (const auto& dd : dirichlet_) {
    pred_dd_[dd.dof] = (*dd.value)(dd.X.data(), t_new_) - dn_[dd.dof];
    any = any || pred_dd_[dd.dof] != 0.0;
  }
  if (!any) return false;
  // Linearize at the step-start state: K_ff dd_f = -K_fc dd_c.
  pred_y_.setZero(n);
  predictor_dd_ = &pred_dd_;
  predictor_y_ = &pred_y_;
  evaluate(pred_r_, &K_);
  predictor_dd_ = nullptr;
  predictor_y_ = nullptr;
  if (cfg_.dynamic) {
    work_.noalias() = M_all_.eigen() * pred_dd_;
    pred_y_ += alpha_.mass_weight(dt_) * work_;
  }
  Eigen::VectorXd& b = pred_r_;  // reused: the residual is not needed any more
  Eigen::VectorXd& x = pred_x_;
  b.resize(dofs_.num_equations());
  x.resize(dofs_.num_equations());
  for (int dof = 0; dof < n; ++dof) {
    const int eq = dofs_.equation(dof);
    if (eq >= 0) b[eq] = -pred_y_[dof];
  }
  bool solved = inverted_message_.empty();
  if (solved) {
    try {
      newton_->linear_solver().factorize(K_);
      newton_->adopt_factorization(K_);
      d_factored_ = dn_;
      newton_->linear_solver().solve(b, x);
    } catch (const core::LinearSolverError& e) {
      core::logger("structure")->warn("tangent predictor skipped: {}", e.what());
      solved = false;
    }
  }
  d_ = dn_ + pred_dd_;
  if (solved)
    for (int dof = 0; dof < n; ++dof) {
      const int eq = dofs_.equation(dof);
      if (eq >= 0) d_[dof] += x[eq];
    }
  v_ = vn_;
  a_ = an_;
  return true;
}

void StructureField::set_interface_forces(const Eigen::Matrix3Xd& forces) {
  if (forces.cols() != static_cast<Eigen::Index>(interface_nodes_.size()))
    throw std::invalid_argument("StructureField: " + std::to_string(forces.cols()) +
                                " interface forces for " + std::to_string(interface_nodes_.size()) +
                                " interface nodes");
  fcoup_.setZero();
  for (size_t k = 0; k < interface_nodes_.size(); ++k)
    for (int i = 0; i < dim_; ++i) {
      const int dof = dofs_.dof(0, interface_nodes_[k], i);
      if (dof >= 0) fcoup_[dof] = forces(i, static_cast<Eigen::Index>(k));
    }
}

void StructureField::interface_state(core::InterfaceData& out) const {
  const auto n = static_cast<Eigen::Index>(interface_nodes_.size());
  out.positions.setZero(3, n);
  out.velocities.setZero(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const int node = interface_nodes_[k];
    for (int i = 0; i < dim_; ++i) {
      const int dof = dofs_.dof(0, node, i);
      out.positions(i, k) = mesh_.node(node)[i] + (dof >= 0 ? d_[dof] : 0.0);
      out.velocities(i, k) = dof >= 0 ? v_[dof] : 0.0;
    }
  }
}

core::SolveReport StructureField::solve() {
  if (!step_prepared_) throw std::logic_error("StructureField::solve: call prepare_step first");
  d_start_ = d_;
  newton_result_ = newton_->solve(*adapter_, K_);
  // A Neo-Hooke (or St. Venant-Kirchhoff) tangent may be indefinite away from equilibrium,
  // e.g. under a large load step; the automatic choice then moves from CHOLMOD to UMFPACK for
  // the rest of the run and repeats the step.
  if (!newton_result_.converged && !cfg_.linear_solver_given &&
      std::string(newton_->linear_solver().name()) == "cholmod" &&
      newton_result_.failure.find("linear solver failed") != std::string::npos) {
    core::logger("structure")
        ->warn("the tangent is not positive definite ({}); switching to umfpack",
               newton_result_.failure);
    core::LinearSolverParams lp = cfg_.linear;
    lp.kind = core::LinearSolverKind::umfpack;
    newton_ = std::make_unique<core::NewtonSolver>(cfg_.newton, core::make_linear_solver(lp),
                                                   "structure.newton");
    K_.set_symmetric(false);
    d_ = d_start_;
    begin_contributions_step();
    newton_result_ = newton_->solve(*adapter_, K_);
  }
  // The linear solver now holds the factorization of the tangent the Newton factorized last
  // (for full Newton at the last iteration's start); a Newton that factorized nothing (it
  // converged at once, or modified Newton kept an earlier factorization) leaves it as it was.
  const auto& js = adapter_->tangent_states();
  const int ft = newton_result_.factorized_tangent;
  if (newton_result_.converged && ft >= 0 && ft < static_cast<int>(js.size()))
    d_factored_ = js[static_cast<size_t>(ft)];
  factor_current_ = newton_result_.converged;
  core::SolveReport rep;
  rep.converged = newton_result_.converged;
  rep.iterations = newton_result_.iterations;
  rep.failure = newton_result_.failure;
  if (!inverted_message_.empty()) rep.failure = inverted_message_ + " (" + rep.failure + ")";
  return rep;
}

core::SolveReport StructureField::solve_step(const core::InterfaceData& input,
                                             core::InterfaceData& output) {
  // No forces given (e.g. a stand-alone run): keep the current interface forces.
  if (input.forces.cols() > 0) set_interface_forces(input.forces);
  core::SolveReport rep = solve();
  interface_state(output);
  update_interface_surface();
  return rep;
}

void StructureField::update_interface_surface() {
  for (int k = 0; k < surface_.num_nodes(); ++k)
    for (int i = 0; i < dim_; ++i) {
      const int dof = dofs_.dof(0, surface_.nodes[k], i);
      surface_.current(i, k) = surface_.reference(i, k) + (dof >= 0 ? d_[dof] : 0.0);
    }
}

void StructureField::commit_step() {
  t_ = t_new_;
  dn_ = d_;
  vn_ = v_;
  an_ = a_;
  fstate_n_ = fstate_;
  fext_n_ = fext_;
  fcoup_n_ = fcoup_;
  contributions_.commit(newton_context());
  update_interface_surface();
  step_prepared_ = false;
}

void StructureField::reject_step() {
  factor_current_ = false;
  d_ = dn_;
  v_ = vn_;
  a_ = an_;
  fstate_ = fstate_n_;
  fext_ = fext_n_;
  fcoup_ = fcoup_n_;
  t_new_ = t_;
  contributions_.reject();
  update_interface_surface();
  step_prepared_ = false;
}

bool StructureField::update_pattern() {
  if (contributions_.empty()) return false;
  // The contributions see the velocity of the current displacement.
  if (cfg_.dynamic) alpha_.update(dt_, d_, dn_, vn_, an_, v_, a_);
  return contributions_.needs_new_pattern(newton_context()) && build_pattern();
}

void StructureField::evaluate(Eigen::VectorXd& r, core::SparseMatrix* J) {
  if (J) {
    if (update_pattern() && J != &K_) J->set_pattern(K_.eigen());
    if (J->nonzeros() != K_.nonzeros())
      throw std::logic_error(
          "StructureField::evaluate: the tangent must carry the field's pattern");
  }
  r.resize(dofs_.num_equations());
  if (J) J->set_zero();
  evaluate(Eigen::Ref<Eigen::VectorXd>(r), core::MatrixBlock::of(J));
}

void StructureField::evaluate(Eigen::Ref<Eigen::VectorXd> r, const core::MatrixBlock& J) {
  const int neq = dofs_.num_equations();
  if (r.size() != neq || (J && (J.rows() != neq || J.cols() != neq)))
    throw std::logic_error("StructureField::evaluate: the target has the wrong size (" +
                           std::to_string(r.size()) + " residual rows, " +
                           std::to_string(J ? J.rows() : 0) + " matrix rows) for " +
                           std::to_string(neq) + " equations");
  if (J && !J.whole() && !contributions_.empty())
    throw std::logic_error(
        "StructureField::evaluate: Newton contributions need the field's own tangent, not a "
        "block of a larger matrix");
  if (cfg_.dynamic) alpha_.update(dt_, d_, dn_, vn_, an_, v_, a_);
  const double cK = cfg_.dynamic ? alpha_.stiffness_weight() : 1.0;
  fstate_.setZero();
  inverted_message_.clear();
  assemble_state_forces(fstate_, J, cK);
  if (cfg_.dynamic) {
    const double am = alpha_.alpha_m, af = alpha_.alpha_f;
    work_ = (1.0 - am) * a_ + am * an_;
    R_.noalias() = M_all_.eigen() * work_;
    R_ += cK * (fstate_ - fext_ - fcoup_) + af * (fstate_n_ - fext_n_ - fcoup_n_);
    if (J) mass_map_.add(M_eq_.values(), M_eq_, alpha_.mass_weight(dt_), J);
  } else {
    R_ = fstate_ - fext_ - fcoup_;
  }
  // The contributions see the complete residual and tangent (J is symmetric so far exactly
  // when symmetric_tangent() says so).
  if (!contributions_.empty()) contributions_.evaluate(newton_context(), R_, J.matrix());
  for (int dof = 0; dof < dofs_.num_dofs(); ++dof) {
    const int eq = dofs_.equation(dof);
    if (eq >= 0) r[eq] = R_[dof];
  }
}

void StructureField::apply_increment(const Eigen::VectorXd& dx, double scale) {
  for (int dof = 0; dof < dofs_.num_dofs(); ++dof) {
    const int eq = dofs_.equation(dof);
    if (eq >= 0) d_[dof] += scale * dx[eq];
  }
  contributions_.recover_from_equations(newton_context(), dx, scale);
}

std::vector<core::NewtonBlock> StructureField::NewtonAdapter::blocks() const {
  std::vector<core::NewtonBlock> b(1);
  b[0].name = "displacement";
  b[0].equations.resize(f_.dofs_.num_equations());
  for (int e = 0; e < f_.dofs_.num_equations(); ++e) b[0].equations[e] = e;
  if (f_.contributions_.has_unknowns()) b.push_back({"multipliers", {}, true});
  return b;
}

double StructureField::NewtonAdapter::state_norm(int block) const {
  if (block == 1) return f_.contributions_.unknowns_norm();
  double s = 0;
  for (int dof = 0; dof < f_.dofs_.num_dofs(); ++dof)
    if (f_.dofs_.equation(dof) >= 0) s += f_.d_[dof] * f_.d_[dof];
  return std::sqrt(s);
}

double StructureField::NewtonAdapter::condensed_increment_norm(int block) const {
  return block == 1 ? f_.contributions_.unknowns_increment_norm() : 0.0;
}

core::NewtonContext StructureField::newton_context() const {
  core::NewtonContext ctx{mesh_, dofs_, d_, cfg_.dynamic ? &v_ : nullptr};
  ctx.time = t_new_;
  ctx.dt = dt_;
  ctx.weight_new = cfg_.dynamic ? 1.0 - alpha_.alpha_f : 1.0;
  ctx.weight_old = cfg_.dynamic ? alpha_.alpha_f : 0.0;
  ctx.dim = dim_;
  ctx.iteration = newton_iteration_;
  return ctx;
}

Eigen::MatrixXd StructureField::nodal(const Eigen::VectorXd& v) const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(mesh_.num_nodes(), dim_);
  for (int n = 0; n < mesh_.num_nodes(); ++n)
    for (int i = 0; i < dim_; ++i) {
      const int dof = dofs_.dof(0, n, i);
      if (dof >= 0) out(n, i) = v[dof];
    }
  return out;
}

}  // namespace fsci::structure
