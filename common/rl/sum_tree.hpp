// A sum tree for proportional prioritized replay (Schaul et al. 2015): leaf i holds priority p_i,
// every inner node the sum of its children, so the total is at the root, a priority changes in
// O(log n), and a leaf is drawn with probability p_i / total by descending from the root with a
// uniform number u in [0, total). Stored as an array: node k has children 2k+1 and 2k+2, the
// leaves are the last `capacity` nodes (capacity rounded up to a power of two).
// update() and find() are exercises 4.3 and 4.4 (solutions/04_dqn/sum_tree.cpp).
#pragma once

#include <cstdint>
#include <vector>

namespace rl {

class SumTree {
 public:
  explicit SumTree(std::int64_t capacity);

  std::int64_t capacity() const { return capacity_; }
  double total() const { return nodes_[0]; }
  double priority(std::int64_t leaf) const { return nodes_[leaf_node(leaf)]; }
  double max_priority() const { return max_priority_; }  // the largest priority ever set

  // Sets leaf `leaf` to `priority` (>= 0) and repairs the sums on its path to the root. Exercise 4.3.
  void update(std::int64_t leaf, double priority);
  // The leaf whose cumulative range [sum of earlier leaves, that sum + its priority) holds u,
  // for 0 <= u < total(). Exercise 4.4.
  std::int64_t find(double u) const;

  // Node values, for tests (index 0 is the root).
  const std::vector<double>& nodes() const { return nodes_; }
  std::int64_t leaf_node(std::int64_t leaf) const { return leaves_ - 1 + leaf; }

 private:
  std::int64_t capacity_, leaves_;
  std::vector<double> nodes_;  // 2 * leaves - 1 entries
  double max_priority_ = 1.0;
};

}  // namespace rl
