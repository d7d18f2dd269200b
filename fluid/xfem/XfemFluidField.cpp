#include "fluid/xfem/XfemFluidField.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "core/io/XdmfWriter.hpp"
#include "core/log/Log.hpp"
#include "core/mesh/PointLocator.hpp"
#include "fluid/FluidAssembler.hpp"
#include "fluid/TimeHistory.hpp"
#include "fluid/xfem/HistoryTransfer.hpp"
#include "fluid/xfem/XfemAssembler.hpp"

namespace fsci::fluid::xfem {

class XfemFluidField::System : public core::NewtonSystem {
 public:
  explicit System(XfemFluidField& f) : f_(f) {}
  void evaluate(Eigen::VectorXd& r, core::SparseMatrix* J) override { f_.evaluate(r, J); }
  void apply_increment(const Eigen::VectorXd& dx, double scale) override {
    for (size_t e = 0; e < f_.free_dofs_.size(); ++e) f_.x_[f_.free_dofs_[e]] += scale * dx[e];
  }

 private:
  XfemFluidField& f_;
};

XfemFluidField::XfemFluidField(XfemConfig config) : cfg_(std::move(config)) {
  const FluidConfig& fc = cfg_.fluid;
  const core::Mesh& mesh = fc.mesh;
  const int dim = fc.dim;
  dofs_.add_field({"velocity", dim, core::NodeSubset::all});
  dofs_.add_field({"pressure", 1,
                   fc.technology == ElementTechnology::taylor_hood ? core::NodeSubset::vertices
                                                                   : core::NodeSubset::all});
  dofs_.distribute(mesh);
  std::vector<const core::Expression*> owner(dofs_.num_dofs(), nullptr);
  std::vector<int> owner_node(dofs_.num_dofs(), -1);
  for (const auto& bc : fc.dirichlet)
    for (int n : bc.nodes)
      for (int i = 0; i < dim; ++i)
        if (bc.value[i]) {
          const int d = dofs_.dof(0, n, i);
          owner[d] = &*bc.value[i];
          owner_node[d] = n;
        }
  dirichlet_.assign(dofs_.num_dofs(), 0);
  for (int d = 0; d < dofs_.num_dofs(); ++d)
    if (owner[d]) {
      bc_dofs_.push_back({d, owner_node[d], owner[d]});
      dirichlet_[d] = 1;
    }

  assembler_ = std::make_unique<XfemAssembler>(mesh, dofs_, fc.technology, fc.quadrature_degree,
                                               cfg_.params);
  boundary_ = std::make_unique<FluidAssembler>(mesh, dofs_, fc.technology, fc.quadrature_degree);
  cut_ = std::make_unique<cut::CutMesh>(mesh);
  for (const auto& b : cfg_.bodies) bodies_.push_back(make_body(b, dim));
  if (cfg_.coupled_surface) {
    // The coupled structure's surface, embedded after the config's bodies. bodies_ does not
    // grow after this: the cut keeps pointers to the surfaces.
    coupled_surface_ = *cfg_.coupled_surface;
    closure_ = std::make_unique<SurfaceClosure>(coupled_surface_, dim);
    EmbeddedInterface e;
    e.name = "coupled";
    e.surface = closure_->closed();
    e.velocity = Eigen::Matrix3Xd::Zero(3, e.surface.num_nodes());
    coupled_ = static_cast<int>(bodies_.size());
    bodies_.push_back(std::move(e));
    if (closure_->added())
      core::logger("fluid")->info(
          "XFEM fluid: the coupled surface is open; closed by one face between its free ends "
          "(fluid/xfem/SurfaceClosure.hpp)");
  }
  newton_ = std::make_unique<core::NewtonSolver>(fc.newton, core::make_linear_solver(fc.linear),
                                                 "fluid.newton");
  system_ = std::make_unique<System>(*this);
  if (!fc.points.empty()) locator_ = std::make_unique<core::PointLocator>(mesh, 1e-8);
  point_values_.assign(fc.points.size(), std::numeric_limits<double>::quiet_NaN());
  forces_.assign(bodies_.size(), {0, 0, 0});

  x_ = Eigen::VectorXd::Zero(dofs_.num_dofs());
  t_n_ = t_new_ = fc.t_start;
  recut(fc.t_start);
  active_n_ = active_;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double* X = mesh.node(n);
    if (!fc.initial_velocity.empty())
      for (int i = 0; i < dim; ++i) x_[dofs_.dof(0, n, i)] = fc.initial_velocity[i](X, fc.t_start);
    const int d = dofs_.dof(1, n, 0);
    if (d >= 0 && fc.initial_pressure) x_[d] = (*fc.initial_pressure)(X, fc.t_start);
  }
  apply_dirichlet(fc.t_start);
  x_n_ = x_nm1_ = x_;
  udot_n_ = Eigen::VectorXd::Zero(dofs_.num_dofs());
  hist_ = Eigen::VectorXd::Zero(dofs_.num_dofs());
  kp_ = kernel_params();
  const auto& st = cut_->statistics();
  core::logger("fluid")->info(
      "XFEM fluid ({}): {} nodes ({} with fluid), {} cells ({} cut), {} DOFs ({} equations)",
      cfg_.params.method == EmbeddedMethod::nitsche ? "Nitsche" : "stress-based multiplier",
      mesh.num_nodes(), num_active_nodes(), mesh.num_cells(), st.cut_cells, dofs_.num_dofs(),
      dofs_.num_equations());
}

