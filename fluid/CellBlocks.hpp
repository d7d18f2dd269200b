#pragma once
// Dense per-cell blocks of derivatives of the fluid's element residuals, as the monolithic
// coupling consumes them (coupling/monolithic/): for each cell, its rows (the global DOFs of
// the cell in element order), its columns (global DOFs, or node * dim + i for derivatives with
// respect to node displacements) and a row-major block rows x columns. The arrays are
// concatenated over the cells; *_start[c] is where cell c begins.
//
// Calling order: blocks.clear(); a FluidAssembler fills it; the consumer walks
//   for c < num_cells(): rows(c), cols(c), block(c).
#include <cstddef>
#include <span>
#include <vector>

namespace fsci::fluid {

struct CellBlocks {
  std::vector<int> row_ids, col_ids;
  std::vector<double> values;
  std::vector<size_t> row_start{0}, col_start{0}, value_start{0};

  int num_cells() const { return static_cast<int>(row_start.size()) - 1; }
  std::span<const int> rows(int c) const {
    return {row_ids.data() + row_start[c], row_start[c + 1] - row_start[c]};
  }
  std::span<const int> cols(int c) const {
    return {col_ids.data() + col_start[c], col_start[c + 1] - col_start[c]};
  }
  const double* block(int c) const { return values.data() + value_start[c]; }
  void clear() {
    row_ids.clear();
    col_ids.clear();
    values.clear();
    row_start.assign(1, 0);
    col_start.assign(1, 0);
    value_start.assign(1, 0);
  }
  // Appends a cell with nr rows and nc columns; returns its block (zeroed) to fill.
  double* append(std::span<const int> rows, std::span<const int> cols) {
    row_ids.insert(row_ids.end(), rows.begin(), rows.end());
    col_ids.insert(col_ids.end(), cols.begin(), cols.end());
    const size_t v0 = values.size();
    values.resize(v0 + rows.size() * cols.size(), 0.0);
    row_start.push_back(row_ids.size());
    col_start.push_back(col_ids.size());
    value_start.push_back(values.size());
    return values.data() + v0;
  }
};

}  // namespace fsci::fluid
