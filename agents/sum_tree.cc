#include "serl/agents/sum_tree.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace serl {

SumTree::SumTree(std::int64_t capacity) : capacity_(capacity), base_(1) {
  if (capacity <= 0) throw std::invalid_argument("SumTree: capacity must be positive");
  while (base_ < capacity) base_ *= 2;
  sum_.assign(2 * base_, 0.0);
  min_.assign(2 * base_, std::numeric_limits<double>::infinity());
}

void SumTree::Set(std::int64_t leaf, double value) {
  std::int64_t node = base_ + leaf;
  sum_[node] = value;
  min_[node] = value;
  for (node /= 2; node >= 1; node /= 2) {
    sum_[node] = sum_[2 * node] + sum_[2 * node + 1];
    min_[node] = std::min(min_[2 * node], min_[2 * node + 1]);
  }
}

std::int64_t SumTree::Find(double prefix) const {
  std::int64_t node = 1;
  while (node < base_) {
    const std::int64_t left = 2 * node;
    // Go right only into a subtree that holds mass, so rounding never lands on an empty leaf.
    if (prefix < sum_[left] || sum_[left + 1] <= 0.0) {
      node = left;
    } else {
      prefix -= sum_[left];
      node = left + 1;
    }
  }
  return node - base_;
}

}  // namespace serl