XfemFluidField::~XfemFluidField() = default;

KernelParams XfemFluidField::kernel_params() const {
  KernelParams kp;
  kp.density = cfg_.fluid.density;
  kp.viscosity = cfg_.fluid.viscosity;
  kp.form = cfg_.fluid.viscous_form;
  kp.stab = cfg_.fluid.stabilization;
  return kp;
}

int XfemFluidField::num_active_nodes() const {
  int n = 0;
  for (char a : active_) n += a != 0;
  return n;
}

void XfemFluidField::recut(double t) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<cut::CutInterface> ifs;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    // The config's bodies move as prescribed; the coupled surface is where the coupling put it.
    if (b < cfg_.bodies.size()) move_body(cfg_.bodies[b], cfg_.fluid.t_start, t, bodies_[b]);
    ifs.push_back({&bodies_[b].surface, bodies_[b].fluid_on_negative_side});
  }
  cut_->cut(ifs);
  rules_.build(*cut_, cfg_.fluid.technology, cfg_.params);
  // Dirichlet values at the interface points: the bodies' velocities at the faces' points.
  const auto rs = rules_.rules();
  g_.assign(rs.size(), {});
  for (size_t i = 0; i < rs.size(); ++i) {
    const auto& br = rs[i].boundary;
    g_[i].assign(3 * static_cast<size_t>(br.size()), 0.0);
    for (int q = 0; q < br.size(); ++q)
      bodies_[br.surface[q]].velocity_at(br.face[q], &br.eta[2 * q], &g_[i][3 * q]);
  }
  // Ghost-penalty faces: interior faces of a cut cell between two cells that hold fluid.
  ghost_faces_.clear();
  const auto& faces = assembler_->faces();
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    const int a = faces[f].cell[0], b = faces[f].cell[1];
    if (!cut_->has_fluid(a) || !cut_->has_fluid(b)) continue;
    if (rules_.find(a) || rules_.find(b)) ghost_faces_.push_back(f);
  }
  patches_.clear();
  if (cfg_.params.method == EmbeddedMethod::lagrange_multiplier)
    patches_ = build_stress_patches(rules_);
  CutData d;
  d.cut = cut_.get();
  d.rules = &rules_;
  d.patches = &patches_;
  d.ghost_faces = &ghost_faces_;
  d.g = &g_;
  assembler_->set_cut(d);
  // The DOF set: nodes of cells with fluid.
  const core::Mesh& mesh = cfg_.fluid.mesh;
  std::vector<char> act(mesh.num_nodes(), 0);
  int cid = 0;
  for (const auto& blk : mesh.blocks)
    for (int c = 0; c < blk.num_cells(); ++c, ++cid)
      if (cut_->has_fluid(cid))
        for (int n : blk.cell(c)) act[n] = 1;
  const bool changed = act != active_;
  std::vector<char> old = std::move(active_);
  active_ = std::move(act);
  // The iterate is extended from the previous cut; the history vectors always from the cut of
  // t_n, where they are valid: a coupling iteration that re-cuts never extends values that an
  // earlier iteration extended (a node active at t_n keeps its own history).
  if (!history_) history_ = std::make_unique<HistoryTransfer>(mesh);
  if (!old.empty() && changed) history_->extend(old, active_, dofs_, {&x_});
  newly_active_ = 0;
  if (!active_n_.empty() && active_ != active_n_)
    newly_active_ = history_->extend(active_n_, active_, dofs_, {&x_n_, &x_nm1_, &udot_n_});
  renumber();
  cut_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void XfemFluidField::renumber() {
  dofs_.unconstrain_all();
  for (int d = 0; d < dofs_.num_dofs(); ++d)
    if (dirichlet_[d]) dofs_.constrain(d);
  const core::Mesh& mesh = cfg_.fluid.mesh;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (active_[n]) continue;
    for (int f = 0; f < dofs_.num_fields(); ++f)
      for (int c = 0; c < dofs_.field(f).components; ++c) {
        const int d = dofs_.dof(f, n, c);
        if (d >= 0) dofs_.constrain(d);
      }
  }
  dofs_.number_equations();
  free_dofs_.assign(dofs_.num_equations(), -1);
  for (int d = 0; d < dofs_.num_dofs(); ++d)
    if (dofs_.equation(d) >= 0) free_dofs_[dofs_.equation(d)] = d;
  assembler_->pattern(J_);
}

