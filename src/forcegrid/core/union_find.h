#pragma once
// Disjoint sets of the indices 0 .. size - 1, with path halving: which nodes are one (merged seam
// nodes, lattice nodes joined across a cut, the connected parts of a frame).
#include <numeric>
#include <vector>

namespace forcegrid {

class UnionFind {
 public:
  explicit UnionFind(int size = 0) : parent_(size) { std::iota(parent_.begin(), parent_.end(), 0); }

  //! A new set of one index; returns the index.
  int add() {
    parent_.push_back(static_cast<int>(parent_.size()));
    return static_cast<int>(parent_.size()) - 1;
  }
  int find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  //! Joins the sets of into and from; the root of into's set stays the root.
  void join(int into, int from) { parent_[find(from)] = find(into); }
  int size() const { return static_cast<int>(parent_.size()); }

 private:
  std::vector<int> parent_;
};

}  // namespace forcegrid
