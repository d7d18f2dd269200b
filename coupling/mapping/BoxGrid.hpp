#pragma once
// A uniform grid over a bounding box that buckets items by the boxes they cover, for the
// neighbour queries of the interface mappings (nodes within a radius, faces near a point).
// Interfaces hold 1e2-1e5 nodes: a grid with about one item per cell answers each query in
// constant time, and is built in one pass.
//
//   BoxGrid g(lo, hi, cell_size);
//   g.insert(id, box_lo, box_hi);                  // per item (a point: box_lo == box_hi)
//   g.visit(p, radius, [&](int id) { ... });       // every item whose cells meet the ball's box
// (an item may be visited more than once when it covers several cells: callers deduplicate or
// do idempotent work).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace fsci::coupling {

class BoxGrid {
 public:
  BoxGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell) : lo_(lo) {
    cell_ = cell > 0 ? cell : 1.0;
    // At most ~4M cells, whatever the caller asked for.
    for (;;) {
      double total = 1;
      for (int i = 0; i < 3; ++i) total *= std::ceil((hi[i] - lo[i]) / cell_) + 1;
      if (total <= 4e6) break;
      cell_ *= 2;
    }
    for (int i = 0; i < 3; ++i)
      n_[i] = std::max(1, static_cast<int>(std::ceil((hi[i] - lo[i]) / cell_)) + 1);
    cells_.resize(static_cast<size_t>(n_[0]) * n_[1] * n_[2]);
  }

  void insert(int id, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    int i0[3], i1[3];
    range(a, b, i0, i1);
    for (int k = i0[2]; k <= i1[2]; ++k)
      for (int j = i0[1]; j <= i1[1]; ++j)
        for (int i = i0[0]; i <= i1[0]; ++i) cells_[index(i, j, k)].push_back(id);
  }

  template <class F>
  void visit(const Eigen::Vector3d& p, double radius, F&& f) const {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
    int i0[3], i1[3];
    range(p - r, p + r, i0, i1);
    for (int k = i0[2]; k <= i1[2]; ++k)
      for (int j = i0[1]; j <= i1[1]; ++j)
        for (int i = i0[0]; i <= i1[0]; ++i)
          for (int id : cells_[index(i, j, k)]) f(id);
  }

 private:
  Eigen::Vector3d lo_;
  double cell_ = 1.0;
  int n_[3] = {1, 1, 1};
  std::vector<std::vector<int>> cells_;

  size_t index(int i, int j, int k) const {
    return (static_cast<size_t>(k) * n_[1] + j) * n_[0] + i;
  }
  void range(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int* i0, int* i1) const {
    for (int d = 0; d < 3; ++d) {
      i0[d] = std::clamp(static_cast<int>(std::floor((a[d] - lo_[d]) / cell_)), 0, n_[d] - 1);
      i1[d] = std::clamp(static_cast<int>(std::floor((b[d] - lo_[d]) / cell_)), 0, n_[d] - 1);
    }
  }
};

}  // namespace fsci::coupling
