#include "renderer/parts/part_exr.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTestFile.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>

#include "renderer/core/errors.h"
#include "renderer/core/exr_stream.h"
#include "renderer/core/temporary_file.h"

namespace mapray {

namespace {

// The most samples a part may hold (8 GiB; a 1080p band's sums at 4096 spp are 2.3 GiB): a
// header that claims more is refused before anything is allocated.
constexpr uint64_t kMaxPartSamples = uint64_t(1) << 31;

// Makes a rename into `dir` survive a crash of the node. The part's bytes are synced already;
// a folder that cannot be synced (some file systems refuse) is left as it is.
void sync_folder(const std::string& dir) {
  const int fd = open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  fsync(fd);
  close(fd);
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
    CheckedFileStream stream(temporary.path(), path);
    {
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(interleaved(channels, samples, type, width));
      file.writePixels(height);
    }  // the destructor writes the line offsets: a failure there is the stream's to report
    stream.finish();
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError(path, std::string("cannot write the part: ") + e.what());
  }
  temporary.commit(path);
  sync_folder(std::filesystem::path(path).parent_path().string());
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

void copy_part_with_description(const std::string& path, const std::string& out,
                                const std::string& attribute, const std::string& description) {
  require_scanline_exr(path);
  bool words = false;
  try {
    const Imf::InputFile file(path.c_str());
    const Imf::ChannelList& channels = file.header().channels();
    words = channels.begin() != channels.end() && channels.begin().channel().type == Imf::UINT;
  } catch (const std::exception& e) {
    throw UsageError(path + ": a damaged part (" + e.what() + ")");
  }
  if (words)
    write_part_words(read_part_words(path), out, attribute, description);
  else
    write_part_floats(read_part_floats(path), out, attribute, description);
}

}  // namespace mapray
