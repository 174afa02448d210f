// The image-file module (image_file_module.h): the only code that links OpenImageIO. Built as
// libmapray_image_io.so and opened by mapray on its first read of an image that is neither a
// PNG nor a plain EXR (png_codec.h, exr_codec.h).
#include <OpenImageIO/imageio.h>

#include "renderer/core/image_file_module.h"

namespace mapray::image_file {

namespace {

std::string message_or(const std::string& message, const char* fallback) {
  return message.empty() ? fallback : message;
}

std::string write(const std::string& path, const WriteSpec& spec, const void* pixels) {
  const OIIO::TypeDesc format = spec.uint8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec oiio_spec(spec.width, spec.height, spec.channels, format);
  if (!spec.channel_names.empty()) oiio_spec.channelnames = spec.channel_names;
  oiio_spec.alpha_channel = spec.alpha_channel;
  oiio_spec.z_channel = spec.z_channel;
  if (!spec.compression.empty()) oiio_spec.attribute("compression", spec.compression);
  if (!spec.date_time.empty()) oiio_spec.attribute("DateTime", spec.date_time);
  if (!spec.color_space.empty()) oiio_spec.attribute("oiio:ColorSpace", spec.color_space);
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
    return "cannot create an image writer: " + message_or(OIIO::geterror(), "unknown format");
  if (!out->open(path, oiio_spec))
    return "cannot open for writing: " + message_or(out->geterror(), "open failed");
  if (!out->write_image(format, pixels)) {
    std::string failure = "cannot write pixels: " + message_or(out->geterror(), "write failed");
    out->close();
    return failure;
  }
  if (!out->close())
    return "cannot finish the file: " + message_or(out->geterror(), "close failed");
  return "";
}

std::unique_ptr<OIIO::ImageInput> open_input(const std::string& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return OIIO::ImageInput::open(path, &config);
}

std::string read_spec(const std::string& path, Spec& spec) {
  auto in = open_input(path);
  if (!in) return message_or(OIIO::geterror(), "cannot open as an image");
  const OIIO::ImageSpec& s = in->spec();
  spec.width = s.width;
  spec.height = s.height;
  spec.channels = s.nchannels;
  spec.depth = s.depth;
  spec.deep = s.deep;
  spec.float_samples = s.format.is_floating_point();
  spec.channel_names = s.channelnames;
  spec.channel_names.resize(s.nchannels);
  return "";
}

std::string read_pixels(const std::string& path, const Spec& spec, float* pixels) {
  auto in = open_input(path);
  if (!in) return message_or(OIIO::geterror(), "cannot open as an image");
  const OIIO::ImageSpec& s = in->spec();
  if (s.width != spec.width || s.height != spec.height || s.nchannels != spec.channels)
    return "the file changed while it was read";
  if (!in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, pixels))
    return "cannot read pixels: " + message_or(in->geterror(), "read failed");
  in->close();
  return "";
}

const Functions kFunctions = {kAbiVersion, sizeof(Spec), sizeof(WriteSpec),
                              &write,      &read_spec,   &read_pixels};

}  // namespace

}  // namespace mapray::image_file

extern "C" __attribute__((visibility("default"))) const mapray::image_file::Functions*
mapray_image_file_functions() {
  return &mapray::image_file::kFunctions;
}