void XfemFluidField::apply_dirichlet(double t) {
  for (const auto& b : bc_dofs_) x_[b.dof] = (*b.value)(cfg_.fluid.mesh.node(b.node), t);
}

void XfemFluidField::prepare_step(double t_new, double dt) {
  const FluidConfig& fc = cfg_.fluid;
  t_new_ = t_new;
  dt_ = dt;
  kp_ = kernel_params();
  has_hist_ = false;
  x_ = x_n_;
  solves_in_step_ = 0;
  recut(t_new);  // new DOF set; history of newly physical nodes extended
  const bool first = steps_done_ == 0 && fc.start_with_backward_euler;
  if (fc.scheme == TimeScheme::theta || fc.scheme == TimeScheme::bdf2) {
    has_hist_ = true;
    th_ = time_history(fc.scheme, fc.theta, first || steps_done_ == 0, dt, dt_prev_);
    kp_.alpha0 = th_.alpha0;
    hist_ = th_.history(x_n_, x_nm1_, udot_n_);
    kp_.tau_dt = fc.stabilization.include_dt ? dt : 0.0;
  }
  x_ = x_n_;
  if (has_hist_ && steps_done_ > 0 && dt_prev_ > 0) x_ += (dt / dt_prev_) * (x_n_ - x_nm1_);
  apply_dirichlet(t_new);
}

void XfemFluidField::evaluate(Eigen::VectorXd& r, core::SparseMatrix* J) {
  KernelParams kp = kp_;
  kp.newton = cfg_.fluid.linearization == Linearization::newton;
  r.setZero(dofs_.num_equations());
  if (J) J->set_zero();
  XfemAssembler::State s;
  s.x = &x_;
  s.hist = has_hist_ ? &hist_ : nullptr;
  s.time = t_new_;
  s.body = cfg_.fluid.body_force.empty() ? nullptr : &cfg_.fluid.body_force;
  assembler_->assemble(kp, s, J, &r);
  for (const auto& tr : cfg_.fluid.traction)
    boundary_->add_traction(*cfg_.fluid.mesh.find_face_set(tr.boundary), tr.value, t_new_, r.data(),
                            nullptr);
}

const core::SparseMatrix& XfemFluidField::assemble_jacobian() {
  Eigen::VectorXd r;
  evaluate(r, &J_);
  return J_;
}

void XfemFluidField::set_coupled_interface(const core::InterfaceData& input) {
  const int n = coupled_surface_.num_nodes();
  const Eigen::Matrix3Xd v =
      input.velocities.cols() == n ? input.velocities : Eigen::Matrix3Xd::Zero(3, n);
  coupled_surface_.current = input.positions;
  closure_->update(input.positions, v, bodies_[coupled_].velocity);
  bodies_[coupled_].surface.current = closure_->closed().current;
}

core::SolveReport XfemFluidField::solve_step(const core::InterfaceData& input,
                                             core::InterfaceData& output) {
  core::SolveReport rep;
  if (coupled_ >= 0 && input.positions.cols() > 0) {
    // The structure's surface where this coupling iteration puts it: re-cut, new DOF set,
    // history of the new nodes from t_n, Dirichlet data at the new boundary-cell points.
    set_coupled_interface(input);
    recut(t_new_);
    if (has_hist_) hist_ = th_.history(x_n_, x_nm1_, udot_n_);
    apply_dirichlet(t_new_);
  }
  // The Stokes start only for the first solve of the run: later coupling iterations start from
  // the previous iterate, which is closer.
  if (cfg_.fluid.stokes_initial_guess && steps_done_ == 0 && solves_in_step_++ == 0) {
    // One Stokes solve from the Dirichlet data: a divergence-free start for Newton.
    const bool conv = kp_.convection;
    kp_.convection = false;
    Eigen::VectorXd r, dx(dofs_.num_equations());
    evaluate(r, &J_);
    kp_.convection = conv;
    try {
      newton_->linear_solver().factorize(J_);
      newton_->linear_solver().solve(r, dx);
    } catch (const core::LinearSolverError& e) {
      rep.failure = std::string("fluid: Stokes initial guess failed: ") + e.what();
      return rep;
    }
    system_->apply_increment(-dx, 1.0);
  }
  last_newton_ = newton_->solve(*system_, J_);
  rep.converged = last_newton_.converged;
  rep.iterations = last_newton_.iterations;
  last_iterations_ = last_newton_.iterations;
  if (!rep.converged) rep.failure = "fluid: " + last_newton_.failure;
  if (coupled_ >= 0) output.forces = coupled_nodal_forces();
  return rep;
}

}  // namespace fsci::fluid::xfem
