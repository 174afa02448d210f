// The fixed summation tree over sample chunks: any split into chunk-aligned ranges covers the
// same nodes and adds up to the same bits as the whole.
#include "renderer/integrator/sample_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mapray {
namespace {

// Chunk c's value: large and small magnitudes mixed, so that a different order of addition
// would round differently.
float chunk_value(int chunk) {
  return std::ldexp(1.0f + 0.37f * float(chunk % 7), (chunk * 11) % 40 - 20);
}

// Each node's sum computed the way the integrator does: leaves in order, parents from
// children.
float node_value(SampleNode node, int spp) {
  std::vector<SampleNode> leaves;
  const SampleRange samples = node_samples(node, spp);
  for (int c = samples.begin / kSampleChunk; c < sample_chunk_count(samples.end); ++c)
    leaves.push_back({0, c});
  return *sum_sample_node<float>(
      leaves, spp, node, [&](size_t i) { return chunk_value(leaves[i].index); },
      [](float a, float b) { return a + b; });
}

float merged(const std::vector<SampleRange>& ranges, int spp) {
  std::vector<SampleNode> nodes;
  for (const SampleRange& r : ranges)
    for (const SampleNode& n : sample_range_nodes(r, spp)) nodes.push_back(n);
  const std::optional<float> sum = sum_sample_node<float>(
      nodes, spp, sample_tree_root(spp), [&](size_t i) { return node_value(nodes[i], spp); },
      [](float a, float b) { return a + b; });
  EXPECT_TRUE(sum.has_value());
  return sum.value_or(NAN);
}

TEST(SampleTree, RangesCoverTheirSamplesWithTheLargestNodes) {
  EXPECT_EQ(sample_range_nodes({0, 64}, 64), (std::vector<SampleNode>{{2, 0}}));
  EXPECT_EQ(sample_range_nodes({16, 64}, 64), (std::vector<SampleNode>{{0, 1}, {1, 1}}));
  // 3 chunks: the root covers [0, 4) cut at 3; [32, 48) is its right child, cut to chunk 2.
  EXPECT_EQ(sample_range_nodes({0, 40}, 40), (std::vector<SampleNode>{{2, 0}}));
  EXPECT_EQ(sample_range_nodes({32, 40}, 40), (std::vector<SampleNode>{{1, 1}}));
  EXPECT_EQ(node_samples({1, 1}, 40), (SampleRange{32, 40}));
  EXPECT_EQ(sample_range_nodes({0, 4}, 4), (std::vector<SampleNode>{{0, 0}}));
}

TEST(SampleTree, EverySplitAddsUpToTheSameBits) {
  std::mt19937 random(7);
  for (const int spp : {16, 17, 40, 64, 100, 256, 1000}) {
    const float whole = merged({{0, spp}}, spp);
    const int chunks = sample_chunk_count(spp);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<SampleRange> ranges;
      for (int begin = 0; begin < chunks;) {
        const int end = std::min(chunks, begin + 1 + int(random() % 5));
        ranges.push_back({begin * kSampleChunk, std::min(end * kSampleChunk, spp)});
        begin = end;
      }
      std::shuffle(ranges.begin(), ranges.end(), random);
      EXPECT_EQ(merged(ranges, spp), whole) << "spp " << spp << " trial " << trial;
    }
  }
  // The order matters to floating point: a plain left-to-right sum differs here.
  float sequential = 0.0f;
  for (int c = 0; c < sample_chunk_count(1000); ++c) sequential += chunk_value(c);
  EXPECT_NE(sequential, merged({{0, 1000}}, 1000));
}

TEST(SampleTree, AMissingRangeLeavesTheRootUnknown) {
  std::vector<SampleNode> nodes = sample_range_nodes({0, 32}, 64);
  const auto sum = sum_sample_node<float>(
      nodes, 64, sample_tree_root(64), [](size_t) { return 1.0f; },
      [](float a, float b) { return a + b; });
  EXPECT_FALSE(sum.has_value());
}

TEST(SampleTree, RangesMustBeChunkAligned) {
  EXPECT_EQ(sample_range_problem({0, 64}, 64), "");
  EXPECT_EQ(sample_range_problem({48, 50}, 50), "");
  EXPECT_NE(sample_range_problem({0, 10}, 64), "");
  EXPECT_NE(sample_range_problem({8, 16}, 64), "");
  EXPECT_NE(sample_range_problem({0, 80}, 64), "");
  EXPECT_NE(sample_range_problem({32, 32}, 64), "");
}

}  // namespace
}  // namespace mapray
