#include "fluid/FluidField.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/fem/CellPattern.hpp"
#include "core/io/XdmfWriter.hpp"
#include "core/log/Log.hpp"
#include "core/mesh/PointLocator.hpp"
#include "fluid/FluidAssembler.hpp"
#include "fluid/FluidTimeScale.hpp"
#include "fluid/StaticCondensation.hpp"
#include "fluid/TimeHistory.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::fluid {

// Newton's view of the field: residual and Jacobian at the current iterate, increments on the
// free DOFs.
class FluidField::System : public core::NewtonSystem {
 public:
  explicit System(FluidField& f) : f_(f) {}
  void evaluate(Eigen::VectorXd& r, core::SparseMatrix* J) override {
    f_.evaluate(r, J);
    if (J && f_.picard_left_ > 0) --f_.picard_left_;
  }
  void apply_increment(const Eigen::VectorXd& dx, double scale) override {
    for (size_t e = 0; e < f_.free_dofs_.size(); ++e) f_.x_[f_.free_dofs_[e]] += scale * dx[e];
    if (f_.condensation_) f_.condensation_->recover(dx, scale, f_.x_);
  }
  // Velocity and pressure are tested separately (their units differ).
  std::vector<core::NewtonBlock> blocks() const override {
    return {{"velocity", f_.vel_eqs_, false}, {"pressure", f_.p_eqs_, false}};
  }
  double state_norm(int block) const override {
    double s = 0;
    for (int e : block == 0 ? f_.vel_eqs_ : f_.p_eqs_) s += std::pow(f_.x_[f_.free_dofs_[e]], 2);
    return std::sqrt(s);
  }

 private:
  FluidField& f_;
};

namespace {

// From this Reynolds number on, a failed stationary solve names the continuation remedies.
constexpr double kStationaryRemedyReynolds = 100;

// A stationary Newton solve at a high Reynolds number often starts outside Newton's region of
// convergence (the lid-driven cavity at Re = 1000 from the Stokes solution:
// tests/fluid/verification/test_extremes.cpp): what a user does then. Empty when the solve is
// transient, was stopped by a signal, or the Reynolds number is below 100.
std::string stationary_remedy(const FluidConfig& cfg, const std::string& failure, double t) {
  if (cfg.scheme != TimeScheme::stationary || failure.find("no convergence") == std::string::npos)
    return "";
  const FlowScale f = flow_scale(cfg, t);
  if (!(f.reynolds >= kStationaryRemedyReynolds)) return "";
  return fmt::format(
      "; a stationary solve at Re = U L / nu = {:.3g} (U = {:.3g}, the largest prescribed "
      "speed; L = {:.3g}, the domain's extent) can start too far from the solution for "
      "Newton: continue in the driving data (scale the prescribed velocity by t and take "
      "time.steps: 2 to 10 up to time.end: 1, each step starting from the last), or "
      "nonlinear.picard_iterations: 5 before Newton, or march to the steady state in time "
      "(time_integration.scheme: bdf2)",
      f.reynolds, f.speed, f.length);
}

// Every cell (block, cell) with a node among `nodes`.
std::vector<std::pair<int, int>> touching_cells(const core::Mesh& mesh,
                                                const std::vector<int>& nodes) {
  std::vector<char> on(mesh.num_nodes(), 0);
  for (int n : nodes) on[n] = 1;
  std::vector<std::pair<int, int>> cells;
  for (int b = 0; b < static_cast<int>(mesh.blocks.size()); ++b)
    for (int c = 0; c < mesh.blocks[b].num_cells(); ++c) {
      bool touch = false;
      for (int n : mesh.blocks[b].cell(c)) touch = touch || on[n];
      if (touch) cells.emplace_back(b, c);
    }
  return cells;
}

}  // namespace

