#include "tests/fuzz/asset_mutator.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "tests/fuzz/base64.h"
#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/fuzz_random.h"
#include "tests/fuzz/gltf_edits.h"

namespace mapray::fuzz {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kAssetExtensions = {".vdb", ".exr", ".png", ".gltf", ".glb"};

// 32-bit fields (counts, sizes, offsets, lengths) that claim too much, too little or nothing.
const std::vector<uint32_t> kEdgeWords = {0u,          1u,          0x7fffffffu, 0x80000000u,
                                          0xffffffffu, 0x00010000u, 0x40000000u, 0xfffffffeu};
// JSON numbers a glTF's counts, strides, offsets, component types and bounds may take.
const std::vector<std::string> kEdgeNumbers = {
    "-1", "0", "1", "3", "4294967295", "2147483648", "1e30", "-1e30", "1e400", "0.5", "5126",
    "5120", "65535", "4", "268435456"};
// Floats written over an embedded buffer (positions, normals, uv, tangents).
const float kEdgeFloats[] = {std::numeric_limits<float>::quiet_NaN(),
                             std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity(), 0.0f, 3.0e38f, 1e-45f};

}  // namespace

std::string mutate_bytes(std::string bytes, Random& random, std::string& label) {
  if (bytes.empty()) return bytes;
  switch (random.below(5)) {
    case 0: {
      const size_t length = random.below(bytes.size());
      label += " cut to " + std::to_string(length) + " bytes";
      bytes.resize(length);
      break;
    }
    case 1: {
      const int flips = 1 + int(random.below(8));
      label += " " + std::to_string(flips) + " bits flipped";
      for (int f = 0; f < flips; ++f) bytes[random.below(bytes.size())] ^= char(1u << random.below(8));
      break;
    }
    case 2: {
      const size_t at = random.below(bytes.size());
      const size_t length = std::min<size_t>(1 + random.below(16), bytes.size() - at);
      const char fill = random.below(3) == 0 ? '\0' : random.below(2) ? '\xff' : char(random.next());
      label += " " + std::to_string(length) + " bytes overwritten at " + std::to_string(at);
      std::fill_n(bytes.begin() + long(at), length, fill);
      break;
    }
    case 3: {
      const size_t from = random.below(bytes.size());
      const size_t length = std::min<size_t>(1 + random.below(256), bytes.size() - from);
      const size_t to = random.below(bytes.size());
      label += " " + std::to_string(length) + " bytes spliced in at " + std::to_string(to);
      bytes.insert(to, bytes.substr(from, length));
      break;
    }
    default: {  // an edge value in a 32-bit field (near the start, where headers are)
      const size_t span = std::min<size_t>(bytes.size(), 4096);
      if (span < 4) break;
      const size_t at = random.below(span - 3) & ~size_t(3);
      const uint32_t word = random.pick(kEdgeWords);
      label += " word at " + std::to_string(at) + " set to " + std::to_string(word);
      std::memcpy(&bytes[at], &word, sizeof word);
      break;
    }
  }
  return bytes;
}

namespace {

// The spans of the JSON numbers in `text`.
std::vector<std::pair<size_t, size_t>> json_numbers(const std::string& text) {
  std::vector<std::pair<size_t, size_t>> spans;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"' && (i == 0 || text[i - 1] != '\\')) in_string = !in_string;
    if (in_string || !(std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '-'))
      continue;
    size_t end = i;
    while (end < text.size() && std::strchr("0123456789+-.eE", text[end])) ++end;
    spans.emplace_back(i, end);
    i = end;
  }
  return spans;
}

