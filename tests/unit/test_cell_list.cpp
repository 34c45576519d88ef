// CellList against brute force: uniform, clustered, widely spread and lattice sets in
// 1, 2 and 3 dimensions, with points exactly at the cutoff distance.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "dsph_cell_list.h"

namespace {

std::vector<int> brute_force_neighbours(const std::vector<double>& x, int dim, double cutoff, int i)
{
  std::vector<int> out;
  const int n = static_cast<int>(x.size() / 3);
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    double rsq = 0.0;
    for (int a = 0; a < dim; ++a) {
      const double d = x[3 * i + a] - x[3 * j + a];
      rsq += d * d;
    }
    if (rsq < cutoff * cutoff) out.push_back(j);
  }
  return out;  // ascending by construction
}

// Compares every point's neighbour list; returns the total number of pairs found so the
// caller can check that the set was not trivially empty.
long check_against_brute_force(const std::vector<double>& x, int dim, double cutoff, const std::string& label)
{
  const int n = static_cast<int>(x.size() / 3);
  const dsph::CellList cells(x.data(), n, dim, cutoff);
  std::vector<int> found = {-7, 12345};  // must be cleared by neighbours()
  long pairs = 0;
  for (int i = 0; i < n; ++i) {
    cells.neighbours(i, found);
    const std::vector<int> expected = brute_force_neighbours(x, dim, cutoff, i);
    EXPECT_EQ(found, expected) << label << ", point " << i;
    for (std::size_t k = 1; k < found.size(); ++k) EXPECT_LT(found[k - 1], found[k]) << label << ", point " << i;
    for (int j : found) EXPECT_NE(j, i) << label;
    pairs += static_cast<long>(found.size());
  }
  return pairs;
}

// Components beyond dim get garbage so that the test catches their use.
std::vector<double> uniform_points(int n, int dim, double box, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-0.5 * box, 0.5 * box);
  std::uniform_real_distribution<double> garbage(-1e3, 1e3);
  std::vector<double> x(3 * n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) x[3 * i + a] = a < dim ? coordinate(rng) : garbage(rng);
  return x;
}

// A few tight Gaussian clusters far apart, plus some exact duplicates (distance 0).
std::vector<double> clustered_points(int n, int dim, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> centre(-50.0, 50.0);
  std::normal_distribution<double> spread(0.0, 0.3);
  std::vector<std::array<double, 3>> centres(4);
  for (auto& c : centres)
    for (double& value : c) value = centre(rng);
  std::vector<double> x(3 * n, 0.0);
  for (int i = 0; i < n; ++i) {
    const auto& c = centres[i % centres.size()];
    for (int a = 0; a < dim; ++a) x[3 * i + a] = c[a] + spread(rng);
    if (i % 17 == 5)
      for (int a = 0; a < 3; ++a) x[3 * i + a] = x[3 * (i - 1) + a];
  }
  return x;
}

// Spread far beyond 2^20 cells per axis, so the cell size must grow past the cutoff.
std::vector<double> widely_spread_points(int n, int dim, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-3e7, 3e7);
  std::uniform_real_distribution<double> near(-1.5, 1.5);
  std::vector<double> x(3 * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < dim; ++a) {
      // Every other point sits next to the previous one, so some pairs are within reach.
      x[3 * i + a] = (i % 2 == 1) ? x[3 * (i - 1) + a] + near(rng) : coordinate(rng);
    }
  return x;
}

class CellListRandom : public ::testing::TestWithParam<std::tuple<int, unsigned>> {};

TEST_P(CellListRandom, UniformSetMatchesBruteForce)
{
  const auto [dim, seed] = GetParam();
  const int n = dim == 1 ? 300 : dim == 2 ? 600 : 900;
  const double box = dim == 1 ? 60.0 : dim == 2 ? 12.0 : 6.0;
  for (double cutoff : {0.3, 1.0, 2.7}) {
    const auto x = uniform_points(n, dim, box, seed);
    EXPECT_GT(check_against_brute_force(x, dim, cutoff, "uniform cutoff " + std::to_string(cutoff)), 0);
  }
}

TEST_P(CellListRandom, ClusteredSetMatchesBruteForce)
{
  const auto [dim, seed] = GetParam();
  const auto x = clustered_points(500, dim, seed);
  EXPECT_GT(check_against_brute_force(x, dim, 0.5, "clustered"), 0);
}

