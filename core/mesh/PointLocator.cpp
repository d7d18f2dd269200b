#include "core/mesh/PointLocator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/fem/ShapeFunctions.hpp"

namespace fsci::core {

namespace {

constexpr int kMaxNodes = 27;

bool inside_reference(CellType t, const std::array<double, 3>& xi, double tol) {
  const int d = cell_dim(t);
  if (is_simplex(t)) {
    double s = 0;
    for (int i = 0; i < d; ++i) {
      if (xi[i] < -tol) return false;
      s += xi[i];
    }
    return s <= 1 + tol;
  }
  for (int i = 0; i < d; ++i)
    if (std::abs(xi[i]) > 1 + tol) return false;
  return true;
}

template <int D>
bool newton_inverse(const Mesh& mesh, CellType t, std::span<const int> nodes,
                    const std::array<double, 3>& x, double tol, std::array<double, 3>& xi_out) {
  const int n = static_cast<int>(nodes.size());
  double X[kMaxNodes * D], N[kMaxNodes], dN[kMaxNodes * D];
  double size = 0;  // cell diameter estimate, scales the residual test
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i) {
      X[a * D + i] = mesh.node(nodes[a])[i];
      size = std::max(size, std::abs(X[a * D + i] - X[i]));
    }
  Eigen::Matrix<double, D, 1> xi, target;
  for (int i = 0; i < D; ++i) target[i] = x[i];
  xi.setConstant(is_simplex(t) ? 1.0 / (D + 1) : 0.0);
  // Keep iterates in a box around the reference cell: outside it the polynomial map of a curved
  // cell may fold over and Newton would wander off.
  const double lo = is_simplex(t) ? -0.5 : -1.5, hi = 1.5;
  Eigen::Matrix<double, D, 1> r;
  for (int it = 0; it < 40; ++it) {
    shape_values(t, xi.data(), N);
    shape_gradients(t, xi.data(), dN);
    Eigen::Matrix<double, D, D> J = Eigen::Matrix<double, D, D>::Zero();
    r = target;
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < D; ++i) {
        r[i] -= N[a] * X[a * D + i];
        for (int j = 0; j < D; ++j) J(i, j) += X[a * D + i] * dN[a * D + j];
      }
    const double det = J.determinant();
    if (!(std::abs(det) > 0)) return false;
    const Eigen::Matrix<double, D, 1> step = J.inverse() * r;
    xi += step;
    for (int i = 0; i < D; ++i) xi[i] = std::clamp(xi[i], lo, hi);
    if (step.norm() < 1e-14) break;
  }
  // Final residual: a converged Newton hits the point; a clamped one does not.
  shape_values(t, xi.data(), N);
  r = target;
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i) r[i] -= N[a] * X[a * D + i];
  if (r.norm() > 1e-10 * std::max(size, std::numeric_limits<double>::min())) return false;
  xi_out = {0.0, 0.0, 0.0};
  for (int i = 0; i < D; ++i) xi_out[i] = xi[i];
  return inside_reference(t, xi_out, tol);
}

}  // namespace

