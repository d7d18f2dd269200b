#include "coupling/monolithic/Monolithic.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/la/BlockKrylovSolver.hpp"
#include "core/log/Log.hpp"
#include "fluid/FluidField.hpp"
#include "fluid/ale/MeshMotion.hpp"
#include "spdlog/fmt/fmt.h"
#include "structure/StructureField.hpp"

namespace fsci::coupling {

// The coupled system as Newton sees it: unknowns [s | f | m], blocks displacement, velocity,
// pressure, mesh.
class Monolithic::System : public core::NewtonSystem {
 public:
  explicit System(Monolithic& m) : m_(m) {}

  void evaluate(Eigen::VectorXd& r, core::SparseMatrix* J) override {
    r.resize(m_.n_);
    if (!m_.motion_failure_.empty()) {  // the last increment inverted a cell
      r.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    // The fields evaluate into their diagonal blocks of the coupled matrix.
    core::BlockMatrix& A = *m_.A_;
    if (J) {
      if (J != &A.matrix())
        throw std::logic_error("Monolithic: Newton's matrix is not the block system");
      A.set_zero();
    }
    m_.f_.evaluate(r.segment(m_.ns_, m_.nf_), J ? A.block(1, 1) : core::MatrixBlock());
    // The fluid's forces on its interface, conservatively onto the structure's nodes.
    Eigen::Matrix3Xd fs;
    m_.map_.conservative(m_.f_.interface_forces(), fs);
    m_.s_.set_interface_forces(fs);
    m_.s_.evaluate(r.segment(0, m_.ns_), J ? A.block(0, 0) : core::MatrixBlock());
    // Mesh motion: K_mm d_m + K_mG d_G (zero after every full step; the motion is linear).
    const fluid::MeshMotion& mm = m_.f_.mesh_motion();
    Eigen::VectorXd dI(m_.nm_), dG(static_cast<Eigen::Index>(m_.iface_.size()));
    for (size_t md = 0; md < m_.motion_eq_.size(); ++md) {
      if (m_.motion_eq_[md] >= 0) dI[m_.motion_eq_[md]] = m_.d_mesh_[static_cast<Eigen::Index>(md)];
      if (m_.motion_iface_[md] >= 0)
        dG[m_.motion_iface_[md]] = m_.d_mesh_[static_cast<Eigen::Index>(md)];
    }
    r.segment(m_.ns_ + m_.nf_, m_.nm_) =
        mm.interior_matrix().eigen() * dI + mm.interface_coupling() * dG;
    if (J) m_.assemble_coupling(A);
  }

  void apply_increment(const Eigen::VectorXd& dx, double scale) override {
    m_.s_.apply_increment(dx.segment(0, m_.ns_), scale);
    m_.f_.apply_increment(dx.segment(m_.ns_, m_.nf_), scale);
    for (size_t md = 0; md < m_.motion_eq_.size(); ++md)
      if (m_.motion_eq_[md] >= 0)
        m_.d_mesh_[static_cast<Eigen::Index>(md)] +=
            scale * dx[m_.ns_ + m_.nf_ + m_.motion_eq_[md]];
    m_.move_fluid_mesh(false);
  }

  std::vector<core::NewtonBlock> blocks() const override {
    std::vector<core::NewtonBlock> b(4);
    b[0].name = "displacement";
    for (int e = 0; e < m_.ns_; ++e) b[0].equations.push_back(e);
    b[1].name = "velocity";
    for (int e : m_.f_.velocity_equations()) b[1].equations.push_back(m_.ns_ + e);
    b[2].name = "pressure";
    for (int e : m_.f_.pressure_equations()) b[2].equations.push_back(m_.ns_ + e);
    b[3].name = "mesh";
    for (int e = 0; e < m_.nm_; ++e) b[3].equations.push_back(m_.ns_ + m_.nf_ + e);
    return b;
  }

  double state_norm(int block) const override {
    switch (block) {
      case 0: {
        double s = 0;
        const auto& dm = m_.s_.dof_map();
        for (int dof = 0; dof < dm.num_dofs(); ++dof)
          if (dm.equation(dof) >= 0) s += std::pow(m_.s_.displacement()[dof], 2);
        return std::sqrt(s);
      }
      case 1:
      case 2: {
        double s = 0;
        const auto& x = m_.f_.state();
        const auto& dofs = m_.f_.dofs();
        const auto& eqs = block == 1 ? m_.f_.velocity_equations() : m_.f_.pressure_equations();
        std::vector<char> in(static_cast<size_t>(m_.nf_), 0);
        for (int e : eqs) in[e] = 1;
        for (int dof = 0; dof < dofs.num_dofs(); ++dof) {
          const int e = dofs.equation(dof);
          if (e >= 0 && in[e]) s += x[dof] * x[dof];
        }
        return std::sqrt(s);
      }
      default: {
        double s = 0;
        for (size_t md = 0; md < m_.motion_eq_.size(); ++md)
          if (m_.motion_eq_[md] >= 0) s += std::pow(m_.d_mesh_[static_cast<Eigen::Index>(md)], 2);
        return std::sqrt(s);
      }
    }
  }

 private:
  Monolithic& m_;
};

Monolithic::Monolithic(structure::StructureField& structure, fluid::FluidField& fluid,
                       const CouplingParams& params, InterfaceMapping map)
    : s_(structure), f_(fluid), p_(params), map_(std::move(map)), dim_(structure.dim()) {
  f_.check_monolithic();
  if (!s_.contributions().empty())
    throw std::invalid_argument(
        "the monolithic coupling does not yet take a structure with Newton contributions "
        "(contact); use dirichlet-neumann");
  const core::InterfaceSurface* ss = s_.interface_surface();
  const core::InterfaceSurface* fs = f_.interface_surface();
  if (!ss || !fs) throw std::logic_error("Monolithic: a field has no interface surface");
  ns_ = s_.num_equations();
  nf_ = f_.num_equations();
  const fluid::MeshMotion& mm = f_.mesh_motion();
  nm_ = mm.dofs().num_equations();
  n_ = ns_ + nf_ + nm_;
  const int nif = fs->num_nodes();
  // Fluid global DOF -> extended index (free equation, or nf + interface DOF).
  const auto& fdofs = f_.dofs();
  ext_.assign(static_cast<size_t>(fdofs.num_dofs()), -1);
  for (int dof = 0; dof < fdofs.num_dofs(); ++dof) ext_[dof] = fdofs.equation(dof);
  const std::vector<int> idofs = f_.interface_dofs();
  for (size_t k = 0; k < idofs.size(); ++k) ext_[idofs[k]] = nf_ + static_cast<int>(k);
  iface_coupled_ = f_.interface_dofs_coupled();
  // Interface DOF (k, i) of the fluid -> the structure equations M takes it from.
  const MappingMatrix& M = map_.matrix();
  iface_.assign(static_cast<size_t>(nif) * dim_, {});
  for (int k = 0; k < nif; ++k)
    for (MappingMatrix::InnerIterator it(M, k); it; ++it)
      for (int i = 0; i < dim_; ++i) {
        const int eq = s_.dof_map().equation(s_.dof(ss->nodes[it.col()], i));
        if (eq >= 0) iface_[k * dim_ + i].push_back({eq, it.value()});
      }
  // Fluid node displacements -> mesh motion equations or interface DOFs (MeshMotion numbers
  // node * dim + i and its interface nodes as the fluid's interface surface).
  const int nn = fdofs.num_nodes();
  motion_eq_.assign(static_cast<size_t>(nn) * dim_, -1);
  motion_iface_.assign(static_cast<size_t>(nn) * dim_, -1);
  for (int md = 0; md < nn * dim_; ++md) motion_eq_[md] = mm.dofs().equation(md);
  for (int k = 0; k < nif; ++k)
    for (int i = 0; i < dim_; ++i) motion_iface_[fs->nodes[k] * dim_ + i] = k * dim_ + i;
  d_mesh_ = f_.mesh_displacement();

  core::NewtonParams np = f_.config().newton;
  np.max_iterations = p_.newton_max_iterations;
  np.rel_residual = p_.newton_tolerance;
  np.blocks.clear();
  for (const char* b : {"velocity", "pressure"}) {
    np.blocks[b] = f_.config().newton.tolerances(b);
    np.blocks[b].rel_residual = p_.newton_tolerance;
  }
  np.blocks["displacement"] = s_.config().newton.tolerances("displacement");
  np.blocks["displacement"].rel_residual = p_.newton_tolerance;
  np.line_search = core::LineSearch::none;
  np.reuse_jacobian = false;
  core::BlockLayout layout;
  layout.add("structure", ns_);
  layout.add("fluid", nf_);
  layout.add("mesh", nm_);
  A_ = std::make_unique<core::BlockMatrix>(layout, "monolithic FSI system");
  std::unique_ptr<core::LinearSolver> solver;
  if (p_.linear_solver == MonolithicLinearSolver::direct) {
    core::LinearSolverParams lp;
    lp.kind = core::LinearSolverKind::umfpack;
    solver = core::make_linear_solver(lp);
  } else {
    core::BlockKrylovParams bp;
    bp.preconditioner = p_.linear_solver == MonolithicLinearSolver::block_jacobi
                            ? core::BlockPreconditionerKind::jacobi
                            : core::BlockPreconditionerKind::gauss_seidel;
    bp.block_solver = core::LinearSolverKind::umfpack;
    bp.tolerance = p_.linear_tolerance;
    bp.max_iterations = p_.linear_max_iterations;
    auto block = std::make_unique<core::BlockKrylovSolver>(layout, bp);
    block_solver_ = block.get();
    solver = std::move(block);
  }
  newton_ = std::make_unique<core::NewtonSolver>(np, std::move(solver), "coupling.monolithic");
  system_ = std::make_unique<System>(*this);
  build_pattern();
  core::logger("coupling.monolithic")
      ->info(
          "coupled system: {} structure + {} fluid + {} mesh-motion equations, {} nonzeros, "
          "{}, {}",
          ns_, nf_, nm_, A_->matrix().nonzeros(),
          p_.shape_derivatives ? "shape derivatives" : "without shape derivatives",
          block_solver_ ? "block GMRES" : "direct solve");
}

Monolithic::~Monolithic() = default;

std::string Monolithic::name() const {
  return p_.shape_derivatives ? "monolithic" : "monolithic (no shape derivatives)";
}

template <class F>
void Monolithic::for_row(int e, F&& f) const {
  if (e < nf_) {
    f(ns_ + e, 1.0);
    return;
  }
  for (const Target& t : iface_[e - nf_]) f(t.index, t.weight);
}

template <class F>
void Monolithic::for_motion(int md, F&& f) const {
  if (motion_eq_[md] >= 0) f(ns_ + nf_ + motion_eq_[md], 1.0);
  if (motion_iface_[md] >= 0)
    for (const Target& t : iface_[motion_iface_[md]]) f(t.index, t.weight);
}

void Monolithic::build_pattern() {
  core::BlockMatrix& A = *A_;
  const core::BlockLayout& L = A.row_layout();
  // A coupling entry at global (row, column) of the coupled numbering, into its block.
  auto add = [&](int gr, int gc) {
    const int bi = L.block_of(gr), bj = L.block_of(gc);
    A.add_entry_pattern(bi, bj, gr - L.offset(bi), gc - L.offset(bj));
  };
  A.add_pattern(0, 0, s_.tangent());
  A.add_pattern(1, 1, f_.jacobian());
  // Interface rows and columns of the cells next to the interface (the values do not matter
  // for the pattern).
  f_.interface_cell_jacobians(iface_blocks_);
  for (int cell = 0; cell < iface_blocks_.num_cells(); ++cell) {
    const auto rows = iface_blocks_.rows(cell);
    for (int row : rows) {
      const int er = ext_[row];
      if (er < 0) continue;
      for (int col : rows) {
        const int ec = ext_[col];
        if (ec < 0 || (er < nf_ && ec < nf_)) continue;
        for_row(er, [&](int gr, double) { for_row(ec, [&](int gc, double) { add(gr, gc); }); });
      }
    }
  }
  if (p_.shape_derivatives) {
    f_.shape_derivatives(shape_blocks_);
    for (int cell = 0; cell < shape_blocks_.num_cells(); ++cell) {
      const auto cols = shape_blocks_.cols(cell);
      for (int row : shape_blocks_.rows(cell)) {
        const int er = ext_[row];
        if (er < 0) continue;
        for_row(er, [&](int gr, double) {
          for (int md : cols) for_motion(md, [&](int gc, double) { add(gr, gc); });
        });
      }
    }
  }
  const int m0 = ns_ + nf_;
  const fluid::MeshMotion& mm = f_.mesh_motion();
  A.add_pattern(2, 2, mm.interior_matrix());
  const auto& Kg = mm.interface_coupling();
  for (int c = 0; c < Kg.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Kg, c); it; ++it)
      for (const Target& t : iface_[c]) add(m0 + static_cast<int>(it.row()), t.index);
  A.build_pattern();
}

void Monolithic::assemble_coupling(core::BlockMatrix& blocks) {
  const double w = s_.interface_force_weight(), alpha = f_.grid_velocity_factor();
  core::SparseMatrix& A = blocks.matrix();  // coupling terms by coupled (global) index
  // Interface rows (times w, into the structure's rows) and interface columns (times alpha:
  // the interface velocity is the grid velocity alpha d_G - h).
  f_.interface_cell_jacobians(iface_blocks_);
  for (int cell = 0; cell < iface_blocks_.num_cells(); ++cell) {
    const auto rows = iface_blocks_.rows(cell);
    const double* K = iface_blocks_.block(cell);
    const size_t n = rows.size();
    for (size_t a = 0; a < n; ++a) {
      const int er = ext_[rows[a]];
      if (er < 0) continue;
      const double rf = er < nf_ ? 1.0 : w;
      for (size_t bb = 0; bb < n; ++bb) {
        const int ec = ext_[rows[bb]];
        if (ec < 0 || (er < nf_ && ec < nf_)) continue;
        const double cf = ec < nf_ ? 1.0 : (iface_coupled_[ec - nf_] ? alpha : 0.0);
        const double v = K[a * n + bb] * rf * cf;
        if (v == 0.0) continue;
        for_row(er, [&](int gr, double wr) {
          for_row(ec, [&](int gc, double wc) { A.add_entry(gr, gc, v * wr * wc); });
        });
      }
    }
  }
  if (p_.shape_derivatives) {
    f_.shape_derivatives(shape_blocks_);
    for (int cell = 0; cell < shape_blocks_.num_cells(); ++cell) {
      const auto rows = shape_blocks_.rows(cell);
      const auto cols = shape_blocks_.cols(cell);
      const double* D = shape_blocks_.block(cell);
      for (size_t a = 0; a < rows.size(); ++a) {
        const int er = ext_[rows[a]];
        if (er < 0) continue;
        const double rf = er < nf_ ? 1.0 : w;
        for_row(er, [&](int gr, double wr) {
          for (size_t bb = 0; bb < cols.size(); ++bb) {
            const double v = D[a * cols.size() + bb] * rf * wr;
            if (v == 0.0) continue;
            for_motion(cols[bb], [&](int gc, double wc) { A.add_entry(gr, gc, v * wc); });
          }
        });
      }
    }
  }
  const int m0 = ns_ + nf_;
  const fluid::MeshMotion& mm = f_.mesh_motion();
  // The mesh motion keeps its (linear) matrix: added into the mesh block by position map.
  mesh_map_.add(mm.interior_matrix().values(), mm.interior_matrix(), 1.0, blocks.block(2, 2));
  const auto& Kg = mm.interface_coupling();
  for (int c = 0; c < Kg.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Kg, c); it; ++it)
      for (const Target& t : iface_[c])
        A.add_entry(m0 + static_cast<int>(it.row()), t.index, it.value() * t.weight);
}

