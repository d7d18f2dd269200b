#pragma once
// The 3D cantilever the structure benches share: a box [0, L] x [0, 1] x [0, 1] of
// [nx, n, n] hex8 cells, compressible Neo-Hooke (E, nu = 0.3), clamped at x = 0, a dead traction
// (0, 0, tz) on x = L. bench_structure uses it with L = 4 and a small constant shear,
// bench_structure_step as the FEniCSx peer's beam_3d.py (L = 10, E = 1000, tz = -2 t).
#include <array>

#include "core/mesh/generators/Structured.hpp"
#include "structure/StructureField.hpp"

namespace fsci::bench {

inline structure::StructureConfig clamped_box(double length, int nx, int n, double E,
                                              structure::ScalarFunction tz) {
  structure::StructureConfig c;
  c.dim = 3;
  structure::BodyConfig b;
  b.mesh = core::make_box({0, 0, 0}, {length, 1, 1}, {nx, n, n}, core::CellType::hex8);
  b.material.model = structure::MaterialModel::neo_hooke;
  b.material.elastic = {E, 0.3};
  c.bodies.push_back(std::move(b));
  structure::DirichletConfig dc;
  dc.boundary = {0, "xmin", true};
  dc.components = {0, 1, 2};
  dc.values.assign(3, structure::ScalarFunction(0.0));
  c.dirichlet.push_back(dc);
  structure::NeumannConfig nc;
  nc.boundary = {0, "xmax", true};
  nc.traction = structure::VectorFunction(std::array<structure::ScalarFunction, 3>{
      structure::ScalarFunction(0.0), structure::ScalarFunction(0.0), std::move(tz)});
  c.neumann.push_back(nc);
  return c;
}

}  // namespace fsci::bench
