#include "renderer/parts/part_file.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "renderer/core/digest.h"
#include "renderer/core/errors.h"
#include "renderer/integrator/integrator.h"
#include "renderer/parts/part_exr.h"
#include "renderer/parts/whole_number.h"

namespace mapray {

namespace {

using nlohmann::json;

constexpr int kPartFormat = 2;  // 2: with the pixels' digest

json header_json(const PartHeader& h) {
  json nodes = json::array();
  for (const SampleNode& n : h.nodes) nodes.push_back({n.level, n.index});
  json j = {{"format", kPartFormat},
            {"version", h.version},
            {"build", h.build},
            {"job", h.job},
            {"kind", h.kind},
            {"scene", h.scene},
            {"unit", h.unit},
            {"width", h.width},
            {"height", h.height},
            {"spp", h.spp},
            {"tile", h.render_unit.tile},
            {"tiles", h.render_unit.tiles},
            {"rows", {h.rows.y0, h.rows.y1}},
            {"nodes", nodes},
            {"light_samples", h.finish.light_samples},
            {"mirror_channel", h.finish.mirror_channel},
            {"channels", h.channels},
            {"extra", h.extra},
            {"pixels", h.pixels}};
  if (h.render_unit.samples)
    j["samples"] = {h.render_unit.samples->begin, h.render_unit.samples->end};
  return j;
}

PartHeader parse_header(const std::string& text) {
  const json j = json::parse(text);
  if (whole_number(j.at("format"), "format") != kPartFormat)
    throw std::runtime_error("unknown part format");
  const auto number = [&](const char* key) { return whole_number(j.at(key), key); };
  const auto pair = [&](const json& value, const std::string& what) {
    const std::vector<int> two = whole_numbers(value, what);
    if (two.size() != 2) throw std::runtime_error(what + " is not two numbers");
    return std::pair(two[0], two[1]);
  };
  PartHeader h;
  h.version = j.at("version");
  h.build = j.at("build");
  h.job = j.at("job");
  h.kind = j.at("kind");
  h.scene = j.at("scene");
  h.unit = j.at("unit");
  h.width = number("width");
  h.height = number("height");
  h.spp = number("spp");
  h.render_unit.tile = number("tile");
  h.render_unit.tiles = number("tiles");
  const auto [y0, y1] = pair(j.at("rows"), "rows");
  h.rows = {y0, y1};
  if (j.contains("samples")) {
    const auto [begin, end] = pair(j["samples"], "samples");
    h.render_unit.samples = SampleRange{begin, end};
  }
  for (const json& n : j.at("nodes")) {
    const auto [level, index] = pair(n, "a node");
    h.nodes.push_back({level, index});
  }
  h.finish.spp = h.spp;
  h.finish.light_samples = whole_numbers(j.at("light_samples"), "light_samples");
  h.finish.mirror_channel = j.at("mirror_channel");
  h.channels = j.at("channels").get<std::vector<std::string>>();
  h.extra = j.at("extra");
  h.pixels = j.at("pixels");
  return h;
}

// The digest of `count` values' bytes.
template <typename T>
std::string pixels_digest(const std::vector<T>& values) {
  return Digest()
      .add(std::string_view(reinterpret_cast<const char*>(values.data()),
                            values.size() * sizeof(T)))
      .hex();
}

// Refuses a part whose pixels are not the ones its writer digested.
template <typename T>
void check_pixels(const PartHeader& header, const std::vector<T>& values, const std::string& path) {
  if (pixels_digest(values) != header.pixels) {
    throw UsageError(path + ": a damaged part: its pixels are not the ones it was written with "
                            "(their digest differs from its description's)");
  }
}

// What is inconsistent in a part's description (it may have been edited or damaged), or "".
std::string header_problem(const PartHeader& h) {
  if (h.width < 1 || h.width > kMaxResolution || h.height < 1 || h.height > kMaxResolution)
    return "its film size is out of range";
  if (h.spp < 1 || h.spp > kMaxSpp) return "its spp is out of range";
  for (const int samples : h.finish.light_samples)
    if (samples < 1 || samples > kMaxLightSamples * kMaxLightSamples)
      return "a light's sample count is out of range";
  if (h.channels.size() !=
      size_t(film_channel_count(h.finish.light_samples.size(), h.finish.mirror_channel)))
    return "its channels do not match its lights";
  try {
    check_render_unit(h.render_unit, h.height, h.spp);
  } catch (const UsageError& e) {
    return std::string("its unit does not fit its film (") + e.what() + ")";
  }
  if (h.render_unit.tile < 0 || h.render_unit.tile >= h.render_unit.tiles)
    return "its tile is out of range";
  const RowBand rows = band_rows(h.render_unit.tile, h.render_unit.tiles, h.height);
  if (h.rows.y0 != rows.y0 || h.rows.y1 != rows.y1) return "its rows are not its tile's";
  const std::vector<SampleNode> nodes = h.render_unit.samples
                                            ? sample_range_nodes(*h.render_unit.samples, h.spp)
                                            : std::vector<SampleNode>{};
  if (h.nodes != nodes) return "its sums' nodes are not its sample range's";
  return "";
}

// Why b cannot merge with a, or "".
std::string mismatch(const PartHeader& a, const PartHeader& b) {
  if (a.version != b.version)
    return "mapray versions differ (" + a.version + ", " + b.version + ")";
  if (a.build != b.build) return "they come from different builds of mapray";
  if (a.kind != b.kind) return "one is a " + a.kind + " part, the other a " + b.kind + " part";
  if (a.job != b.job)
    return "their scene descriptions or settings differ (scenes " + a.scene + ", " + b.scene + ")";
  if (a.width != b.width || a.height != b.height || a.spp != b.spp || a.channels != b.channels ||
      a.finish.light_samples != b.finish.light_samples ||
      a.finish.mirror_channel != b.finish.mirror_channel)
    return "their films differ (size, spp or channels)";
  return "";
}

// The band's film from its sample-range parts: each pixel's root sum, finished.
void merge_band_samples(const std::vector<const PartHeader*>& parts,
                        const std::vector<std::string>& paths, Image& film) {
  const PartHeader& first = *parts[0];
  const size_t channels = first.channels.size();
  std::vector<WordImage> words;
  std::vector<SampleNode> nodes;
  std::vector<std::pair<size_t, size_t>> where;  // per node: part, node within part
  for (size_t p = 0; p < parts.size(); ++p) {
    words.push_back(read_part_words(paths[p]));
    const size_t expected = parts[p]->nodes.size() * pixel_sums_words(channels);
    if (words.back().channel_names.size() != expected || words.back().width != first.width ||
        words.back().height != first.rows.y1 - first.rows.y0)
      throw UsageError(paths[p] + ": its pixels do not match its description");
    check_pixels(*parts[p], words.back().words, paths[p]);
    for (size_t n = 0; n < parts[p]->nodes.size(); ++n) {
      nodes.push_back(parts[p]->nodes[n]);
      where.emplace_back(p, n);
    }
  }
  const size_t per_node = pixel_sums_words(channels);
  for (int y = first.rows.y0; y < first.rows.y1; ++y) {
    for (int x = 0; x < first.width; ++x) {
      const auto value = [&](size_t i) {
        const auto [p, n] = where[i];
        const size_t pixel = size_t(y - first.rows.y0) * first.width + x;
        const size_t stride = parts[p]->nodes.size() * per_node;
        return decode_pixel_sums(words[p].words.data() + pixel * stride + n * per_node, channels);
      };
      const std::optional<PixelSums> root = sum_sample_node<PixelSums>(
          nodes, first.spp, sample_tree_root(first.spp), value, add_pixel_sums);
      if (!root) throw UsageError(paths[0] + ": its band's sample ranges leave samples out");
      float* out = film.pixel(x, y);
      std::copy(root->channels.begin(), root->channels.end(), out + kDepth);
      finish_pixel(first.finish, root->radiance, root->tally, out);
    }
  }
}

std::string range_text(SampleRange r) {
  return std::to_string(r.begin) + ":" + std::to_string(r.end);
}

// The sample ranges a band's parts leave out of [0, spp), as "samples A:B" names; throws for
// overlapping ranges.
std::vector<std::string> missing_samples(std::vector<const PartHeader*> parts, int spp) {
  std::sort(parts.begin(), parts.end(), [](const PartHeader* a, const PartHeader* b) {
    return a->render_unit.samples->begin < b->render_unit.samples->begin;
  });
  std::vector<std::string> missing;
  int covered = 0;
  for (const PartHeader* part : parts) {
    const SampleRange r = *part->render_unit.samples;
    if (r.begin < covered)
      throw UsageError("parts overlap: " + part->unit + " and samples before " +
                       std::to_string(covered) + " of the same band");
    if (r.begin > covered) missing.push_back("samples " + range_text({covered, r.begin}));
    covered = r.end;
  }
  if (covered < spp) missing.push_back("samples " + range_text({covered, spp}));
  return missing;
}

}  // namespace

std::string job_digest(const std::string& kind, const SceneDesc& scene,
                       const std::string& settings) {
  return Digest()
      .add(kMaprayVersion)
      .add(build_digest())
      .add(kind)
      .add(scene.description_digest)
      .add(settings)
      .hex();
}

PartHeader render_part_header(const std::string& kind, const SceneDesc& scene,
                              const std::string& settings, const RenderResult& result,
                              const RenderUnit& unit) {
  PartHeader h;
  h.version = kMaprayVersion;
  h.build = build_digest();
  h.job = job_digest(kind, scene, settings);
  h.kind = kind;
  h.scene = scene.path;
  h.unit = unit_name(unit);
  h.width = scene.render.width;
  h.height = scene.render.height;
  h.spp = scene.render.spp;
  h.render_unit = unit;
  h.rows = result.rows;
  h.nodes = result.sum_nodes;
  h.finish = result.finish;
  h.channels = result.film.channel_names();
  return h;
}

void write_part(const PartHeader& header, const RenderResult& result, const std::string& path) {
  PartHeader digested = header;
  digested.pixels = header.nodes.empty() ? pixels_digest(result.film.data())
                                         : pixels_digest(result.sum_words);
  const std::string description = header_json(digested).dump();
  if (header.nodes.empty()) {
    write_part_floats(result.film, path, kPartAttribute, description);
    return;
  }
  const size_t per_node = pixel_sums_words(header.channels.size());
  const size_t nodes = header.nodes.size();
  WordImage image;
  image.width = result.film.width();
  image.height = result.film.height();
  for (size_t w = 0; w < nodes * per_node; ++w) {
    char name[32];
    std::snprintf(name, sizeof(name), "w%05zu", w);  // sorted as numbered: EXR sorts by name
    image.channel_names.push_back(name);
  }
  image.words = result.sum_words;
  write_part_words(image, path, kPartAttribute, description);
}

PartHeader read_part_header(const std::string& path) {
  const std::string description = read_part_attribute(path, kPartAttribute);
  if (description.empty())
    throw UsageError(path + ": not a mapray part (no " + std::string(kPartAttribute) +
                     " attribute)");
  try {
    return parse_header(description);
  } catch (const std::exception& e) {
    throw UsageError(path + ": its part description cannot be read (" + e.what() + ")");
  }
}

std::vector<PartHeader> read_job_parts(const std::vector<std::string>& paths,
                                       const std::string& kind) {
  if (paths.empty()) throw UsageError("no parts to merge");
  std::vector<PartHeader> headers;
  for (const std::string& path : paths) {
    headers.push_back(read_part_header(path));
    if (const std::string problem = header_problem(headers.back()); !problem.empty())
      throw UsageError(path + ": a damaged part: " + problem);
    if (headers.back().kind != kind)
      throw UsageError(path + ": a " + headers.back().kind + " part, not a " + kind + " part");
    const std::string why = mismatch(headers.front(), headers.back());
    if (!why.empty())
      throw UsageError(paths.front() + " and " + path + " are parts of different jobs: " + why);
  }
  return headers;
}

Image read_part_film(const PartHeader& header, const std::string& path) {
  const Image film = read_part_floats(path);
  const int rows = header.rows.y1 - header.rows.y0;
  std::vector<std::string> stored = film.channel_names(), expected = header.channels;
  std::sort(stored.begin(), stored.end());
  std::sort(expected.begin(), expected.end());
  if (film.width() != header.width || film.height() != rows || stored != expected)
    throw UsageError(path + ": its pixels do not match its description");
  Image selected = film.select(header.channels);
  check_pixels(header, selected.data(), path);
  return selected;
}

std::vector<std::string> part_files_in(const std::string& dir) {
  // What a killed writer may leave behind (temporary_file.h names them NAME.PID-N.TAG.exr).
  static const std::regex temporary(R"(.*\.[0-9]+-[0-9]+\.(tmp|part)\.exr)");
  std::vector<std::string> paths;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && entry.path().extension() == ".exr" &&
        !std::regex_match(name, temporary))
      paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

MergedFilm merge_film_parts(const std::vector<std::string>& paths, const std::string& kind) {
  std::vector<PartHeader> headers = read_job_parts(paths, kind);
  const PartHeader& first = headers.front();
  std::map<int, std::vector<size_t>> bands;  // tile -> parts
  for (size_t p = 0; p < headers.size(); ++p) {
    if (headers[p].render_unit.tiles != first.render_unit.tiles)
      throw UsageError(paths[p] + " splits the film into " +
                       std::to_string(headers[p].render_unit.tiles) + " tiles, " + paths[0] +
                       " into " + std::to_string(first.render_unit.tiles));
    bands[headers[p].render_unit.tile].push_back(p);
  }
  std::vector<std::string> missing;
  std::vector<int> empty_tiles;
  const int tiles = first.render_unit.tiles;
  const auto tile_text = [&](int tile) {
    return tiles > 1 ? "tile " + std::to_string(tile) + "/" + std::to_string(tiles) + " " : "";
  };
  for (int tile = 0; tile < tiles; ++tile) {
    const auto found = bands.find(tile);
    if (found == bands.end()) {
      missing.push_back(tiles > 1 ? tile_text(tile) + "(every sample)" : "every sample");
      empty_tiles.push_back(tile);
      continue;
    }
    std::vector<const PartHeader*> parts;
    for (const size_t p : found->second) parts.push_back(&headers[p]);
    const bool whole = std::any_of(parts.begin(), parts.end(),
                                   [](const PartHeader* h) { return !h->render_unit.samples; });
    if (whole && parts.size() > 1)
      throw UsageError("more than one part for " + parts[0]->unit + " (" + paths[found->second[0]] +
                       ", " + paths[found->second[1]] + ")");
    if (whole) continue;
    for (const std::string& range : missing_samples(parts, first.spp))
      missing.push_back(tile_text(tile) + range);
  }
  if (!missing.empty()) {
    std::string list;
    for (const std::string& unit : missing) list += (list.empty() ? "" : ", ") + unit;
    throw MissingUnits("cannot merge: " + std::to_string(missing.size()) +
                           " units are missing (" + list + "); nothing was written",
                       std::move(empty_tiles));
  }
  Image film(first.width, first.height, first.channels);
  for (const auto& [tile, indices] : bands) {
    std::vector<const PartHeader*> parts;
    std::vector<std::string> part_paths;
    for (const size_t p : indices) {
      parts.push_back(&headers[p]);
      part_paths.push_back(paths[p]);
    }
    const RowBand rows = parts[0]->rows;
    if (parts[0]->render_unit.samples) {
      merge_band_samples(parts, part_paths, film);
      continue;
    }
    const Image band = read_part_film(*parts[0], part_paths[0]);
    std::copy(band.data().begin(), band.data().end(), film.pixel(0, rows.y0));
  }
  return {std::move(film), std::move(headers)};
}

}  // namespace mapray
