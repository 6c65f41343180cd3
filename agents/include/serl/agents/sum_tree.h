#pragma once

#include <cstdint>
#include <vector>

namespace serl {

// Binary sum tree and min tree over `capacity` leaves (Schaul et al. 2016, Appendix B.2.1):
// set a leaf, read the total and the smallest set leaf, and find the leaf where a prefix sum
// falls, each in O(log n). Leaves never set count 0 in the sum and +∞ in the min.
class SumTree {
 public:
  explicit SumTree(std::int64_t capacity);

  void Set(std::int64_t leaf, double value);
  double Get(std::int64_t leaf) const { return sum_[base_ + leaf]; }
  double Total() const { return sum_[1]; }
  double Min() const { return min_[1]; }
  // The leaf i with Σ_{j<i} v_j ≤ prefix < Σ_{j≤i} v_j, for 0 ≤ prefix < Total(); a prefix at
  // or above the total (rounding) gives the last leaf with a positive value.
  std::int64_t Find(double prefix) const;
  std::int64_t capacity() const { return capacity_; }

 private:
  std::int64_t capacity_;
  std::int64_t base_;  // index of leaf 0: the smallest power of two ≥ capacity
  std::vector<double> sum_;
  std::vector<double> min_;
};

}  // namespace serl