FluidField::FluidField(FluidConfig config) : cfg_(std::move(config)) {
  const core::Mesh& mesh = cfg_.mesh;
  const int dim = cfg_.dim;
  if (ale()) current_mesh_ = cfg_.mesh;
  dofs_.add_field({"velocity", dim, core::NodeSubset::all});
  dofs_.add_field({"pressure", 1,
                   cfg_.technology == ElementTechnology::taylor_hood ? core::NodeSubset::vertices
                                                                     : core::NodeSubset::all});
  dofs_.distribute(mesh);

  // Dirichlet DOFs; a later entry overrides an earlier one on shared nodes.
  std::vector<const core::Expression*> owner(dofs_.num_dofs(), nullptr);
  std::vector<int> owner_node(dofs_.num_dofs(), -1);
  for (const auto& bc : cfg_.dirichlet)
    for (int n : bc.nodes)
      for (int i = 0; i < dim; ++i)
        if (bc.value[i]) {
          const int d = dofs_.dof(0, n, i);
          if (d < 0) continue;
          owner[d] = &*bc.value[i];
          owner_node[d] = n;
        }
  if (cfg_.pressure_fix_position) {
    const auto& p = *cfg_.pressure_fix_position;
    double best = std::numeric_limits<double>::max();
    int bn = -1;
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      if (!dofs_.node_has_field(1, n)) continue;
      double d2 = 0;
      for (int i = 0; i < dim; ++i) d2 += std::pow(mesh.node(n)[i] - p[i], 2);
      if (d2 < best) best = d2, bn = n;
    }
    if (bn >= 0) {
      owner[dofs_.dof(1, bn, 0)] = &cfg_.pressure_fix_value;
      owner_node[dofs_.dof(1, bn, 0)] = bn;
    }
  }
  std::vector<char> prescribed(dofs_.num_dofs(), 0);
  for (int d = 0; d < dofs_.num_dofs(); ++d)
    if (owner[d]) {
      dofs_.constrain(d);
      bc_dofs_.push_back({d, owner_node[d], owner[d]});
      prescribed[d] = 1;
    }
  // The interface: its velocity DOFs are Dirichlet data of the coupling.
  if (!cfg_.interface.empty()) {
    surface_ = core::make_interface_surface(mesh, cfg_.interface, cfg_.interface);
    iface_velocity_ = Eigen::Matrix3Xd::Zero(3, surface_.num_nodes());
    for (int k = 0; k < surface_.num_nodes(); ++k)
      for (int i = 0; i < dim; ++i) {
        const int d = dofs_.dof(0, surface_.nodes[k], i);
        if (d < 0 || owner[d]) continue;
        dofs_.constrain(d);
        iface_dofs_.push_back({d, k, i});
        prescribed[d] = 1;
      }
  }
  if (cfg_.static_condensation) {
    condensation_ = std::make_unique<StaticCondensation>(mesh, dofs_, prescribed);
    if (condensation_->empty()) condensation_.reset();
  }
  dofs_.number_equations();
  free_dofs_.assign(dofs_.num_equations(), -1);
  for (int d = 0; d < dofs_.num_dofs(); ++d)
    if (dofs_.equation(d) >= 0) free_dofs_[dofs_.equation(d)] = d;
  dofs_.define_index_set("velocity", dofs_.field_dofs(0));
  dofs_.define_index_set("pressure", dofs_.field_dofs(1));
  {
    std::vector<int> bc;
    for (const auto& b : bc_dofs_) bc.push_back(b.dof);
    dofs_.define_index_set("dirichlet", std::move(bc));
  }
  vel_eqs_ = dofs_.index_set_equations("velocity");
  p_eqs_ = dofs_.index_set_equations("pressure");
  J_.set_label("fluid Jacobian");
  core::build_pattern(mesh, dofs_, J_);

  // The assembler integrates over the current configuration (ALE: the moved copy).
  assembler_ = std::make_unique<FluidAssembler>(current_mesh(), dofs_, cfg_.technology,
                                                cfg_.quadrature_degree);
  assembler_->set_condensation(condensation_.get());
  newton_ = std::make_unique<core::NewtonSolver>(cfg_.newton, core::make_linear_solver(cfg_.linear),
                                                 "fluid.newton");
  system_ = std::make_unique<System>(*this);

  // Enclosed flow: a pinned pressure and every boundary node's velocity prescribed.
  if (cfg_.pressure_fix_position) {
    const core::CellBlock boundary = core::extract_boundary(mesh);
    bool enclosed = boundary.num_cells() > 0;
    for (int f = 0; f < boundary.num_cells() && enclosed; ++f)
      for (int n : boundary.cell(f))
        for (int i = 0; i < dim; ++i)
          enclosed = enclosed && dofs_.is_constrained(dofs_.dof(0, n, i));
    if (enclosed) {
      Eigen::VectorXd w_all = Eigen::VectorXd::Zero(dofs_.num_dofs());
      assembler_->add_pressure_integrals(w_all);
      volume_ = w_all.sum();
      pressure_weights_ = Eigen::VectorXd::Zero(dofs_.num_equations());
      for (int e : p_eqs_) pressure_weights_[e] = w_all[free_dofs_[e]];
    }
  }

  // Reaction-force cells: every cell with a node on the monitored boundary (or interface).
  for (const auto& fm : cfg_.forces) force_cells_.push_back(touching_cells(mesh, fm.nodes));
  iface_cells_ = touching_cells(mesh, surface_.nodes);
  forces_.assign(cfg_.forces.size(), {0, 0, 0});
  if (ale()) {
    mesh_motion_ = std::make_unique<MeshMotion>(mesh, surface_.nodes, cfg_.ale);
    for (Eigen::VectorXd* v : {&dm_, &dm_n_, &dm_nm1_, &wm_n_, &hm_})
      v->setZero(static_cast<Eigen::Index>(mesh.num_nodes()) * dim);
    grid_velocity_.setZero(dofs_.num_dofs());
  }
  if (!cfg_.points.empty()) locator_ = std::make_unique<core::PointLocator>(mesh, 1e-8);
  point_values_.assign(cfg_.points.size(), std::numeric_limits<double>::quiet_NaN());

  // Initial state at t_start.
  x_ = Eigen::VectorXd::Zero(dofs_.num_dofs());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double* X = mesh.node(n);
    if (!cfg_.initial_velocity.empty())
      for (int i = 0; i < dim; ++i) {
        const int d = dofs_.dof(0, n, i);
        if (d >= 0) x_[d] = cfg_.initial_velocity[i](X, cfg_.t_start);
      }
    const int d = dofs_.dof(1, n, 0);
    if (d >= 0 && cfg_.initial_pressure) x_[d] = (*cfg_.initial_pressure)(X, cfg_.t_start);
  }
  t_n_ = t_new_ = cfg_.t_start;
  stokes_pending_ = cfg_.stokes_initial_guess;
  apply_dirichlet(cfg_.t_start);
  x_n_ = x_;
  x_nm1_ = x_;
  udot_n_ = Eigen::VectorXd::Zero(dofs_.num_dofs());
  hist_ = Eigen::VectorXd::Zero(dofs_.num_dofs());
  kp_ = kernel_params();
  core::logger("fluid")->info(
      "{} nodes, {} DOFs ({} equations, {} condensed), {} cells, {} elements, quadrature "
      "degree {}",
      mesh.num_nodes(), dofs_.num_dofs(), dofs_.num_equations(),
      condensation_ ? condensation_->num_condensed_dofs() : 0, mesh.num_cells(),
      cfg_.technology == ElementTechnology::taylor_hood ? "Taylor-Hood" : "stabilized",
      assembler_->quadrature_degree());
}