TEST_P(CellListRandom, WidelySpreadSetMatchesBruteForce)
{
  const auto [dim, seed] = GetParam();
  const auto x = widely_spread_points(400, dim, seed);
  EXPECT_GT(check_against_brute_force(x, dim, 1.0, "widely spread"), 0);
}

INSTANTIATE_TEST_SUITE_P(Seeds, CellListRandom,
                         ::testing::Combine(::testing::Values(1, 2, 3), ::testing::Values(1u, 7u, 2024u)),
                         [](const ::testing::TestParamInfo<std::tuple<int, unsigned>>& info) {
                           return std::to_string(std::get<0>(info.param)) + "d_seed_" +
                                  std::to_string(std::get<1>(info.param));
                         });

// On a lattice whose spacing equals the cutoff (all exact in binary), lattice neighbours
// lie exactly at the cutoff and must be excluded; diagonal ones are farther still.
TEST(CellList, PointsExactlyAtCutoffAreExcluded)
{
  for (int dim = 1; dim <= 3; ++dim) {
    const double spacing = 0.5;
    const int n_side = dim == 1 ? 20 : dim == 2 ? 10 : 5;
    std::vector<double> x;
    const int ny = dim > 1 ? n_side : 1, nz = dim > 2 ? n_side : 1;
    for (int a = 0; a < n_side; ++a)
      for (int b = 0; b < ny; ++b)
        for (int c = 0; c < nz; ++c) {
          x.push_back(a * spacing - 1.0);
          x.push_back(dim > 1 ? b * spacing : 0.0);
          x.push_back(dim > 2 ? c * spacing : 0.0);
        }
    const dsph::CellList at_cutoff(x.data(), static_cast<int>(x.size() / 3), dim, spacing);
    std::vector<int> found;
    for (int i = 0; i < static_cast<int>(x.size() / 3); ++i) {
      at_cutoff.neighbours(i, found);
      EXPECT_TRUE(found.empty()) << "dim " << dim << " point " << i << " has " << found.size();
    }
    // Just above the spacing, the 2*dim axis neighbours of an interior point appear.
    const double above = std::nextafter(spacing, 1.0);
    const dsph::CellList just_above(x.data(), static_cast<int>(x.size() / 3), dim, above);
    const int interior = dim == 1 ? 10 : dim == 2 ? 5 * 10 + 5 : (2 * 5 + 2) * 5 + 2;
    just_above.neighbours(interior, found);
    EXPECT_EQ(static_cast<int>(found.size()), 2 * dim) << "dim " << dim;
    check_against_brute_force(x, dim, spacing, "lattice at cutoff");
    check_against_brute_force(x, dim, above, "lattice above cutoff");
  }
}

TEST(CellList, PairAtExactCutoffInOneDimension)
{
  const std::vector<double> x = {0.25, 0, 0, 1.25, 0, 0, 1.2499999999, 0, 0};
  const dsph::CellList cells(x.data(), 3, 1, 1.0);
  std::vector<int> found;
  cells.neighbours(0, found);
  EXPECT_EQ(found, std::vector<int>({2}));
  cells.neighbours(1, found);
  EXPECT_EQ(found, std::vector<int>({2}));
  cells.neighbours(2, found);
  EXPECT_EQ(found, std::vector<int>({0, 1}));
}

TEST(CellList, TinyAndEmptySets)
{
  const std::vector<double> one = {3.0, -2.0, 1.0};
  const dsph::CellList single(one.data(), 1, 3, 1.0);
  std::vector<int> found = {4};
  single.neighbours(0, found);
  EXPECT_TRUE(found.empty());
  EXPECT_NO_THROW(dsph::CellList(nullptr, 0, 2, 1.0));
}

TEST(CellList, RejectsInvalidArguments)
{
  const std::vector<double> x = {0, 0, 0};
  EXPECT_THROW(dsph::CellList(x.data(), 1, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(dsph::CellList(x.data(), 1, 4, 1.0), std::invalid_argument);
  EXPECT_THROW(dsph::CellList(x.data(), 1, 2, 0.0), std::invalid_argument);
  EXPECT_THROW(dsph::CellList(x.data(), 1, 2, -1.0), std::invalid_argument);
  EXPECT_THROW(dsph::CellList(x.data(), 1, 2, std::nan("")), std::invalid_argument);
}

}  // namespace
