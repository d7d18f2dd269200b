#pragma once
// The 3D finite-deformation contact step of newton_3d_test.cpp and newton_3d_long.cpp:
// configs/ball-on-block-3d.yaml with the given c_n.
#include <string>

#include "core/config/Config.hpp"

namespace fsci::test {

inline core::Config newton_3d_config(double c_n) {
  return core::Config::load(std::string(FSCI_SOURCE_DIR) + "/configs/ball-on-block-3d.yaml",
                            {"fields.contact.pairs[0].c_n=" + std::to_string(c_n)});
}

}  // namespace fsci::test