FluidField::~FluidField() = default;

KernelParams FluidField::kernel_params() const {
  KernelParams kp;
  kp.density = cfg_.density;
  kp.viscosity = cfg_.viscosity;
  kp.form = cfg_.viscous_form;
  kp.stab = cfg_.stabilization;
  return kp;
}

void FluidField::apply_dirichlet(double t) {
  for (const auto& b : bc_dofs_) x_[b.dof] = (*b.value)(cfg_.mesh.node(b.node), t);
  set_interface_values();
}

void FluidField::set_interface_values() {
  for (const auto& b : iface_dofs_) x_[b.dof] = iface_velocity_(b.component, b.column);
}

bool FluidField::move_mesh(const Eigen::VectorXd& d, std::string* why) {
  if (!ale())
    throw std::logic_error("FluidField::move_mesh: the mesh is fixed (mesh_motion: fixed)");
  std::pair<int, int> worst{-1, -1};
  const double q = min_jacobian_ratio(cfg_.mesh, d, &worst);
  if (!(q > 0)) {
    if (why) {
      const auto& b = cfg_.mesh.blocks[worst.first];
      const auto nodes = b.cell(worst.second);
      double c[3] = {0, 0, 0};
      for (int n : nodes)
        for (int i = 0; i < cfg_.dim; ++i)
          c[i] += (cfg_.mesh.node(n)[i] + d[n * cfg_.dim + i]) / nodes.size();
      *why = fmt::format(
          "the ALE mesh inverts: cell {} of block '{}' near ({:.4g}, {:.4g}{}) has det J / det J_0 "
          "= {:.3g} after moving the interface (the interface moved too far for the mesh motion: "
          "refine the mesh near the interface or stiffen the mesh motion, "
          "fluid.ale.distance_stiffening; "
          "or the coupling iteration is diverging)",
          worst.second, b.name, c[0], c[1], cfg_.dim == 3 ? fmt::format(", {:.4g}", c[2]) : "", q);
    }
    return false;
  }
  dm_ = d;
  const int dim = cfg_.dim;
  for (int n = 0; n < cfg_.mesh.num_nodes(); ++n)
    for (int i = 0; i < dim; ++i) {
      current_mesh_.node(n)[i] = cfg_.mesh.node(n)[i] + d[n * dim + i];
      const int dof = dofs_.dof(0, n, i);
      grid_velocity_[dof] = has_hist_ ? kp_.alpha0 * d[n * dim + i] - hm_[n * dim + i] : 0.0;
    }
  return true;
}

