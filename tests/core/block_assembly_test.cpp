// BlockAssembly against setFromTriplets: the same pattern and bit-identical sums, held freedoms
// left out, for elements of two and of three nodes.
#include "forcegrid/core/block_assembly.h"

#include <gtest/gtest.h>

#include <array>
#include <random>

namespace forcegrid {
namespace {

template <int N>
void expect_same_as_triplets(int nodes, const std::vector<std::array<int, N>>& elements) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<int> index(6 * nodes, -1);
  int size = 0;
  for (int i = 0; i < 6 * nodes; ++i)
    if (i % 7 != 3) index[i] = size++;  // some freedoms held
  using Matrix = Eigen::Matrix<double, 6 * N, 6 * N>;
  std::vector<Matrix> k(elements.size());
  for (auto& m : k) m = Matrix::NullaryExpr([&] { return value(random); });
  std::vector<Eigen::Triplet<double>> trip;
  BlockAssembly assembly(index, size, elements);
  for (size_t e = 0; e < elements.size(); ++e) {
    assembly.add(elements[e], k[e]);
    for (int a = 0; a < 6 * N; ++a)
      for (int b = 0; b < 6 * N; ++b) {
        const int r = index[6 * elements[e][a / 6] + a % 6], c = index[6 * elements[e][b / 6] + b % 6];
        if (r >= 0 && c >= 0) trip.emplace_back(r, c, k[e](a, b));
      }
  }
  assembly.add_at_node(2, 0, 1, 0.25);
  trip.emplace_back(index[12], index[13], 0.25);
  Eigen::SparseMatrix<double> expected(size, size);
  expected.setFromTriplets(trip.begin(), trip.end());
  const Eigen::SparseMatrix<double> got = assembly.take();
  ASSERT_EQ(got.nonZeros(), expected.nonZeros());
  for (int c = 0; c < size; ++c) {
    Eigen::SparseMatrix<double>::InnerIterator g(got, c), x(expected, c);
    for (; g && x; ++g, ++x) {
      ASSERT_EQ(g.row(), x.row()) << "column " << c;
      EXPECT_EQ(g.value(), x.value()) << "(" << g.row() << ", " << c << ")";  // bit for bit
    }
    EXPECT_FALSE(g || x) << "column " << c;
  }
}

TEST(BlockAssembly, TrianglesSumAsSetFromTripletsDoes) {
  // A strip of triangles: every inner node shared by several elements.
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i < 6; ++i) triangles.push_back({i, i + 1, i + 2});
  triangles.push_back({0, 4, 7});
  expect_same_as_triplets<3>(8, triangles);
}

TEST(BlockAssembly, MembersSumAsSetFromTripletsDoes) {
  // Members in any node order, one node pair twice.
  expect_same_as_triplets<2>(6, {{{0, 1}}, {{2, 1}}, {{1, 2}}, {{5, 3}}, {{3, 4}}, {{4, 0}}, {{2, 5}}});
}

}  // namespace
}  // namespace forcegrid
