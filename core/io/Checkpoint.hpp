#pragma once
// A restartable snapshot: named vectors and scalars written to one HDF5 file. The file is
// written to "<path>.tmp" and renamed over <path> only when complete, so a run killed while
// writing leaves the previous checkpoint intact.
#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

namespace fsci::core {

struct Checkpoint {
  int step = 0;
  double time = 0, dt = 0;
  std::map<std::string, Eigen::VectorXd> vectors;  // "structure/displacement", ...
  std::map<std::string, double> scalars;
  std::map<std::string, std::string> strings;  // e.g. the resolved config text

  void write(const std::string& path) const;        // atomic (tmp + rename)
  static Checkpoint read(const std::string& path);  // throws std::runtime_error if unreadable
  const Eigen::VectorXd& vector(const std::string& name) const;  // throws if absent
};

}  // namespace fsci::core