void FluidField::prepare_step(double t_new, double dt) {
  t_new_ = t_new;
  dt_ = dt;
  const bool tau_convective = kp_.tau_convective;
  kp_ = kernel_params();
  kp_.tau_convective = tau_convective;
  has_hist_ = false;
  const bool first = steps_done_ == 0 && cfg_.start_with_backward_euler;
  if (cfg_.scheme == TimeScheme::theta || cfg_.scheme == TimeScheme::bdf2) {
    has_hist_ = true;
    // BDF2 starts with a backward Euler step (no second level yet).
    const TimeHistory th =
        time_history(cfg_.scheme, cfg_.theta, first || steps_done_ == 0, dt, dt_prev_);
    kp_.alpha0 = th.alpha0;
    hist_ = th.history(x_n_, x_nm1_, udot_n_);
    kp_.tau_dt = cfg_.stabilization.include_dt ? dt : 0.0;
    // The grid velocity's history, by the same rule as the velocity's.
    if (ale()) hm_ = th.history(dm_n_, dm_nm1_, wm_n_);
  }
  x_ = x_n_;
  // Linear extrapolation in time as the Newton predictor of transient steps (saves about one
  // iteration per step); stationary continuation starts from the last solution.
  if (has_hist_ && steps_done_ > 0 && dt_prev_ > 0) x_ += (dt / dt_prev_) * (x_n_ - x_nm1_);
  if (ale()) move_mesh(dm_n_);  // the step starts on the last mesh (its grid velocity now)
  apply_dirichlet(t_new);
}

void FluidField::evaluate(Eigen::VectorXd& r, core::SparseMatrix* J) {
  r.resize(dofs_.num_equations());
  if (J) J->set_zero();
  evaluate(Eigen::Ref<Eigen::VectorXd>(r), core::MatrixBlock::of(J));
}

void FluidField::evaluate(Eigen::Ref<Eigen::VectorXd> r, const core::MatrixBlock& J) {
  const int neq = dofs_.num_equations();
  if (r.size() != neq || (J && (J.rows() != neq || J.cols() != neq)))
    throw std::logic_error("FluidField::evaluate: the target has the wrong size (" +
                           std::to_string(r.size()) + " residual rows, " +
                           std::to_string(J ? J.rows() : 0) + " matrix rows) for " +
                           std::to_string(neq) + " equations");
  KernelParams kp = kp_;
  kp.newton = cfg_.linearization == Linearization::newton && picard_left_ == 0;
  kp.convection = !stokes_mode_;
  r.setZero();
  FluidAssembler::State s;
  s.x = &x_;
  s.hist = has_hist_ ? &hist_ : nullptr;
  s.grid_velocity = ale() ? &grid_velocity_ : nullptr;
  s.time = t_new_;
  s.body = cfg_.body_force.empty() ? nullptr : &cfg_.body_force;
  assembler_->assemble(kp, s, J, r);
  for (const auto& tr : cfg_.traction)
    assembler_->add_traction(*current_mesh().find_face_set(tr.boundary), tr.value, t_new_, r.data(),
                             nullptr);
  // Compatible continuity equations of an enclosed flow (see the header).
  if (pressure_weights_.size() > 0)
    r -= (assembler_->divergence_integral(x_) / volume_) * pressure_weights_;
}

