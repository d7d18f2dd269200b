#pragma once
// An embedded interface as the XFEM fluid sees it: a surface in its current configuration
// (core::InterfaceSurface, faces oriented with the structure's outward normal unless
// fluid_on_negative_side) and its nodal velocities. The Dirichlet value at a boundary-cell point
// is the velocity interpolated with the face's shape functions at the point's parametric
// coordinates, i.e. from the structure's nodal velocities (what the coupling hands over).
#include <Eigen/Dense>
#include <string>

#include "core/fem/ShapeFunctions.hpp"
#include "core/field/Field.hpp"

namespace fsci::fluid::xfem {

struct EmbeddedInterface {
  std::string name;
  core::InterfaceSurface surface;
  Eigen::Matrix3Xd velocity;  // 3 x surface.num_nodes()
  bool fluid_on_negative_side = false;

  // Velocity at parametric coordinates eta (2 values) of face f.
  void velocity_at(int face, const double* eta, double* v) const {
    const int nn = core::cell_num_nodes(surface.face_type);
    double N[9];
    core::shape_values(surface.face_type, eta, N);
    v[0] = v[1] = v[2] = 0;
    for (int a = 0; a < nn; ++a) {
      const int k = surface.faces[static_cast<size_t>(face) * nn + a];
      for (int i = 0; i < 3; ++i) v[i] += N[a] * velocity(i, k);
    }
  }
};

}  // namespace fsci::fluid::xfem
