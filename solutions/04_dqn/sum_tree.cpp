// Chapter 04 solutions: the sum tree's update and search (exercises 4.3 and 4.4).
#include "rl/sum_tree.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/error.hpp"  // rl::exercise_not_implemented, used by the generated exercise stubs

namespace rl {

SumTree::SumTree(std::int64_t capacity) : capacity_(capacity), leaves_(1) {
  if (capacity <= 0) throw std::invalid_argument("SumTree: capacity must be positive");
  while (leaves_ < capacity) leaves_ *= 2;
  nodes_.assign(2 * leaves_ - 1, 0.0);
}

void SumTree::update(std::int64_t leaf, double priority) {
  if (leaf < 0 || leaf >= capacity_) throw std::out_of_range("SumTree::update: leaf outside the tree");
  if (!(priority >= 0)) throw std::invalid_argument("SumTree::update: priority must be >= 0");
  max_priority_ = std::max(max_priority_, priority);
  // EXERCISE 4.3 BEGIN: sum-tree update, eq. (4.5)
  // HINT: set the leaf's node (leaf_node(leaf)) to priority, then walk up: parent = (node - 1) / 2,
  // HINT: and set each parent to the sum of its two children (2 parent + 1 and 2 parent + 2) until the root.
  std::int64_t node = leaf_node(leaf);
  nodes_[node] = priority;
  while (node > 0) {
    node = (node - 1) / 2;
    nodes_[node] =
        nodes_[2 * node + 1] + nodes_[2 * node + 2];
  }
  // EXERCISE 4.3 END
}

std::int64_t SumTree::find(double u) const {
  std::int64_t node = 0;
  // EXERCISE 4.4 BEGIN: sum-tree search, eq. (4.6)
  // HINT: from the root, while node is not a leaf (node < leaves_ - 1): go left if u < the left child's
  // HINT: sum; otherwise subtract the left sum from u and go right. Stop at the leaf (leave `node`
  // HINT: there): the code after this region turns it into a leaf index and guards against rounding.
  while (node < leaves_ - 1) {
    const std::int64_t left = 2 * node + 1;
    const double left_sum = nodes_[left];
    if (u < left_sum) {
      node = left;
    } else {
      u -= left_sum;
      node = left + 1;
    }
  }
  // EXERCISE 4.4 END
  // Rounding can leave u just past the last positive leaf; step back to a leaf with priority.
  std::int64_t leaf = std::min(node - (leaves_ - 1), capacity_ - 1);
  while (leaf > 0 && nodes_[leaf_node(leaf)] <= 0) --leaf;
  return leaf;
}

}  // namespace rl