PointLocator::PointLocator(const Mesh& mesh, double tolerance)
    : mesh_(mesh), tolerance_(tolerance), dim_(mesh.dim) {
  int total = 0;
  for (const CellBlock& b : mesh.blocks) {
    cell_start_.push_back(total);
    total += b.num_cells();
  }
  cell_start_.push_back(total);
  boxes_.assign(static_cast<size_t>(total) * 6, 0.0);
  std::array<double, 3> glo, ghi;
  glo.fill(std::numeric_limits<double>::max());
  ghi.fill(std::numeric_limits<double>::lowest());
  for (size_t bi = 0; bi < mesh.blocks.size(); ++bi) {
    const CellBlock& b = mesh.blocks[bi];
    // Quadratic cells can bulge past their nodes; widen their boxes generously.
    const double widen = cell_order(b.type) > 1 ? 0.15 : 1e-8;
    for (int c = 0; c < b.num_cells(); ++c) {
      double* box = &boxes_[static_cast<size_t>(cell_start_[bi] + c) * 6];
      for (int i = 0; i < 3; ++i)
        box[i] = std::numeric_limits<double>::max(),
        box[3 + i] = std::numeric_limits<double>::lowest();
      for (int n : b.cell(c))
        for (int i = 0; i < 3; ++i) {
          box[i] = std::min(box[i], mesh.node(n)[i]);
          box[3 + i] = std::max(box[3 + i], mesh.node(n)[i]);
        }
      double ext = 0;
      for (int i = 0; i < dim_; ++i) ext = std::max(ext, box[3 + i] - box[i]);
      for (int i = 0; i < 3; ++i) {
        box[i] -= widen * ext;
        box[3 + i] += widen * ext;
        glo[i] = std::min(glo[i], box[i]);
        ghi[i] = std::max(ghi[i], box[3 + i]);
      }
    }
  }
  if (total == 0) return;
  // About one cell per bucket: bucket edge h with (number of buckets) ~ (number of cells).
  double vol = 1.0;
  for (int i = 0; i < dim_; ++i) vol *= std::max(ghi[i] - glo[i], 1e-300);
  const double h = std::pow(vol / total, 1.0 / std::max(dim_, 1));
  for (int i = 0; i < 3; ++i) {
    lo_[i] = glo[i];
    nb_[i] =
        i < dim_ ? std::clamp(static_cast<int>(std::ceil((ghi[i] - glo[i]) / h)), 1, 1 << 10) : 1;
    width_[i] = std::max((ghi[i] - glo[i]) / nb_[i], 1e-300);
  }
  const int nbuckets = nb_[0] * nb_[1] * nb_[2];
  auto range = [&](const double* box, int i, int& a, int& b) {
    a = std::clamp(static_cast<int>(std::floor((box[i] - lo_[i]) / width_[i])), 0, nb_[i] - 1);
    b = std::clamp(static_cast<int>(std::floor((box[3 + i] - lo_[i]) / width_[i])), 0, nb_[i] - 1);
  };
  bucket_start_.assign(nbuckets + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (int k = 0; k < nbuckets; ++k) bucket_start_[k + 1] += bucket_start_[k];
      bucket_cells_.resize(bucket_start_[nbuckets]);
      fill.assign(bucket_start_.begin(), bucket_start_.end() - 1);
    }
    for (int g = 0; g < total; ++g) {
      const double* box = &boxes_[static_cast<size_t>(g) * 6];
      int r[3][2];
      for (int i = 0; i < 3; ++i) range(box, i, r[i][0], r[i][1]);
      for (int k = r[2][0]; k <= r[2][1]; ++k)
        for (int j = r[1][0]; j <= r[1][1]; ++j)
          for (int i = r[0][0]; i <= r[0][1]; ++i) {
            const int bk = bucket_index(i, j, k);
            if (pass == 0)
              ++bucket_start_[bk + 1];
            else
              bucket_cells_[fill[bk]++] = g;
          }
    }
  }
}

bool PointLocator::inverse_map(int block, int cell, const std::array<double, 3>& x,
                               std::array<double, 3>& xi) const {
  const CellBlock& b = mesh_.blocks[block];
  if (cell_dim(b.type) != dim_) return false;
  if (dim_ == 2) return newton_inverse<2>(mesh_, b.type, b.cell(cell), x, tolerance_, xi);
  if (dim_ == 3) return newton_inverse<3>(mesh_, b.type, b.cell(cell), x, tolerance_, xi);
  return false;
}

std::optional<PointLocation> PointLocator::locate(const std::array<double, 3>& x) const {
  if (bucket_start_.empty()) return std::nullopt;
  int idx[3];
  for (int i = 0; i < 3; ++i) {
    if (i < dim_ && (x[i] < lo_[i] || x[i] > lo_[i] + nb_[i] * width_[i])) return std::nullopt;
    idx[i] = i < dim_ ? std::clamp(static_cast<int>(std::floor((x[i] - lo_[i]) / width_[i])), 0,
                                   nb_[i] - 1)
                      : 0;
  }
  const int bk = bucket_index(idx[0], idx[1], idx[2]);
  for (int p = bucket_start_[bk]; p < bucket_start_[bk + 1]; ++p) {
    const int g = bucket_cells_[p];
    const double* box = &boxes_[static_cast<size_t>(g) * 6];
    bool in_box = true;
    for (int i = 0; i < dim_; ++i) in_box = in_box && x[i] >= box[i] && x[i] <= box[3 + i];
    if (!in_box) continue;
    const int block = static_cast<int>(std::upper_bound(cell_start_.begin(), cell_start_.end(), g) -
                                       cell_start_.begin()) -
                      1;
    PointLocation loc;
    loc.block = block;
    loc.cell = g - cell_start_[block];
    if (inverse_map(loc.block, loc.cell, x, loc.xi)) return loc;
  }
  return std::nullopt;
}

void PointLocator::evaluate(const PointLocation& where, std::span<const double> values,
                            int components, double* out) const {
  const CellBlock& b = mesh_.blocks[where.block];
  double N[kMaxNodes];
  shape_values(b.type, where.xi.data(), N);
  for (int c = 0; c < components; ++c) out[c] = 0.0;
  const auto nodes = b.cell(where.cell);
  for (size_t a = 0; a < nodes.size(); ++a)
    for (int c = 0; c < components; ++c)
      out[c] += N[a] * values[static_cast<size_t>(nodes[a]) * components + c];
}

std::optional<std::vector<double>> PointLocator::evaluate_at(const std::array<double, 3>& x,
                                                             std::span<const double> values,
                                                             int components) const {
  const auto loc = locate(x);
  if (!loc) return std::nullopt;
  std::vector<double> out(components);
  evaluate(*loc, values, components, out.data());
  return out;
}

}  // namespace fsci::core
