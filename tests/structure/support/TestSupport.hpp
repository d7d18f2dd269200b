#pragma once
// Helpers shared by the structure tests: programmatic configs, distorted meshes, stepping.
#include <gtest/gtest.h>

#include <random>

#include "core/fem/ShapeFunctions.hpp"
#include "core/mesh/generators/Structured.hpp"
#include "structure/StructureField.hpp"

namespace fsci::structure::test {

inline BodyConfig make_body(core::Mesh mesh, MaterialModel model, double E, double nu,
                            double rho = 0.0, Technology tech = Technology::standard,
                            const std::string& name = "body") {
  BodyConfig b;
  b.name = name;
  b.mesh = std::move(mesh);
  b.material.model = model;
  b.material.elastic = {E, nu};
  b.material.density = rho;
  b.technology = tech;
  return b;
}

inline DirichletConfig clamp(const std::string& set, std::vector<int> comps, int body = 0) {
  DirichletConfig d;
  d.boundary = {body, set, true};
  d.components = std::move(comps);
  d.values.assign(d.components.size(), ScalarFunction(0.0));
  return d;
}

// Every node of face set `set` prescribed to t * u(X), all components (ramped with the load
// parameter so the initial state is undeformed).
inline DirichletConfig prescribe(const std::string& set, int dim,
                                 const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& u) {
  DirichletConfig d;
  d.boundary = {0, set, true};
  for (int i = 0; i < dim; ++i) {
    d.components.push_back(i);
    d.values.emplace_back(ScalarFunction::Callable(
        [u, i](const Eigen::Vector3d& X, double t) { return t * u(X)[i]; }));
  }
  return d;
}

inline std::vector<std::string> side_names(int dim) {
  if (dim == 2) return {"xmin", "xmax", "ymin", "ymax"};
  return {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
}

// Moves interior vertex nodes randomly (by up to `amount` times the cell size h) and puts every
// higher-order node where the cell's linear (vertex) map places it, so the cells are distorted
// but have straight edges and flat faces.
inline void distort_interior_vertices(core::Mesh& m, double h, double amount, unsigned seed) {
  double lo[3], hi[3];
  m.bounding_box(lo, hi);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amount * h, amount * h);
  const auto vertex = m.vertex_mask();
  const double tol = 1e-9 * h;
  for (int n = 0; n < m.num_nodes(); ++n) {
    if (!vertex[n]) continue;
    bool boundary = false;
    for (int i = 0; i < m.dim; ++i)
      boundary =
          boundary || std::abs(m.node(n)[i] - lo[i]) < tol || std::abs(m.node(n)[i] - hi[i]) < tol;
    if (boundary) continue;
    for (int i = 0; i < m.dim; ++i) m.node(n)[i] += u(gen);
  }
  for (const auto& b : m.blocks) {
    const core::CellType lt = core::linear_cell_type(b.type);
    const int nv = core::cell_num_vertices(b.type), nn = b.nodes_per_cell();
    if (nv == nn) continue;
    const auto ref = core::cell_reference_nodes(b.type);
    for (int c = 0; c < b.num_cells(); ++c) {
      auto nodes = b.cell(c);
      for (int a = nv; a < nn; ++a) {
        double N[8];
        core::shape_values(lt, &ref[3 * a], N);
        double x[3] = {0, 0, 0};
        for (int v = 0; v < nv; ++v)
          for (int i = 0; i < 3; ++i) x[i] += N[v] * m.node(nodes[v])[i];
        for (int i = 0; i < 3; ++i) m.node(nodes[a])[i] = x[i];
      }
    }
  }
}

inline StructureConfig base_config(int dim) {
  StructureConfig c;
  c.dim = dim;
  c.newton.max_iterations = 30;
  c.newton.abs_residual = 1e-12;
  c.newton.rel_residual = 1e-13;
  return c;
}

// Runs `steps` equal steps from t0 to t1; returns the Newton results per step.
inline std::vector<core::NewtonResult> run_steps(StructureField& f, int steps, double t1,
                                                 double t0 = 0.0) {
  std::vector<core::NewtonResult> out;
  const double dt = (t1 - t0) / steps;
  for (int s = 1; s <= steps; ++s) {
    f.prepare_step(t0 + s * dt, dt);
    const auto rep = f.solve();
    EXPECT_TRUE(rep.converged) << "step " << s << ": " << rep.failure;
    if (!rep.converged) break;
    out.push_back(f.last_newton());
    f.commit_step();
  }
  return out;
}

}  // namespace fsci::structure::test
