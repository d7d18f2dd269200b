#include "core/la/BlockSystem.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace fsci::core {

int BlockLayout::add(std::string name, int size) {
  if (size < 0) throw std::invalid_argument("BlockLayout: block '" + name + "' has negative size");
  if (std::find(names_.begin(), names_.end(), name) != names_.end())
    throw std::invalid_argument("BlockLayout: block '" + name + "' added twice");
  names_.push_back(std::move(name));
  offsets_.push_back(offsets_.back() + size);
  return num_blocks() - 1;
}

int BlockLayout::index(const std::string& name) const {
  for (int b = 0; b < num_blocks(); ++b)
    if (names_[b] == name) return b;
  std::string known;
  for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("BlockLayout: no block '" + name + "' (blocks: " + known + ")");
}

int BlockLayout::block_of(int global) const {
  const auto it = std::upper_bound(offsets_.begin(), offsets_.end(), global);
  return static_cast<int>(it - offsets_.begin()) - 1;
}

std::vector<std::vector<int>> BlockLayout::index_sets() const {
  std::vector<std::vector<int>> out(num_blocks());
  for (int b = 0; b < num_blocks(); ++b) {
    out[b].resize(size(b));
    std::iota(out[b].begin(), out[b].end(), offset(b));
  }
  return out;
}

BlockMatrix::BlockMatrix(BlockLayout layout, std::string label)
    : BlockMatrix(layout, layout, std::move(label)) {}

BlockMatrix::BlockMatrix(BlockLayout rows, BlockLayout cols, std::string label)
    : rows_(std::move(rows)), cols_(std::move(cols)) {
  A_.set_label(std::move(label));
}

SparsityBuilder& BlockMatrix::builder() {
  if (!builder_) builder_.emplace(rows_.total(), cols_.total());
  return *builder_;
}

void BlockMatrix::add_pattern(int bi, int bj, const SparseMatrix& sub) {
  if (sub.rows() != rows_.size(bi) || sub.cols() != cols_.size(bj))
    throw std::invalid_argument("BlockMatrix::add_pattern: a " + std::to_string(sub.rows()) +
                                " x " + std::to_string(sub.cols()) + " pattern for block (" +
                                rows_.name(bi) + ", " + cols_.name(bj) + ") of size " +
                                std::to_string(rows_.size(bi)) + " x " +
                                std::to_string(cols_.size(bj)));
  builder().add_pattern(sub, rows_.offset(bi), cols_.offset(bj));
}

void BlockMatrix::add_pattern(int bi, int bj, std::span<const int> r, std::span<const int> c) {
  for (int i : r)
    if (i >= rows_.size(bi)) throw std::out_of_range("BlockMatrix::add_pattern: row outside block");
  for (int j : c)
    if (j >= cols_.size(bj))
      throw std::out_of_range("BlockMatrix::add_pattern: column outside block");
  builder().add(r, c, rows_.offset(bi), cols_.offset(bj));
}

void BlockMatrix::add_entry_pattern(int bi, int bj, int r, int c) {
  const int rr[1] = {r}, cc[1] = {c};
  add_pattern(bi, bj, rr, cc);
}

bool BlockMatrix::build_pattern() {
  const bool changed = builder().build(A_);
  builder_.reset();
  return changed;
}

SparseMatrixType BlockMatrix::extract(int bi, int bj) const {
  return A_.eigen().block(rows_.offset(bi), cols_.offset(bj), rows_.size(bi), cols_.size(bj));
}

}  // namespace fsci::core
