#include "renderer/integrator/sample_tree.h"

#include <algorithm>

namespace mapray {

int sample_tree_levels(int chunks) {
  int levels = 1;
  while ((1 << (levels - 1)) < chunks) ++levels;
  return levels;
}

std::vector<SampleNode> sample_range_nodes(SampleRange range, int spp) {
  const int chunks = sample_chunk_count(spp);
  const int first = range.begin / kSampleChunk;
  const int last = range.end >= spp ? chunks : range.end / kSampleChunk;
  const int top = sample_tree_levels(chunks) - 1;
  std::vector<SampleNode> nodes;
  for (int chunk = first; chunk < last;) {
    // The highest node starting at `chunk` whose chunks, cut at the last, all lie in range.
    int level = 0;
    while (level < top && chunk % (2 << level) == 0 &&
           std::min(chunk + (2 << level), chunks) <= last)
      ++level;
    nodes.push_back({level, chunk >> level});
    chunk = std::min(chunk + (1 << level), chunks);
  }
  return nodes;
}

SampleRange node_samples(SampleNode node, int spp) {
  const int begin = (node.index << node.level) * kSampleChunk;
  return {std::min(begin, spp), std::min(begin + (kSampleChunk << node.level), spp)};
}

std::string sample_range_problem(SampleRange range, int spp) {
  if (range.begin < 0 || range.end > spp || range.begin >= range.end)
    return "the range must lie in 0:" + std::to_string(spp) + " (the scene's spp) and not be empty";
  if (range.begin % kSampleChunk != 0 || (range.end % kSampleChunk != 0 && range.end != spp))
    return "each end must be a multiple of " + std::to_string(kSampleChunk) +
           " (a pixel sums its samples in chunks of that many) or the spp";
  return "";
}

}  // namespace mapray