core::SolveReport FluidField::solve_step(const core::InterfaceData& input,
                                         core::InterfaceData& output) {
  auto log = core::logger("fluid");
  core::SolveReport rep;
  const auto n_iface = static_cast<Eigen::Index>(surface_.num_nodes());
  for (const Eigen::Matrix3Xd* m : {&input.velocities, &input.positions})
    if (m->cols() > 0 && m->cols() != n_iface)
      throw std::invalid_argument("fluid: interface input has " + std::to_string(m->cols()) +
                                  " columns for " + std::to_string(n_iface) + " interface nodes");
  if (ale() && input.positions.cols() > 0) {
    // ALE: the interface nodes to the given positions, the interior by the mesh motion.
    Eigen::VectorXd d;
    mesh_motion_->solve(input.positions - surface_.reference, d);
    std::string why;
    if (!move_mesh(d, &why)) {
      rep.failure = "fluid: " + why;
      return rep;
    }
  }
  if (input.positions.cols() > 0) surface_.current = input.positions;
  if (ale() && cfg_.interface_velocity == InterfaceVelocity::mesh) {
    // u = w on the moving interface, by the fluid's own time scheme.
    for (Eigen::Index k = 0; k < n_iface; ++k)
      for (int i = 0; i < cfg_.dim; ++i)
        iface_velocity_(i, k) = grid_velocity_[dofs_.dof(0, surface_.nodes[k], i)];
  } else if (input.velocities.cols() > 0) {
    iface_velocity_ = input.velocities;
  }
  set_interface_values();
  if (stokes_pending_) {
    // One linear Stokes solve from the Dirichlet data: a divergence-free start for Newton,
    // once, in the first step (not again in every coupling iteration of that step).
    stokes_pending_ = false;
    stokes_mode_ = true;
    Eigen::VectorXd r, dx(dofs_.num_equations());
    evaluate(r, &J_);
    stokes_mode_ = false;
    try {
      newton_->linear_solver().factorize(J_);
      newton_->linear_solver().solve(r, dx);
    } catch (const core::LinearSolverError& e) {
      rep.failure = std::string("fluid: Stokes initial guess failed: ") + e.what();
      return rep;
    }
    dx = -dx;  // the Newton direction, as apply_increment() expects it
    system_->apply_increment(dx, 1.0);
  }
  picard_left_ = cfg_.picard_iterations;
  last_newton_ = newton_->solve(*system_, J_);
  picard_left_ = 0;
  rep.converged = last_newton_.converged;
  rep.iterations = last_newton_.iterations;
  last_iterations_ = last_newton_.iterations;
  if (!rep.converged)
    rep.failure =
        "fluid: " + last_newton_.failure + stationary_remedy(cfg_, last_newton_.failure, t_new_);
  log->debug("fluid step t = {}: {} iterations, |r| = {:.3e}", t_new_, rep.iterations,
             last_newton_.residual_norms.empty() ? 0.0 : last_newton_.residual_norms.back());
  if (!cfg_.interface.empty()) output.forces = interface_forces();
  return rep;
}

void FluidField::commit_step() {
  if (has_hist_) {
    udot_n_ = kp_.alpha0 * x_ - hist_;
    for (int n = 0; n < cfg_.mesh.num_nodes(); ++n) {
      const int d = dofs_.dof(1, n, 0);
      if (d >= 0) udot_n_[d] = 0;
    }
  } else {
    udot_n_.setZero();
  }
  x_nm1_ = x_n_;
  x_n_ = x_;
  if (ale()) {
    wm_n_ = has_hist_ ? Eigen::VectorXd(kp_.alpha0 * dm_ - hm_) : Eigen::VectorXd::Zero(dm_.size());
    dm_nm1_ = dm_n_;
    dm_n_ = dm_;
  }
  dt_prev_ = dt_;
  t_n_ = t_new_;
  ++steps_done_;
  compute_monitors();
}

void FluidField::reject_step() {
  x_ = x_n_;
  t_new_ = t_n_;
  // A rejected first step starts again from the Dirichlet data: redo the Stokes guess.
  if (steps_done_ == 0) stokes_pending_ = cfg_.stokes_initial_guess;
  if (ale()) {
    has_hist_ = false;
    move_mesh(dm_n_);
    surface_.current = surface_.reference;
    for (Eigen::Index k = 0; k < surface_.num_nodes(); ++k)
      for (int i = 0; i < cfg_.dim; ++i)
        surface_.current(i, k) += dm_n_[surface_.nodes[k] * cfg_.dim + i];
  }
}

void FluidField::reaction_residual(const std::vector<std::pair<int, int>>& cells,
                                   Eigen::VectorXd& r_all) const {
  r_all.setZero(dofs_.num_dofs());
  FluidAssembler::State s;
  s.x = &x_;
  s.hist = has_hist_ ? &hist_ : nullptr;
  s.grid_velocity = ale() ? &grid_velocity_ : nullptr;
  s.time = t_new_;
  s.body = cfg_.body_force.empty() ? nullptr : &cfg_.body_force;
  assembler_->cell_residuals(kp_, s, cells, r_all);
  for (const auto& tr : cfg_.traction)
    assembler_->add_traction(*current_mesh().find_face_set(tr.boundary), tr.value, t_new_, nullptr,
                             r_all.data());
}

