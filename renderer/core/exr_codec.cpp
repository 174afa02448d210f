// EXR through OpenEXR; see exr_codec.h.
#include "renderer/core/exr_codec.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfTestFile.h>
#include <OpenEXR/ImfTileDescription.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "renderer/core/errors.h"
#include "renderer/core/exr_stream.h"

namespace mapray::image_file {

namespace {

std::optional<Imf::Compression> compression_named(const std::string& name) {
  if (name == "none") return Imf::NO_COMPRESSION;
  if (name == "rle") return Imf::RLE_COMPRESSION;
  if (name == "zips") return Imf::ZIPS_COMPRESSION;
  if (name == "zip" || name.empty()) return Imf::ZIP_COMPRESSION;  // OpenImageIO's default
  if (name == "piz") return Imf::PIZ_COMPRESSION;
  return std::nullopt;
}

std::string write(const std::string& path, const WriteSpec& spec, const void* pixels) {
  if (spec.uint8) return "the EXR writer takes float samples";
  if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0) return "an empty image";
  const std::vector<std::string>& names = spec.channel_names;
  if (names.size() != size_t(spec.channels) ||
      std::set<std::string>(names.begin(), names.end()).size() != names.size())
    return "the EXR writer needs a name for each channel, each name once";
  const std::optional<Imf::Compression> compression = compression_named(spec.compression);
  if (!compression) return "unknown EXR compression '" + spec.compression + "'";
  try {
    Imf::Header header(spec.width, spec.height);
    header.compression() = *compression;
    if (!spec.date_time.empty()) Imf::addCapDate(header, spec.date_time);
    for (const std::string& name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    // No sync: an image is no cluster's part, and OpenImageIO did not sync either.
    CheckedFileStream stream(path, path, "image");
    {
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(interleaved(names, static_cast<const float*>(pixels), Imf::FLOAT,
                                      spec.width));
      file.writePixels(spec.height);
    }  // the destructor writes the line offsets: a failure there is the stream's to report
    stream.finish(false);
  } catch (const IoError& e) {
    return e.message();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// A channel name as OpenImageIO sorts it: its layer (up to and with the last dot), its suffix,
// and the suffix's rank among the reserved names.
struct ChannelKey {
  std::string name, layer, suffix;
  int rank = 10000;
};

int reserved_rank(std::string_view suffix, bool xyz) {
  static constexpr std::string_view kColour[] = {
      "R",  "Red", "G",  "Green", "B",  "Blue", "Y", "real",  "imag",  "A",
      "Alpha", "AR", "RA", "AG", "GA", "AB", "BA", "Z", "Depth", "Zback"};
  // A layer with X and Y or Z is a position or a normal: X, Y, Z come in that order.
  static constexpr std::string_view kXyz[] = {
      "R",  "Red", "G",  "Green", "B",  "Blue", "X", "Y",  "Z",  "real",  "imag",
      "A", "Alpha", "AR", "RA", "AG", "GA", "AB", "BA", "Depth", "Zback"};
  const auto rank_in = [&](const auto& names) {
    for (size_t i = 0; i < std::size(names); ++i)
      if (iequals(suffix, names[i])) return int(i);
    return 10000;
  };
  return xyz ? rank_in(kXyz) : rank_in(kColour);
}

// OpenImageIO's order of the channels (exrinput.cpp): by layer, then by reserved rank within
// the layer, then by suffix.
std::vector<std::string> module_channel_order(const Imf::ChannelList& list) {
  std::vector<ChannelKey> keys;
  for (auto c = list.begin(); c != list.end(); ++c) {
    ChannelKey key;
    key.name = c.name();
    const size_t dot = key.name.find_last_of('.');
    key.layer = dot == std::string::npos ? "" : key.name.substr(0, dot + 1);
    key.suffix = dot == std::string::npos ? key.name : key.name.substr(dot + 1);
    keys.push_back(std::move(key));
  }
  const auto layer_has = [&](std::string_view layer, std::string_view suffix) {
    return std::any_of(keys.begin(), keys.end(), [&](const ChannelKey& k) {
      return k.layer == layer && iequals(k.suffix, suffix);
    });
  };
  for (ChannelKey& key : keys) {
    const bool xyz = layer_has(key.layer, "X") &&
                     (layer_has(key.layer, "Y") || layer_has(key.layer, "Z"));
    key.rank = reserved_rank(key.suffix, xyz);
  }
  std::sort(keys.begin(), keys.end(), [](const ChannelKey& a, const ChannelKey& b) {
    if (a.layer != b.layer) return a.layer < b.layer;
    if (a.rank != b.rank) return a.rank < b.rank;
    return a.suffix < b.suffix;
  });
  std::vector<std::string> names;
  for (const ChannelKey& key : keys) names.push_back(key.name);
  return names;
}

std::string read_spec(const std::string& path, Spec& spec) {
  try {
    const Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    spec = Spec{};
    spec.width = window.max.x - window.min.x + 1;
    spec.height = window.max.y - window.min.y + 1;
    spec.channel_names = module_channel_order(file.header().channels());
    spec.channels = int(spec.channel_names.size());
    spec.float_samples = true;  // half or float: exr_codec_reads took no other
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string read_pixels(const std::string& path, const Spec& spec, float* pixels) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    if (window.max.x - window.min.x + 1 != spec.width ||
        window.max.y - window.min.y + 1 != spec.height ||
        module_channel_order(file.header().channels()) != spec.channel_names)
      return "the file changed while it was read";
    // Pixel (0, 0) of `pixels` is the data window's first: Slice::Make offsets the base.
    Imf::FrameBuffer frame;
    const size_t pixel_bytes = sizeof(float) * spec.channel_names.size();
    for (size_t c = 0; c < spec.channel_names.size(); ++c)
      frame.insert(spec.channel_names[c],
                   Imf::Slice::Make(Imf::FLOAT, pixels + c, window, pixel_bytes,
                                    pixel_bytes * size_t(spec.width)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    return std::string("cannot read pixels: ") + e.what();
  }
  return "";
}

const Functions kFunctions = {kAbiVersion, sizeof(Spec), sizeof(WriteSpec),
                              &write,      &read_spec,   &read_pixels};

}  // namespace

const Functions& exr_codec() { return kFunctions; }

bool exr_codec_reads(const std::string& path) {
  bool tiled = false, deep = false, multipart = false;
  if (!Imf::isOpenExrFile(path.c_str(), tiled, deep, multipart) || deep || multipart)
    return false;
  try {
    const Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    if (tiled && header.tileDescription().mode != Imf::ONE_LEVEL) return false;
    const Imf::ChannelList& channels = header.channels();
    if (channels.begin() == channels.end()) return false;
    for (auto c = channels.begin(); c != channels.end(); ++c) {
      const Imf::Channel& channel = c.channel();
      if ((channel.type != Imf::HALF && channel.type != Imf::FLOAT) || channel.xSampling != 1 ||
          channel.ySampling != 1)
        return false;
    }
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

}  // namespace mapray::image_file
