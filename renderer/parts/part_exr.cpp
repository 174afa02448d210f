#include "renderer/parts/part_exr.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTestFile.h>

#include <exception>

#include "renderer/core/errors.h"
#include "renderer/core/temporary_file.h"

namespace mapray {

namespace {

// The most samples a part may hold (8 GiB; a 1080p band's sums at 4096 spp are 2.3 GiB): a
// header that claims more is refused before anything is allocated.
constexpr uint64_t kMaxPartSamples = uint64_t(1) << 31;

// Slices over interleaved pixels: channel c of pixel (x, y) at samples[(y * width + x) *
// channels + c]. OpenEXR's slices take a writable base even for writing.
template <typename Sample>
Imf::FrameBuffer interleaved(const std::vector<std::string>& channels, const Sample* samples,
                             Imf::PixelType type, int width) {
  Imf::FrameBuffer frame;
  const size_t pixel_bytes = sizeof(Sample) * channels.size();
  for (size_t c = 0; c < channels.size(); ++c) {
    char* base = reinterpret_cast<char*>(const_cast<Sample*>(samples + c));
    frame.insert(channels[c], Imf::Slice(type, base, pixel_bytes, pixel_bytes * size_t(width)));
  }
  return frame;
}

template <typename Sample>
void write_part(int width, int height, const std::vector<std::string>& channels,
                const Sample* samples, Imf::PixelType type, const std::string& path,
                const std::string& attribute, const std::string& description) {
  if (width <= 0 || height <= 0 || channels.empty())
    throw IoError(path, "cannot write an empty part");
  Imf::Header header(width, height);
  header.compression() = Imf::NO_COMPRESSION;  // read once and soon: reading it is a copy
  header.insert(attribute, Imf::StringAttribute(description));
  for (const std::string& channel : channels) header.channels().insert(channel, Imf::Channel(type));
  TemporaryFile temporary(unique_temporary_name(path, "tmp"));
  try {
    Imf::OutputFile file(temporary.path().c_str(), header);
    file.setFrameBuffer(interleaved(channels, samples, type, width));
    file.writePixels(height);
  } catch (const std::exception& e) {
    throw IoError(path, std::string("cannot write the part: ") + e.what());
  }
  temporary.commit(path);
}

// Opens `path` as a flat scanline EXR, or throws UsageError saying why it is not a part.
void require_scanline_exr(const std::string& path) {
  bool tiled = false, deep = false, multipart = false;
  if (!Imf::isOpenExrFile(path.c_str(), tiled, deep, multipart))
    throw UsageError(path + ": not a mapray part (not a readable OpenEXR file)");
  if (tiled || deep || multipart)
    throw UsageError(path + ": not a mapray part (a tiled, deep or multi-part EXR)");
}

template <typename Sample>
void read_part(const std::string& path, Imf::PixelType type, int& width, int& height,
               std::vector<std::string>& channels, std::vector<Sample>& samples) {
  require_scanline_exr(path);
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    width = window.max.x - window.min.x + 1;
    height = window.max.y - window.min.y + 1;
    channels.clear();
    for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c) {
      if (c.channel().type != type || c.channel().xSampling != 1 || c.channel().ySampling != 1)
        throw UsageError(path + ": its pixels are not a part's (channel " + c.name() +
                         " has another sample type or sampling)");
      channels.push_back(c.name());
    }
    const uint64_t count = uint64_t(width) * uint64_t(height) * channels.size();
    if (window.min.x != 0 || window.min.y != 0 || count == 0)
      throw UsageError(path + ": its pixels are not a part's (its data window)");
    if (count > kMaxPartSamples)
      throw UsageError(path + ": " + std::to_string(count) +
                       " samples, more than a part may hold (" + std::to_string(kMaxPartSamples) +
                       "): split the film into more tiles");
    samples.assign(count, Sample{});
    file.setFrameBuffer(interleaved(channels, samples.data(), type, width));
    file.readPixels(window.min.y, window.max.y);
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    throw UsageError(path + ": a damaged part (" + e.what() + ")");
  }
}

}  // namespace

void write_part_floats(const Image& film, const std::string& path, const std::string& attribute,
                       const std::string& description) {
  write_part(film.width(), film.height(), film.channel_names(), film.data().data(), Imf::FLOAT,
             path, attribute, description);
}

void write_part_words(const WordImage& image, const std::string& path, const std::string& attribute,
                      const std::string& description) {
  if (image.words.size() != size_t(image.width) * size_t(image.height) * image.channel_names.size())
    throw IoError(path, "cannot write a part whose words do not fill its pixels");
  write_part(image.width, image.height, image.channel_names, image.words.data(), Imf::UINT, path,
             attribute, description);
}

std::string read_part_attribute(const std::string& path, const std::string& attribute) {
  require_scanline_exr(path);
  try {
    Imf::InputFile file(path.c_str());
    const auto* text = file.header().findTypedAttribute<Imf::StringAttribute>(attribute);
    return text ? text->value() : "";
  } catch (const std::exception& e) {
    throw UsageError(path + ": a damaged part (" + e.what() + ")");
  }
}

Image read_part_floats(const std::string& path) {
  int width = 0, height = 0;
  std::vector<std::string> channels;
  std::vector<float> samples;
  read_part(path, Imf::FLOAT, width, height, channels, samples);
  Image film(width, height, channels);
  film.data() = std::move(samples);
  return film;
}

WordImage read_part_words(const std::string& path) {
  WordImage image;
  read_part(path, Imf::UINT, image.width, image.height, image.channel_names, image.words);
  return image;
}

}  // namespace mapray
