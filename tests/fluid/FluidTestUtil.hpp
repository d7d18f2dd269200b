#pragma once
// Helpers shared by the fluid tests: a FluidConfig from YAML text, stationary and transient
// drivers, and discretization errors against exact solutions by high-order quadrature.
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <functional>
#include <string>

#include "core/config/Config.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/field/FieldContext.hpp"
#include "fluid/FluidConfig.hpp"
#include "fluid/FluidField.hpp"

namespace fsci::fluid::test {

// `yaml` is the body of the fluid section; `solver` an optional top-level solver section.
inline FluidConfig parse(const std::string& yaml, int dim, const std::string& solver = "",
                         double t_start = 0.0) {
  core::Config cfg = core::Config::from_string(
      "fluid:\n" + yaml + (solver.empty() ? "" : "\nsolver:\n" + solver), "test.yaml");
  core::FieldContext ctx;
  ctx.dimension = dim;
  ctx.t_start = t_start;
  if (!solver.empty()) ctx.solver = cfg.root().child("solver");
  FluidConfig c = parse_fluid_config(cfg.root().child("fluid"), ctx);
  cfg.check_unknown_keys();
  return c;
}

// The fields.fluid section of a scene file in the repository (configs/...), with overrides.
inline FluidConfig parse_scene(const std::string& relative_path,
                               const std::vector<std::string>& overrides = {}) {
  core::Config cfg =
      core::Config::load(std::string(FSCI_SOURCE_DIR) + "/" + relative_path, overrides);
  const core::ConfigNode root = cfg.root();
  core::FieldContext ctx;
  ctx.dimension = root.get_int("dimension");
  ctx.solver = root.optional_child("solver");
  return parse_fluid_config(root.child("fields").child("fluid"), ctx);
}

// One stationary solve at time t (Dirichlet data at t).
inline core::SolveReport solve_once(FluidField& f, double t = 0.0, double dt = 1.0) {
  core::InterfaceData in, out;
  f.prepare_step(t, dt);
  auto rep = f.solve_step(in, out);
  if (rep.converged) f.commit_step();
  return rep;
}

using VecFn = std::function<void(const double* x, double t, double* u)>;   // u[dim]
using GradFn = std::function<void(const double* x, double t, double* g)>;  // g[i*dim+j]
using ScalarFn = std::function<double(const double* x, double t)>;

struct Errors {
  double u_l2 = 0, u_h1 = 0, p_l2 = 0;  // p_l2 after removing the mean difference
};

// Errors of the field's current state against exact u, grad u, p at time t.
template <int D>
Errors errors(const FluidField& f, const VecFn& u_ex, const GradFn& gu_ex, const ScalarFn& p_ex,
              double t, int degree = 8) {
  const core::Mesh& mesh = f.mesh();
  const auto u = f.nodal_velocity();
  const auto p = f.nodal_pressure();
  double eu = 0, eg = 0, vol = 0, pd = 0, pd2 = 0;
  for (const auto& b : mesh.blocks) {
    const auto& rule = core::quadrature(b.type, degree);
    const auto tab = core::tabulate(b.type, rule);
    const int nn = core::cell_num_nodes(b.type);
    std::vector<double> X(nn * D), dNdx(nn * D);
    for (int c = 0; c < b.num_cells(); ++c) {
      auto nodes = b.cell(c);
      for (int a = 0; a < nn; ++a)
        for (int i = 0; i < D; ++i) X[a * D + i] = mesh.node(nodes[a])[i];
      for (int q = 0; q < tab.num_points; ++q) {
        core::PointGeometry<D> g;
        core::compute_jacobian<D>(nn, X.data(), tab.gradients(q), g);
        core::physical_gradients<D>(nn, tab.gradients(q), g, dNdx.data());
        const double w = tab.weights[q] * g.detJ;
        const double* N = tab.values(q);
        double x[3] = {0, 0, 0}, uh[3] = {0, 0, 0}, gh[9] = {0}, ph = 0;
        for (int a = 0; a < nn; ++a) {
          for (int i = 0; i < D; ++i) {
            x[i] += N[a] * X[a * D + i];
            uh[i] += N[a] * u[nodes[a] * D + i];
            for (int j = 0; j < D; ++j) gh[i * D + j] += dNdx[a * D + j] * u[nodes[a] * D + i];
          }
          ph += N[a] * p[nodes[a]];
        }
        double ue[3], ge[9];
        u_ex(x, t, ue);
        gu_ex(x, t, ge);
        for (int i = 0; i < D; ++i) eu += w * std::pow(uh[i] - ue[i], 2);
        for (int k = 0; k < D * D; ++k) eg += w * std::pow(gh[k] - ge[k], 2);
        const double dp = ph - p_ex(x, t);
        pd += w * dp;
        pd2 += w * dp * dp;
        vol += w;
      }
    }
  }
  Errors e;
  e.u_l2 = std::sqrt(eu);
  e.u_h1 = std::sqrt(eg);
  e.p_l2 = std::sqrt(std::max(0.0, pd2 - pd * pd / vol));
  return e;
}

inline double rate(double e_coarse, double e_fine, double h_ratio = 2.0) {
  return std::log(e_coarse / e_fine) / std::log(h_ratio);
}

}  // namespace fsci::fluid::test
