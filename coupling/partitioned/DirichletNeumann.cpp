#include "coupling/partitioned/DirichletNeumann.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/log/Log.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::coupling {

DirichletNeumann::DirichletNeumann(core::Field& structure, core::Field& fluid,
                                   const CouplingParams& params, InterfaceMapping map, int dim)
    : structure_(structure),
      fluid_(fluid),
      p_(params),
      map_(std::move(map)),
      dim_(dim),
      acc_(make_acceleration(params.acceleration)),
      predictor_(params.predictor),
      velocity_predictor_(params.predictor) {
  const core::InterfaceSurface* ss = structure_.interface_surface();
  const core::InterfaceSurface* fs = fluid_.interface_surface();
  if (!ss || !fs) throw std::logic_error("DirichletNeumann: both fields need an interface surface");
  ns_ = ss->num_nodes();
  if (map_.source_size() != ns_ || map_.target_size() != fs->num_nodes())
    throw std::logic_error("DirichletNeumann: the mapping does not fit the interfaces");
  Xs_ = ss->reference;
  Xf_ = fs->reference;
}

std::string DirichletNeumann::name() const {
  return std::string("dirichlet-neumann ") + scheme_word(p_.scheme) + ", " + acc_->name();
}

Eigen::VectorXd DirichletNeumann::pack(const Eigen::Matrix3Xd& m) const {
  Eigen::VectorXd v(m.cols() * dim_);
  for (Eigen::Index k = 0; k < m.cols(); ++k)
    for (int i = 0; i < dim_; ++i) v[k * dim_ + i] = m(i, k);
  return v;
}

Eigen::Matrix3Xd DirichletNeumann::unpack(const Eigen::VectorXd& v, Eigen::Index offset) const {
  Eigen::Matrix3Xd m = Eigen::Matrix3Xd::Zero(3, ns_);
  for (Eigen::Index k = 0; k < ns_; ++k)
    for (int i = 0; i < dim_; ++i) m(i, k) = v[offset + k * dim_ + i];
  return m;
}

void DirichletNeumann::initialize(double t_start) {
  t_new_ = t_start;
  const core::InterfaceSurface* ss = structure_.interface_surface();
  const Eigen::VectorXd d0 = pack(ss->current - ss->reference);
  Eigen::VectorXd x0 = d0;
  if (parallel()) {
    x0.resize(2 * d0.size());
    x0 << d0, Eigen::VectorXd::Zero(d0.size());
  }
  // The run starts at rest on the interface (fields with initial velocities start the
  // velocity predictor at zero too; the first structure solve corrects it).
  predictor_.converged(t_new_, x0);
  velocity_predictor_.converged(t_new_, Eigen::VectorXd::Zero(d0.size()));
  x_final_ = x0;
  v_final_ = Eigen::VectorXd::Zero(d0.size());
}

bool DirichletNeumann::evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                                Eigen::VectorXd& xt, Eigen::VectorXd& vt, CouplingReport& rep,
                                int iteration) {
  const Eigen::Index n = static_cast<Eigen::Index>(ns_) * dim_;
  // Fluid with the interface at d_k.
  Eigen::Matrix3Xd df, vf;
  map_.consistent(unpack(x, 0), df);
  map_.consistent(unpack(v, 0), vf);
  fluid_in_.positions = Xf_ + df;
  fluid_in_.velocities = vf;
  fluid_in_.forces.resize(3, 0);
  const core::SolveReport fr = fluid_.solve_step(fluid_in_, fluid_out_);
  ++rep.fluid_solves;
  if (!fr.converged) {
    rep.failure = fmt::format("coupling iteration {}: {}", iteration + 1, fr.failure);
    return false;
  }
  Eigen::Matrix3Xd fs;
  map_.conservative(fluid_out_.forces, fs);
  if (!fs.allFinite()) {
    rep.failure = fmt::format("coupling iteration {}: the fluid's interface forces are not finite",
                              iteration + 1);
    return false;
  }
  // Structure under the fluid's forces (serial) or under f_k (parallel).
  structure_in_.positions.resize(3, 0);
  structure_in_.velocities.resize(3, 0);
  structure_in_.forces = parallel() ? unpack(x, n) : fs;
  const core::SolveReport sr = structure_.solve_step(structure_in_, structure_out_);
  ++rep.structure_solves;
  if (!sr.converged) {
    rep.failure = fmt::format("coupling iteration {}: structure: {}", iteration + 1, sr.failure);
    return false;
  }
  const Eigen::VectorXd dt = pack(structure_out_.positions - Xs_);
  vt = pack(structure_out_.velocities);
  if (parallel()) {
    xt.resize(2 * n);
    xt << dt, pack(fs);
  } else {
    xt = dt;
  }
  return true;
}