bool Monolithic::move_fluid_mesh(bool solve_interior) {
  // The structure's interface displacement, onto the fluid's interface nodes.
  const core::InterfaceSurface& ss = *s_.interface_surface();
  Eigen::Matrix3Xd ds = Eigen::Matrix3Xd::Zero(3, ss.num_nodes()), dg;
  for (int j = 0; j < ss.num_nodes(); ++j)
    for (int i = 0; i < dim_; ++i) {
      const int dof = s_.dof(ss.nodes[j], i);
      if (dof >= 0) ds(i, j) = s_.displacement()[dof];
    }
  map_.consistent(ds, dg);
  if (solve_interior) {
    f_.mesh_motion().solve(dg, d_mesh_);
  } else {
    const auto& fnodes = f_.interface_surface()->nodes;
    for (size_t k = 0; k < fnodes.size(); ++k)
      for (int i = 0; i < dim_; ++i)
        d_mesh_[fnodes[k] * dim_ + i] = dg(i, static_cast<Eigen::Index>(k));
  }
  std::string why;
  if (!f_.set_mesh_motion(d_mesh_, &why)) {
    motion_failure_ = why;
    return false;
  }
  return true;
}

CouplingReport Monolithic::solve_step(double t_new, double dt) {
  s_.prepare_step(t_new, dt);
  f_.prepare_step(t_new, dt);
  CouplingReport rep;
  motion_failure_.clear();
  // The step starts from the structure's predictor and the mesh motion it implies.
  if (move_fluid_mesh(true)) {
    const long before = block_solver_ ? block_solver_->total_iterations() : 0;
    newton_result_ = newton_->solve(*system_, A_->matrix());
    linear_iterations_ = block_solver_ ? block_solver_->total_iterations() - before : 0;
  } else {
    newton_result_ = core::NewtonResult{};
    linear_iterations_ = 0;
  }
  rep.iterations = newton_result_.iterations;
  rep.fluid_solves = newton_result_.iterations;  // one coupled linear solve per iteration
  const auto& rn = newton_result_.residual_norms;
  for (double r : rn) rep.residuals.push_back(rn.front() > 0 ? r / rn.front() : r);
  rep.residual = rep.residuals.empty() ? 0.0 : rep.residuals.back();
  rep.converged = newton_result_.converged && motion_failure_.empty();
  if (!motion_failure_.empty())
    rep.failure = "monolithic: fluid: " + motion_failure_;
  else if (!rep.converged)
    rep.failure = "monolithic: " + newton_result_.failure;
  core::logger("coupling.monolithic")
      ->debug("t = {}: {} Newton iterations, observed order {:.2f}", t_new, rep.iterations,
              newton_result_.observed_order());
  last_ = rep;
  return rep;
}

std::vector<std::string> Monolithic::monitor_columns() const {
  auto c = CouplingAlgorithm::monitor_columns();
  c.push_back("linear_iterations");
  return c;
}

void Monolithic::monitor(std::map<std::string, double>& row) const {
  CouplingAlgorithm::monitor(row);
  row["linear_iterations"] = static_cast<double>(linear_iterations_);
}

void Monolithic::commit_step() {
  s_.commit_step();
  f_.commit_step();
}

void Monolithic::reject_step() {
  s_.reject_step();
  f_.reject_step();
  d_mesh_ = f_.mesh_displacement();
}

}  // namespace fsci::coupling
