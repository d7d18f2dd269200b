#pragma once
// The material of a body: one of the strain-energy laws, chosen once per body from the config
// word and dispatched with std::visit OUTSIDE the element loop, so the kernels are
// instantiated per (cell type, material) and inline the law at every quadrature point.
//
// Every law is a small struct with
//   geometrically_linear                         small-strain kinematics (linear) or not
//   stress<D>(F, S)                              second Piola-Kirchhoff S(F)
//   stress_and_tangent<D>(F, S, C)               S and C = dS/dE in Voigt form (Voigt.hpp)
//   strain_energy<D>(F)                          Psi per unit reference volume
//   out_of_plane_stress<D>(F)                    S_33 in plane strain (D = 2), 0 in 3D
#include <string>
#include <variant>

#include "structure/materials/LinearElastic.hpp"
#include "structure/materials/NeoHooke.hpp"
#include "structure/materials/StVenantKirchhoff.hpp"

namespace fsci::structure {

enum class MaterialModel { linear, stvk, neo_hooke };

using Material = std::variant<LinearElastic, StVenantKirchhoff, NeoHooke>;

struct MaterialParams {
  MaterialModel model = MaterialModel::neo_hooke;
  ElasticConstants elastic;
  double density = 0.0;  // reference density rho_0 (mass per reference volume)
};

inline Material make_material(const MaterialParams& p) {
  switch (p.model) {
    case MaterialModel::linear:
      return LinearElastic::from(p.elastic);
    case MaterialModel::stvk:
      return StVenantKirchhoff::from(p.elastic);
    case MaterialModel::neo_hooke:
      break;
  }
  return NeoHooke::from(p.elastic);
}

// Config words: "linear", "stvk", "neo-hooke".
inline const char* material_model_name(MaterialModel m) {
  switch (m) {
    case MaterialModel::linear:
      return "linear";
    case MaterialModel::stvk:
      return "stvk";
    case MaterialModel::neo_hooke:
      break;
  }
  return "neo-hooke";
}

}  // namespace fsci::structure