std::string DirichletNeumann::divergence_message(int iteration, double first, double last,
                                                 const std::string& field_failure) const {
  return fmt::format(
      "coupling diverged in iteration {}: the interface residual grew from {:.3e} to {:.3e}{}. "
      "The likely cause is the added-mass effect (a structure about as dense as the "
      "fluid, or lighter) that the {} iteration cannot cope with; use coupling.acceleration: "
      "aitken or iqn-ils, or coupling.algorithm: monolithic",
      iteration, first, last,
      field_failure.empty() ? "" : " and then a field failed (" + field_failure + ")",
      acc_->name() == "none" ? "plain Dirichlet-Neumann" : "accelerated (" + acc_->name() + ")");
}

CouplingReport DirichletNeumann::solve_step(double t_new, double dt) {
  auto log = core::logger("coupling.dn");
  t_new_ = t_new;
  structure_.prepare_step(t_new, dt);
  fluid_.prepare_step(t_new, dt);
  CouplingReport rep;
  Eigen::VectorXd x = predictor_.predict(t_new), v = velocity_predictor_.predict(t_new);
  Eigen::VectorXd xt, vt;
  const Eigen::Index n = static_cast<Eigen::Index>(ns_) * dim_;
  const int blocks = parallel() ? 2 : 1;
  double r0 = 0;
  std::vector<double> norms;  // |r_k|, for the divergence checks (the relative one may not grow)
  for (int k = 0; k < p_.max_iterations; ++k) {
    if (!evaluate(x, v, xt, vt, rep, k)) {
      // A field that fails while the interface residual grows is the divergence showing up
      // in the field (a mesh that inverts, a Newton that cannot follow the interface).
      const auto& h = norms;
      if (h.size() >= 2 && h.back() > 10 * h.front())
        rep.failure = divergence_message(k + 1, h.front(), h.back(), rep.failure);
      last_ = rep;
      return rep;
    }
    rep.iterations = k + 1;
    const Eigen::VectorXd r = xt - x;
    // Relative residual per block; the step's measure is the largest.
    double rel = 0;
    bool converged = true;
    Eigen::VectorXd scale(r.size());
    for (int b = 0; b < blocks; ++b) {
      const double rn = r.segment(b * n, n).norm(), xn = xt.segment(b * n, n).norm();
      rel = std::max(rel,
                     xn > 0 ? rn / xn : (rn > 0 ? std::numeric_limits<double>::infinity() : 0.0));
      converged = converged && (rn <= p_.tolerance * xn || rn <= p_.absolute_tolerance);
      // Weights of the acceleration: 1 / (rms size of the block).
      const double size =
          std::max(xn, rn) / std::sqrt(static_cast<double>(std::max<Eigen::Index>(n, 1)));
      scale.segment(b * n, n).setConstant(size > 0 ? 1.0 / size : 1.0);
    }
    rep.residual = rel;
    rep.residuals.push_back(rel);
    const double rn = r.norm();
    norms.push_back(rn);
    log->debug("t = {}: coupling iteration {}: relative interface residual {:.3e}", t_new, k + 1,
               rel);
    if (converged) {
      rep.converged = true;
      x_final_ = xt;
      v_final_ = vt;
      break;
    }
    if (k == 0) {
      r0 = rn;
      acc_->initialize(blocks == 1 ? Eigen::VectorXd::Ones(r.size()) : scale);
    }
    if (!std::isfinite(rn) || rn > p_.divergence_factor * r0) {
      rep.failure = divergence_message(k + 1, r0, rn, "");
      last_ = rep;
      return rep;
    }
    x = acc_->accelerate(xt, r);
    v = vt;
  }
  if (!rep.converged)
    rep.failure = fmt::format(
        "coupling did not converge in {} iterations (relative interface residual {:.3e}, "
        "tolerance {:.1e}); raise coupling.max_iterations or use a stronger acceleration "
        "(iqn-ils)",
        p_.max_iterations, rep.residual, p_.tolerance);
  last_ = rep;
  return rep;
}

void DirichletNeumann::commit_step() {
  structure_.commit_step();
  fluid_.commit_step();
  acc_->converged();
  predictor_.converged(t_new_, x_final_);
  velocity_predictor_.converged(t_new_, v_final_);
}

void DirichletNeumann::reject_step() {
  structure_.reject_step();
  fluid_.reject_step();
}

void DirichletNeumann::save(core::Checkpoint& cp) const {
  predictor_.save(cp, "coupling/predictor/");
  velocity_predictor_.save(cp, "coupling/velocity_predictor/");
  acc_->save(cp, "coupling/acceleration/");
}

void DirichletNeumann::load(const core::Checkpoint& cp) {
  predictor_.load(cp, "coupling/predictor/");
  velocity_predictor_.load(cp, "coupling/velocity_predictor/");
  acc_->load(cp, "coupling/acceleration/");
}

}  // namespace fsci::coupling
