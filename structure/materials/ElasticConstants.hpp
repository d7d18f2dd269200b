#pragma once
// Isotropic elastic constants from Young's modulus E and Poisson's ratio nu, as the config
// gives them. The conversions are the 3D ones also for plane strain (the out-of-plane
// direction exists, it is just not strained).
namespace fsci::structure {

struct ElasticConstants {
  double youngs_modulus = 1.0;
  double poisson_ratio = 0.0;

  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  double lame_lambda() const {
    return youngs_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
  }
  double bulk_modulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
};

}  // namespace fsci::structure
