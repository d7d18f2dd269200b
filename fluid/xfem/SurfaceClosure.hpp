#pragma once
// Closing an open coupling surface for the cut. The cut decides the side of a point by the
// nearest point of each surface (fluid/cut/CutSurface.hpp), which is only meaningful for a
// closed surface: near the free ends of an open polyline the sign is wrong. A coupled
// structure often hands over an open surface — the wet part of its boundary, e.g. the Turek-Hron
// flag's top, tip and bottom, whose ends lie on the rigid cylinder it is clamped to. The XFEM
// fluid closes such a 2D surface with one face from the last free end back to the first: for the
// flag that is the chord through its root, which lies inside the cylinder. Where the closure
// lies in another body's fictitious region (the usual case: the structure's dry part is clamped
// to a rigid body) it cuts nothing that holds fluid, so it neither adds interface nor changes the
// fluid domain; its boundary cells are dropped by the cut (they border no fluid).
//
// The closed surface has the open one's nodes first, in the same order, then the closure's new
// nodes (the mid node of a line3 closure); its faces are the open one's, then the closure. Values
// on the new nodes (positions, velocities) are interpolated from the ends; forces found there go
// back to the ends (fold_forces), so the total force is unchanged.
//
// Calling order: SurfaceClosure c(open); c.closed() is the surface to cut with; per coupling
// iteration c.update(open_positions, open_velocities, closed_surface, closed_velocities); after
// the force assembly on the closed surface c.fold_forces(forces) -> forces on the open nodes.
// Refused (std::invalid_argument, before anything is built: the scene builder makes one to check
// the surface): an open 3D surface, a 2D polyline with more than one open chain or a branch.
#include <Eigen/Dense>

#include "core/field/InterfaceSurface.hpp"

namespace fsci::fluid::xfem {

class SurfaceClosure {
 public:
  // `dim`: the fluid's dimension. A closed (or 3D closed) surface is kept as it is.
  SurfaceClosure(const core::InterfaceSurface& open, int dim);

  const core::InterfaceSurface& closed() const { return closed_; }
  bool added() const { return added_; }
  int open_nodes() const { return open_nodes_; }
  int open_faces() const { return open_faces_; }

  // Positions and velocities (3 x open_nodes()) of the open surface -> the closed surface's
  // `current` and the closed velocities (3 x closed().num_nodes()).
  void update(const Eigen::Matrix3Xd& positions, const Eigen::Matrix3Xd& velocities,
              Eigen::Matrix3Xd& closed_velocities);
  // Forces on the closed surface's nodes -> forces on the open surface's nodes.
  Eigen::Matrix3Xd fold_forces(const Eigen::Matrix3Xd& closed_forces) const;

 private:
  core::InterfaceSurface closed_;
  int open_nodes_ = 0, open_faces_ = 0;
  bool added_ = false;
  int first_ = -1, last_ = -1;  // free ends (surface node indices): the closure runs last -> first
};

}  // namespace fsci::fluid::xfem
