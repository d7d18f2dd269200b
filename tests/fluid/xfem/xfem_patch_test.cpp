// Consistency (patch test) of the embedded Dirichlet condition in 2D and 3D: a uniform flow
// u = U, p = 0 is an exact Navier-Stokes solution in any domain, so with u = U on the mesh
// boundary (zero traction on xmax) and on an embedded body moving with U (a circle / an
// icosphere cutting quad4, tri3, hex8 and tet4 cells arbitrarily), the discrete solution is U and
// 0 to solver precision for both the stress-based multiplier and Nitsche: every interface term,
// its normal's sign, the condensation of sigma and the ghost penalty must be consistent. The
// same body at rest in the uniform flow (not an exact solution; viscosity 1 instead of 0.05, a
// near-Stokes flow that Newton converges fast) must change it, so the test would notice an
// interface condition that does nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "XfemTestUtil.hpp"

namespace fsci::fluid::xfem {
namespace {

struct Deviation {
  double u = 0, p = 0;
};

Deviation run(int dim, const std::string& element, const std::string& method, bool body_moves,
              const std::string& viscosity) {
  const std::string U = dim == 2 ? "[1.0, 0.5]" : "[1.0, 0.5, 0.25]";
  std::string s;
  if (dim == 2) {
    s = "  mesh: {generator: rectangle, cells: [9, 8], element: " + element + "}\n";
  } else {
    s = "  mesh: {generator: box, cells: [4, 4, 4], element: " + element + "}\n";
  }
  s += "  viscosity: " + viscosity + "\n  dirichlet:\n";
  for (const char* b : {"xmin", "ymin", "ymax", "zmin", "zmax"}) {
    if (dim == 2 && b[0] == 'z') continue;
    s += std::string("    - {boundary: ") + b + ", velocity: " + U + "}\n";
  }
  s += "  embedded:\n    method: " + method + "\n    bodies:\n";
  const std::string v = body_moves ? U : (dim == 2 ? "[0, 0]" : "[0, 0, 0]");
  if (dim == 2)
    s += "      - {name: b, shape: circle, center: [0.47, 0.52], radius: 0.23, segments: 40, "
         "velocity: " +
         v + "}\n";
  else
    s += "      - {name: b, shape: sphere, center: [0.47, 0.52, 0.49], radius: 0.29, "
         "refinement: 1, velocity: " +
         v + "}\n";
  XfemFluidField f(test::parse(s, dim));
  auto rep = test::solve_once(f);
  EXPECT_TRUE(rep.converged) << rep.failure;
  EXPECT_GT(f.cut_mesh().statistics().cut_cells, 8);
  const double Uv[3] = {1.0, 0.5, 0.25};
  Deviation d;
  const auto u = f.nodal_velocity();
  const auto p = f.nodal_pressure();
  for (int n = 0; n < f.mesh().num_nodes(); ++n) {
    if (!f.node_active(n)) continue;
    for (int i = 0; i < dim; ++i) d.u = std::max(d.u, std::abs(u[n * dim + i] - Uv[i]));
    d.p = std::max(d.p, std::abs(p[n]));
  }
  std::printf("%dD %s %s (body %s): max |u - U| %.2e, max |p| %.2e (%d Newton)\n", dim,
              element.c_str(), method.c_str(), body_moves ? "with the flow" : "at rest", d.u, d.p,
              rep.iterations);
  return d;
}

void check(int dim, const std::string& element) {
  for (const std::string m : {"lagrange-multiplier", "nitsche"}) {
    const Deviation d = run(dim, element, m, true, "0.05");
    EXPECT_LT(d.u, 1e-9) << element << " " << m;
    EXPECT_LT(d.p, 1e-9) << element << " " << m;
    const Deviation rest = run(dim, element, m, false, "1.0");
    EXPECT_GT(rest.u, 0.3) << element << " " << m;
  }
}

TEST(XfemPatch, UniformFlowQuad4) {
  check(2, "quad4");
}
TEST(XfemPatch, UniformFlowTri3) {
  check(2, "tri3");
}
TEST(XfemPatch, UniformFlowHex8) {
  check(3, "hex8");
}
TEST(XfemPatch, UniformFlowTet4) {
  check(3, "tet4");
}

}  // namespace
}  // namespace fsci::fluid::xfem