namespace {

// The residual at a Dirichlet node is what the boundary does on the fluid (n.sigma with the
// fluid's outward normal); the force of the fluid on the boundary is its negative.
std::array<double, 3> summed_force(const core::DofMap& dofs, const std::vector<int>& nodes, int dim,
                                   const Eigen::VectorXd& r_all) {
  std::array<double, 3> F{0, 0, 0};
  for (int n : nodes)
    for (int i = 0; i < dim; ++i) F[i] -= r_all[dofs.dof(0, n, i)];
  return F;
}

}  // namespace

std::array<double, 3> FluidField::reaction_force(const std::vector<int>& nodes) const {
  Eigen::VectorXd r_all;
  reaction_residual(touching_cells(cfg_.mesh, nodes), r_all);
  return summed_force(dofs_, nodes, cfg_.dim, r_all);
}

Eigen::Matrix3Xd FluidField::interface_forces() const {
  Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Zero(3, surface_.num_nodes());
  if (surface_.num_nodes() == 0) return F;
  Eigen::VectorXd r_all;
  reaction_residual(iface_cells_, r_all);
  for (int k = 0; k < surface_.num_nodes(); ++k)
    for (int i = 0; i < cfg_.dim; ++i) F(i, k) = -r_all[dofs_.dof(0, surface_.nodes[k], i)];
  return F;
}

void FluidField::compute_monitors() {
  Eigen::VectorXd r_all;
  for (size_t m = 0; m < cfg_.forces.size(); ++m) {
    reaction_residual(force_cells_[m], r_all);
    forces_[m] = summed_force(dofs_, cfg_.forces[m].nodes, cfg_.dim, r_all);
  }
  if (!cfg_.points.empty()) {
    const auto p = nodal_pressure();
    const auto u = nodal_velocity();
    for (size_t k = 0; k < cfg_.points.size(); ++k) {
      const auto& pm = cfg_.points[k];
      auto loc = locator_->locate(pm.position);
      double v = std::numeric_limits<double>::quiet_NaN();
      if (loc) {
        if (pm.quantity == PointQuantity::pressure) {
          locator_->evaluate(*loc, p, 1, &v);
        } else {
          double uv[3] = {0, 0, 0};
          locator_->evaluate(*loc, u, cfg_.dim, uv);
          v = uv[static_cast<int>(pm.quantity) - 1];
        }
      }
      point_values_[k] = v;
    }
  }
}

std::array<double, 3> FluidField::force(const std::string& prefix) const {
  for (size_t m = 0; m < cfg_.forces.size(); ++m)
    if (cfg_.forces[m].prefix == prefix) return forces_[m];
  throw std::invalid_argument("fluid: no force monitor with prefix '" + prefix + "'");
}

std::vector<std::string> FluidField::monitor_columns() const {
  std::vector<std::string> cols;
  for (const auto& f : cfg_.forces) {
    for (const char* c : {"drag", "lift"}) cols.push_back(f.prefix + c);
    if (cfg_.dim == 3) cols.push_back(f.prefix + "side");
    for (const char* c : {"c_d", "c_l"}) cols.push_back(f.prefix + c);
    if (cfg_.dim == 3) cols.push_back(f.prefix + "c_s");
  }
  for (const auto& p : cfg_.points) cols.push_back(p.name);
  cols.push_back("fluid_iterations");
  return cols;
}

void FluidField::monitor(std::map<std::string, double>& row) const {
  for (size_t m = 0; m < cfg_.forces.size(); ++m) {
    const auto& f = cfg_.forces[m];
    const auto& F = forces_[m];
    const double q = 0.5 * cfg_.density * f.reference_velocity * f.reference_velocity *
                     f.reference_length * f.depth;
    row[f.prefix + "drag"] = F[0];
    row[f.prefix + "lift"] = F[1];
    row[f.prefix + "c_d"] = F[0] / q;
    row[f.prefix + "c_l"] = F[1] / q;
    if (cfg_.dim == 3) {
      row[f.prefix + "side"] = F[2];
      row[f.prefix + "c_s"] = F[2] / q;
    }
  }
  for (size_t k = 0; k < cfg_.points.size(); ++k) row[cfg_.points[k].name] = point_values_[k];
  row["fluid_iterations"] = last_iterations_;
}

}  // namespace fsci::fluid
