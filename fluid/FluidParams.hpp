#pragma once
// Choices and constants of the fluid discretization, shared by the config parser, the field
// and the element kernels. Options are plain structs, choices are enum classes; only
// FluidConfig.cpp maps config words to them.
namespace fsci::fluid {

// Stabilized equal-order (velocity and pressure on the same Lagrange cell) or Taylor-Hood
// (quadratic velocity, linear pressure on the cell's vertices; inf-sup stable).
enum class ElementTechnology { stabilized, taylor_hood };

// Viscous term of the weak form and, with it, the natural boundary condition:
//  laplacian: (mu grad u, grad v); natural condition mu du/dn - p n = h (DFG "do-nothing");
//  symmetric: (2 mu eps(u), eps(v)); natural condition (2 mu eps(u) - p I) n = h (true traction).
enum class ViscousForm { laplacian, symmetric };

enum class TimeScheme { stationary, theta, bdf2 };

// Newton: full linearization of the convective term (and of the convective velocity inside
// the SUPG test function). Picard: the convective velocity is frozen at the last iterate.
enum class Linearization { newton, picard };

// Residual-based stabilization terms and the tau parameters (see Stabilization.hpp).
struct StabilizationParams {
  bool supg = true;
  bool pspg = true;
  bool grad_div = true;
  double c_i = 36.0;       // inverse-estimate constant of the viscous part of tau_M
  bool include_dt = true;  // the (2/dt)^2 term of tau_M in transient runs
};

// What the volume kernel needs besides the element data; set once per solve (or iteration).
struct KernelParams {
  double density = 1.0;
  double viscosity = 1.0;  // dynamic viscosity mu = rho nu
  ViscousForm form = ViscousForm::laplacian;
  bool newton = true;      // false: Picard linearization
  bool convection = true;  // false: Stokes (no convective term, no convective tau part)
  double alpha0 = 0.0;     // discrete time derivative: du/dt ~ alpha0 u - h (0 = stationary)
  double tau_dt = 0.0;     // time step used inside tau_M (0 = none)
  // false: tau_M without its u.G.u term, so tau does not depend on u (tests check the
  // Jacobian against finite differences with it; never used for production runs).
  bool tau_convective = true;
  StabilizationParams stab;
};

}  // namespace fsci::fluid
