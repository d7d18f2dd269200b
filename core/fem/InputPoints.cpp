#include "core/fem/InputPoints.hpp"

#include <cmath>

#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::core {

namespace {

// Nodes and Gauss points of every cell of a block.
void add_block_points(const Mesh& mesh, const CellBlock& b, std::vector<double>& out) {
  if (b.num_cells() == 0) return;
  const int nn = b.nodes_per_cell();
  const QuadratureRule& rule = quadrature(b.type, 2 * cell_order(b.type) + 1);
  const Tabulation tab = tabulate(b.type, rule);
  out.reserve(out.size() + 3 * static_cast<size_t>(b.num_cells()) * (nn + rule.size()));
  for (int c = 0; c < b.num_cells(); ++c) {
    const auto cell = b.cell(c);
    for (int a = 0; a < nn; ++a) out.insert(out.end(), mesh.node(cell[a]), mesh.node(cell[a]) + 3);
    for (int q = 0; q < tab.num_points; ++q) {
      double x[3] = {0, 0, 0};
      const double* N = tab.values(q);
      for (int a = 0; a < nn; ++a)
        for (int i = 0; i < 3; ++i) x[i] += N[a] * mesh.node(cell[a])[i];
      out.insert(out.end(), x, x + 3);
    }
  }
}

}  // namespace

std::vector<double> face_points(const Mesh& mesh, const CellBlock& faces) {
  std::vector<double> out;
  add_block_points(mesh, faces, out);
  return out;
}

std::vector<double> node_points(const Mesh& mesh, const std::vector<int>& nodes) {
  std::vector<double> out;
  out.reserve(3 * nodes.size());
  for (int n : nodes) out.insert(out.end(), mesh.node(n), mesh.node(n) + 3);
  return out;
}

std::vector<double> cell_points(const Mesh& mesh) {
  std::vector<double> out;
  for (const CellBlock& b : mesh.blocks) add_block_points(mesh, b, out);
  return out;
}

std::optional<std::string> non_finite_at(const Expression& e, const std::vector<double>& xyz,
                                         double t, int dim) {
  if (e.is_constant()) return std::nullopt;  // checked when it was compiled
  const auto p = e.first_non_finite(xyz, t);
  if (!p) return std::nullopt;
  const double v = e((*p)[0], (*p)[1], (*p)[2], t);
  std::string at = fmt::format("({:.6g}, {:.6g}", (*p)[0], (*p)[1]);
  at += dim == 3 ? fmt::format(", {:.6g})", (*p)[2]) : std::string(")");
  return fmt::format("'{}' evaluates to {} at {} at t = {:.6g}", e.text(),
                     std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf"), at, t);
}

}  // namespace fsci::core
