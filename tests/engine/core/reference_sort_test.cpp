// graspscope: tests/engine/core/reference_sort_test.cpp — the tie orders of the references: numpy
// 1.24's argsort (fixture made by numpy itself) and grasp_nms's std::sort (through the NMS
// fixture with many tied scores).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "engine/core/random.h"
#include "engine/core/reference_sort.h"
#include "engine/grasp/grasp_nms.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

std::vector<std::size_t> asIndices(const io::NpyArray& a) {
  std::vector<std::size_t> out;
  for (double v : a.toDouble())
    out.push_back(static_cast<std::size_t>(v));
  return out;
}

TEST(ReferenceSort, ReproducesNumpysArgsortOfTiedScores) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const io::NpzReader z((test::fixturesDir() / "argsort_ties.npz").string());
  const std::vector<double> scores = z.read("scores").toDouble();
  ASSERT_EQ(scores.size(), 3000u);
  EXPECT_EQ(numpyArgsortReversed(scores), asIndices(z.read("argsort_reversed")));
  EXPECT_EQ(numpyArgsortOfNegated(scores), asIndices(z.read("argsort_negated")));
  // The fixture is not a stable order: a stable sort would differ, so the test can fail.
  std::vector<std::size_t> stable(scores.size());
  std::iota(stable.begin(), stable.end(), 0);
  std::stable_sort(stable.begin(), stable.end(),
                   [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  EXPECT_NE(stable, asIndices(z.read("argsort_negated")));
}

TEST(ReferenceSort, BothSortsOrderDistinctKeysAndSmallInputs) {
  SplitMix64 rng(7);
  for (std::size_t n : {0u, 1u, 2u, 3u, 16u, 17u, 100u, 5000u}) {
    std::vector<double> v(n);
    for (double& x : v)
      x = rng.uniform();
    const auto asc = numpyArgsort(v);
    ASSERT_EQ(asc.size(), n);
    for (std::size_t i = 1; i < n; ++i)
      EXPECT_LT(v[asc[i - 1]], v[asc[i]]);
    const auto desc = libstdcxxSortDescending(v);
    for (std::size_t i = 1; i < n; ++i)
      EXPECT_GT(v[desc[i - 1]], v[desc[i]]);
  }
  // numpy sorts NaN last.
  const std::vector<double> withNan = {0.5, std::nan(""), 0.1};
  EXPECT_EQ(numpyArgsort(withNan), (std::vector<std::size_t>{2, 0, 1}));
}

TEST(ReferenceSort, HeapFallbacksKeepAPermutation) {
  // Many equal keys on a ladder drive both introsorts deep; the result must still be a
  // sorted permutation.
  std::vector<double> v(20000);
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = static_cast<double>((i * 7919) % 5);
  for (const auto& order : {numpyArgsort(v), libstdcxxSortDescending(v)}) {
    std::vector<std::size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i)
      ASSERT_EQ(sorted[i], i);
  }
}

TEST(GraspNmsTies, ReproducesGraspNmsOnTiedScoresRowForRow) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const GraspGroup in =
      io::readGraspGroup((test::fixturesDir() / "nms_ties_input_4000.npy").string());
  const GraspGroup want =
      io::readGraspGroup((test::fixturesDir() / "nms_ties_output.npy").string());
  ASSERT_EQ(want.size(), 1517u);
  for (auto* nms : {&graspNmsReference, &graspNms}) {
    const auto kept = (*nms)(in, {});
    ASSERT_EQ(kept.size(), want.size());
    for (std::size_t i = 0; i < kept.size(); ++i)
      ASSERT_EQ(in[kept[i]].toRow(), want[i].toRow()) << "row " << i;
  }
}

}  // namespace
}  // namespace graspscope