// A glTF's own mutations: a JSON number set to an edge value, or floats of an embedded buffer.
std::string mutate_gltf(std::string text, Random& random, std::string& label) {
  if (random.below(2) == 0) {
    const auto spans = json_numbers(text);
    if (spans.empty()) return text;
    const auto [begin, end] = random.pick(spans);
    const std::string value = random.pick(kEdgeNumbers);
    label += " number '" + text.substr(begin, end - begin) + "' at " + std::to_string(begin) +
             " set to " + value;
    text.replace(begin, end - begin, value);
    return text;
  }
  const std::string marker = "base64,";
  std::vector<size_t> buffers;
  for (size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1))
    buffers.push_back(at + marker.size());
  if (buffers.empty()) return text;
  const size_t begin = random.pick(buffers);
  const size_t end = text.find('"', begin);
  std::string data = base64_decode(text.substr(begin, end - begin));
  if (data.size() < 4) return text;
  const int floats = 1 + int(random.below(6));
  for (int f = 0; f < floats; ++f) {
    const float value = kEdgeFloats[random.below(std::size(kEdgeFloats))];
    std::memcpy(&data[random.below(data.size() / 4) * 4], &value, sizeof value);
  }
  label += " " + std::to_string(floats) + " floats of the buffer at " + std::to_string(begin) +
           " set to edge values";
  text.replace(begin, end - begin, base64_encode(data));
  return text;
}

// Every quoted string of `text` that ends in `file_name` (a path to the asset), replaced by
// `replacement`.
std::string repoint(std::string text, const std::string& file_name,
                    const std::string& replacement) {
  for (size_t at = text.find(file_name + "\""); at != std::string::npos;
       at = text.find(file_name + "\"", at + 1)) {
    const size_t open = text.rfind('"', at);
    if (open == std::string::npos) break;
    const std::string path = text.substr(open + 1, at + file_name.size() - open - 1);
    if (path.find('\n') != std::string::npos) continue;
    text.replace(open + 1, path.size(), replacement);
    at = open + replacement.size();
  }
  return text;
}

}  // namespace

AssetMutator::AssetMutator(const std::string& corpus, const std::vector<SeedScene>& seeds,
                           std::string folder)
    : seeds_(seeds), folder_(fs::absolute(folder).string()) {
  fs::create_directories(folder_);
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(corpus)) {
    const std::string extension = entry.path().extension().string();
    if (entry.is_regular_file() &&
        std::find(kAssetExtensions.begin(), kAssetExtensions.end(), extension) !=
            kAssetExtensions.end())
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    bool used = false;
    for (size_t s = 0; s < seeds_.size(); ++s) {
      if (seeds_[s].text.find("/" + name + "\"") == std::string::npos &&
          seeds_[s].text.find("\"" + name + "\"") == std::string::npos)
        continue;
      uses_.push_back({s, assets_.size()});
      used = true;
    }
    if (used) assets_.push_back({name, file.extension().string(), read_bytes(file)});
  }
}

std::optional<AssetMutant> AssetMutator::mutate(uint64_t seed, uint64_t index) const {
  if (uses_.empty()) return std::nullopt;
  Random random(seed ^ 0xa55e7, index);
  const Use& use = random.pick(uses_);
  const Asset& asset = assets_[use.asset];
  AssetMutant mutant;
  mutant.asset_label = asset.file_name + ":";
  std::string bytes = asset.bytes;
  const int mutations = 1 + int(random.below(3));
  if (asset.extension == ".gltf" && random.below(3) == 0) {  // one structured edit, alone
    bytes = edit_gltf(bytes, random, mutant.asset_label);
  } else {
    for (int m = 0; m < mutations; ++m) {
      bytes = asset.extension == ".gltf" && random.below(3) != 0
                  ? mutate_gltf(std::move(bytes), random, mutant.asset_label)
                  : mutate_bytes(std::move(bytes), random, mutant.asset_label);
    }
  }
  mutant.asset_path =
      (fs::path(folder_) / ("input-" + std::to_string(index) + asset.extension)).string();
  write_bytes(mutant.asset_path, bytes);
  mutant.scene.seed_index = use.seed;
  mutant.scene.text = repoint(seeds_[use.seed].text, asset.file_name, mutant.asset_path);
  return mutant;
}

}  // namespace mapray::fuzz
