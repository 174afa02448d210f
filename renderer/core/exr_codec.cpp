// EXR output through OpenEXR; see exr_codec.h.
#include "renderer/core/exr_codec.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <exception>
#include <optional>
#include <set>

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

}  // namespace

std::string write_exr(const std::string& path, const WriteSpec& spec, const void* pixels) {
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

}  // namespace mapray::image_file
