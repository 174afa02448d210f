// How a pixel's samples are summed, so that a render split into sample ranges merges to the
// same bits as one render of them all.
//
// Floating-point addition is not associative, so the order is fixed by the samples' indices
// alone. Samples are cut into chunks of kSampleChunk consecutive indices; a chunk is summed in
// sample order, starting from zero. Chunks are the leaves of a fixed binary tree: node (level
// m, index k) covers chunks [k 2^m, (k+1) 2^m), cut at the last chunk, and its sum is its left
// child's plus its right child's (or the left's alone when the right covers nothing). The
// pixel's sum is the root's. A range of samples whose ends are chunk boundaries (or the spp)
// covers whole nodes: its part stores their sums, and a merge adds them up the same tree.
// With spp <= kSampleChunk there is one chunk, summed in sample order as before.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mapray {

inline constexpr int kSampleChunk = 16;

// Sample indices [begin, end).
struct SampleRange {
  int begin = 0, end = 0;
  bool operator==(const SampleRange&) const = default;
};

struct SampleNode {
  int level = 0, index = 0;
  bool operator==(const SampleNode&) const = default;
};

inline int sample_chunk_count(int spp) {
  return (spp + kSampleChunk - 1) / kSampleChunk;
}

// The levels of the tree over `chunks` leaves: its root is at levels - 1.
int sample_tree_levels(int chunks);

// The largest nodes that tile range, left to right (a chunk-aligned range of [0, spp)).
std::vector<SampleNode> sample_range_nodes(SampleRange range, int spp);

// The samples a node covers.
SampleRange node_samples(SampleNode node, int spp);

// Whether range can be a part: inside [0, spp), not empty, its ends on chunk boundaries or at
// spp. Returns "" or what is wrong.
std::string sample_range_problem(SampleRange range, int spp);

// The sum of `target` from stored node sums: value(i) is the i-th of `nodes`, add(a, b)
// returns a + b. Returns nothing when some chunk under target is covered by no stored node.
// The stored nodes must not overlap (each a node of the tree, as sample_range_nodes gives).
template <typename Value, typename ValueOf, typename Add>
std::optional<Value> sum_sample_node(const std::vector<SampleNode>& nodes, int spp,
                                     SampleNode target, ValueOf&& value, Add&& add) {
  const int chunks = sample_chunk_count(spp);
  auto sum = [&](auto&& self, int level, int index) -> std::optional<Value> {
    for (size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i].level == level && nodes[i].index == index) return value(i);
    if (level == 0) return std::nullopt;
    std::optional<Value> left = self(self, level - 1, 2 * index);
    if (!left) return std::nullopt;
    if (((2 * index + 1) << (level - 1)) >= chunks) return left;  // the right child is empty
    std::optional<Value> right = self(self, level - 1, 2 * index + 1);
    if (!right) return std::nullopt;
    return add(*left, *right);
  };
  return sum(sum, target.level, target.index);
}

inline SampleNode sample_tree_root(int spp) {
  return {sample_tree_levels(sample_chunk_count(spp)) - 1, 0};
}

}  // namespace mapray
