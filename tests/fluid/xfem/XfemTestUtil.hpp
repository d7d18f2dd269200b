#pragma once
// Helpers of the XFEM fluid tests: a field from YAML text, one stationary solve, and errors
// against an exact solution over the fluid part only (Gauss rules on whole cells, the cut rules
// on cut cells).
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <string>

#include "core/config/Config.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/field/FieldContext.hpp"
#include "fluid/cut/CutQuadrature.hpp"
#include "fluid/xfem/CutCellRules.hpp"
#include "fluid/xfem/XfemConfig.hpp"
#include "fluid/xfem/XfemFluidField.hpp"

namespace fsci::fluid::xfem::test {

inline XfemConfig parse(const std::string& yaml, int dim, const std::string& solver = "") {
  core::Config cfg = core::Config::from_string(
      "fluid:\n" + yaml + (solver.empty() ? "" : "\nsolver:\n" + solver), "test.yaml");
  core::FieldContext ctx;
  ctx.dimension = dim;
  if (!solver.empty()) ctx.solver = cfg.root().child("solver");
  XfemConfig c = parse_xfem_config(cfg.root().child("fluid"), ctx);
  cfg.check_unknown_keys();
  return c;
}

inline core::SolveReport solve_once(XfemFluidField& f, double t = 0.0, double dt = 1.0) {
  core::InterfaceData in, out;
  f.prepare_step(t, dt);
  auto rep = f.solve_step(in, out);
  if (rep.converged) f.commit_step();
  return rep;
}

struct Errors {
  double u_l2 = 0, u_h1 = 0, p_l2 = 0;
};

using VecFn = std::function<void(const double* x, double* u)>;
using GradFn = std::function<void(const double* x, double* g)>;  // g[i*dim + j] = du_i/dx_j
using ScalarFn = std::function<double(const double* x)>;

// Errors over the fluid part of the mesh.
template <int D>
Errors errors(const XfemFluidField& f, const VecFn& u_ex, const GradFn& gu_ex,
              const ScalarFn& p_ex) {
  const core::Mesh& mesh = f.mesh();
  const auto& cm = f.cut_mesh();
  const auto u = f.nodal_velocity();
  const auto p = f.nodal_pressure();
  double eu = 0, eg = 0, ep = 0;
  cut::CutVolumeRule vr;
  const auto& blk = mesh.blocks[0];
  const int nn = blk.nodes_per_cell();
  const auto& whole = core::quadrature(blk.type, 8);
  std::vector<double> N(nn), dN(nn * D), dNx(nn * D), X(nn * D);
  for (int c = 0; c < blk.num_cells(); ++c) {
    const int cid = cm.cell_id(0, c);
    if (!cm.has_fluid(cid)) continue;
    std::vector<double> xi, w;
    if (const cut::ElementCut* e = cm.element(cid)) {
      const auto Xv = cell_vertices(mesh, 0, c);
      cut::volume_rule(*e, blk.type, Xv.data(), 6, vr);
      xi = vr.xi;
      w = vr.weights;
    } else {
      xi = whole.points;
      w = whole.weights;
    }
    auto nodes = blk.cell(c);
    for (int a = 0; a < nn; ++a)
      for (int i = 0; i < D; ++i) X[a * D + i] = mesh.node(nodes[a])[i];
    for (size_t q = 0; q < w.size(); ++q) {
      core::shape_values(blk.type, &xi[q * D], N.data());
      core::shape_gradients(blk.type, &xi[q * D], dN.data());
      core::PointGeometry<D> g;
      core::compute_jacobian<D>(nn, X.data(), dN.data(), g);
      core::physical_gradients<D>(nn, dN.data(), g, dNx.data());
      double x[3] = {0, 0, 0}, uh[3] = {0, 0, 0}, gh[9] = {}, ph = 0;
      for (int a = 0; a < nn; ++a) {
        for (int i = 0; i < D; ++i) {
          x[i] += N[a] * X[a * D + i];
          uh[i] += N[a] * u[nodes[a] * D + i];
          for (int j = 0; j < D; ++j) gh[i * D + j] += dNx[a * D + j] * u[nodes[a] * D + i];
        }
        ph += N[a] * p[nodes[a]];
      }
      double ue[3] = {0, 0, 0}, ge[9] = {};
      u_ex(x, ue);
      gu_ex(x, ge);
      const double wJ = w[q] * g.detJ;
      for (int i = 0; i < D; ++i) {
        eu += wJ * (uh[i] - ue[i]) * (uh[i] - ue[i]);
        for (int j = 0; j < D; ++j)
          eg += wJ * (gh[i * D + j] - ge[i * D + j]) * (gh[i * D + j] - ge[i * D + j]);
      }
      ep += wJ * (ph - p_ex(x)) * (ph - p_ex(x));
    }
  }
  return {std::sqrt(eu), std::sqrt(eg), std::sqrt(ep)};
}

// The flux of u_h - g through the embedded interface, int_G (u_h - g).n^f (n^f the fluid's
// outward normal, g constant): with the continuity equation's interface term -(q, (u - g).n^f)_G
// of both embedded methods, the test function q = 1 gives int_O+ div u_h = this flux exactly
// (the stabilizations vanish for constant q), the discrete mass balance.
inline double interface_slip_flux(const XfemFluidField& f, const double* g) {
  const core::Mesh& mesh = f.mesh();
  const int D = mesh.dim;
  const auto u = f.nodal_velocity();
  const auto& blk = mesh.blocks[0];
  const int nn = blk.nodes_per_cell();
  double total = 0;
  for (const CutCellRule& r : f.cut_rules().rules()) {
    const auto nodes = blk.cell(r.cell);
    for (int q = 0; q < r.boundary.size(); ++q) {
      const double* N = r.ub.values(q);
      for (int i = 0; i < D; ++i) {
        double ui = 0;
        for (int a = 0; a < nn; ++a) ui += N[a] * u[nodes[a] * D + i];
        total -= r.boundary.weights[q] * (ui - g[i]) * r.boundary.normal[3 * q + i];
      }
    }
  }
  return total;
}

inline double rate(double coarse, double fine) {
  return std::log2(coarse / fine);
}

}  // namespace fsci::fluid::xfem::test

namespace fsci::fluid::xfem::test {

// The fields.fluid section of a scene file in the repository, with overrides.
inline XfemConfig parse_scene(const std::string& relative_path,
                              const std::vector<std::string>& overrides = {}) {
  core::Config cfg =
      core::Config::load(std::string(FSCI_SOURCE_DIR) + "/" + relative_path, overrides);
  const core::ConfigNode root = cfg.root();
  core::FieldContext ctx;
  ctx.dimension = root.get_int("dimension");
  ctx.solver = root.optional_child("solver");
  return parse_xfem_config(root.child("fields").child("fluid"), ctx);
}

}  // namespace fsci::fluid::xfem::test
