#pragma once
// A sparse matrix over six freedoms per node, its pattern fixed by which nodes share an element,
// summed into in place. Adding the element matrices in turn gives each entry the same sum, in the
// same order, as a list of triplets of every element entry given to setFromTriplets — without the
// list and its sort (5 million triplets for the Sun Valley's FE mesh at h = 1: 0.45 s of its 0.55 s
// assembly).
#include <algorithm>
#include <vector>

#include <Eigen/Sparse>

namespace forcegrid {

class BlockAssembly {
 public:
  //! index: the matrix row and column of each of the 6 #nodes freedoms, or -1 where a freedom is held;
  //! the free ones are numbered in the order of the freedoms. elements: each element's nodes.
  template <class Elements>
  BlockAssembly(const std::vector<int>& index, int size, const Elements& elements)
      : index_(index), neighbours_(index.size() / 6) {
    for (const auto& e : elements)
      for (int p : e)
        for (int q : e) neighbours_[q].push_back(p);
    const int nodes = static_cast<int>(neighbours_.size());
    rank_.assign(index.size(), -1);
    std::vector<int> free_of(nodes, 0);
    for (int i = 0; i < nodes; ++i)
      for (int r = 0; r < 6; ++r)
        if (index[6 * i + r] >= 0) rank_[6 * i + r] = free_of[i]++;
    offset_.resize(nodes);
    matrix_.resize(size, size);
    std::vector<int> per_column(size, 0);
    for (int j = 0; j < nodes; ++j) {
      auto& n = neighbours_[j];
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
      int rows = 0;
      for (int i : n) offset_[j].push_back(rows), rows += free_of[i];
      for (int c = 0; c < 6; ++c)
        if (index[6 * j + c] >= 0) per_column[index[6 * j + c]] = rows;
    }
    matrix_.reserve(per_column);
    for (int j = 0; j < nodes; ++j)
      for (int c = 0; c < 6; ++c)
        if (const int col = index[6 * j + c]; col >= 0)
          for (int i : neighbours_[j])
            for (int r = 0; r < 6; ++r)
              if (index[6 * i + r] >= 0) matrix_.insert(index[6 * i + r], col) = 0.0;
    matrix_.makeCompressed();
  }

  //! Adds the 6N x 6N matrix of an element over nodes[0..N-1] (the freedoms of each node in turn),
  //! row by row; held freedoms are left out.
  template <class Nodes, class Matrix>
  void add(const Nodes& nodes, const Matrix& k) {
    const int count = static_cast<int>(nodes.size());
    for (int a = 0; a < count; ++a)
      for (int b = 0; b < count; ++b) {
        const int p = nodes[a], q = nodes[b];
        const auto& n = neighbours_[q];
        const int block = offset_[q][std::lower_bound(n.begin(), n.end(), p) - n.begin()];
        for (int r = 0; r < 6; ++r) {
          if (rank_[6 * p + r] < 0) continue;
          for (int c = 0; c < 6; ++c)
            if (const int col = index_[6 * q + c]; col >= 0)
              matrix_.valuePtr()[matrix_.outerIndexPtr()[col] + block + rank_[6 * p + r]] += k(6 * a + r, 6 * b + c);
        }
      }
  }

  //! Adds v to the entry of freedoms (6 node + r, 6 node + c) of one node, if both are free.
  void add_at_node(int node, int r, int c, double v) {
    const int row = index_[6 * node + r], col = index_[6 * node + c];
    if (row < 0 || col < 0) return;
    const auto& n = neighbours_[node];
    const int block = offset_[node][std::lower_bound(n.begin(), n.end(), node) - n.begin()];
    matrix_.valuePtr()[matrix_.outerIndexPtr()[col] + block + rank_[6 * node + r]] += v;
  }

  //! The assembled matrix.
  Eigen::SparseMatrix<double> take() { return std::move(matrix_); }

 private:
  const std::vector<int>& index_;
  std::vector<std::vector<int>> neighbours_;  //!< each node's element neighbours, itself included, ascending
  std::vector<std::vector<int>> offset_;      //!< where each neighbour's rows begin in the node's columns
  std::vector<int> rank_;                     //!< a free freedom's place among its node's free ones
  Eigen::SparseMatrix<double> matrix_;
};

}  // namespace forcegrid
