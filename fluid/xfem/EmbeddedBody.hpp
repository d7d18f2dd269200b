#pragma once
// Bodies whose surfaces the XFEM fluid embeds when it runs alone (no structure field): rigid
// shapes given in the config, moving by a prescribed translation velocity. The coupling core
// instead hands the XFEM fluid the structure's interface (positions and velocities).
//
// Shapes: circle (2D, a polyline of `resolution` segments, vertices on the circle), polygon
// (2D, the closed polyline through `points`, either orientation) and sphere (3D, an icosphere
// refined `resolution` times, vertices on the sphere). Faces are oriented with the body's
// outward normal (into the fluid).
//
// Calling order: EmbeddedInterface e = make_body(cfg, dim); then move_body(cfg, t0, t, e) at
// every time t: current = reference + integral of the velocity from t0 to t; nodal velocities
// = surface_velocity(x_node, t) if given, else velocity(t).
#include <array>
#include <string>
#include <vector>

#include "core/expr/Expression.hpp"
#include "fluid/xfem/EmbeddedInterface.hpp"

namespace fsci::fluid::xfem {

enum class BodyShape { circle, sphere, polygon };

struct EmbeddedBodyConfig {
  std::string name;
  BodyShape shape = BodyShape::circle;
  std::array<double, 3> center{0, 0, 0};
  double radius = 0;
  int resolution = 0;                         // circle: segments; sphere: refinement levels
  std::vector<std::array<double, 2>> points;  // polygon vertices
  std::vector<core::Expression> velocity;     // dim entries, expressions of t: the translation
  // Optional Dirichlet velocity of the surface, expressions of x, y, z, t evaluated at the
  // surface nodes (e.g. a rotating or a manufactured boundary); empty: the translation velocity.
  std::vector<core::Expression> surface_velocity;
  // Force monitor: columns <prefix>drag, <prefix>lift (3D: <prefix>side) and the coefficients
  // c = 2 F / (rho U^2 L depth).
  bool monitor_force = false;
  std::string prefix;
  double reference_velocity = 1, reference_length = 1, depth = 1;
};

EmbeddedInterface make_body(const EmbeddedBodyConfig& cfg, int dim);
void move_body(const EmbeddedBodyConfig& cfg, double t0, double t, EmbeddedInterface& body);

}  // namespace fsci::fluid::xfem
