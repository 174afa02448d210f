// PNG through libpng; see png_codec.h.
//
// libpng reports an error by longjmp to the setjmp of the function that called it. So each
// function that calls libpng holds no C++ object of its own that a jump would skip: its
// buffers belong to its caller, and what it learns goes into plain fields.
#include "renderer/core/png_codec.h"

#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace mapray::image_file {

namespace {

// libpng's error text, kept for the caller (warnings are dropped, as OpenImageIO drops them).
struct ErrorSink {
  char message[256] = "";
};

void on_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof(sink->message), "%s", message ? message : "unknown");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string failure(const ErrorSink& sink, const char* what) {
  return sink.message[0] ? std::string(what) + ": " + sink.message : std::string(what);
}

// The libpng structures of one read, destroyed with it.
struct Reader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ErrorSink errors;
  ~Reader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

// What OpenImageIO's reader does (png_pvt.h read_info): every image expanded to 8 or 16-bit
// grey, grey-alpha, RGB or RGBA, 16-bit samples in the machine's byte order, no gamma.
bool read_header(Reader& r, std::FILE* file, Spec& spec, int& bit_depth) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, file);
  png_read_info(r.png, r.info);
  png_set_expand(r.png);
  png_set_swap(r.png);  // a no-op on big-endian machines, where PNG's order is the native one
  png_read_update_info(r.png, r.info);
  spec.width = static_cast<int>(png_get_image_width(r.png, r.info));
  spec.height = static_cast<int>(png_get_image_height(r.png, r.info));
  spec.channels = png_get_channels(r.png, r.info);
  bit_depth = png_get_bit_depth(r.png, r.info);
  return true;
}

bool read_rows(Reader& r, std::vector<png_bytep>& rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows.data());
  png_read_end(r.png, nullptr);
  return true;
}

// OpenImageIO's names: "Y" alone, "Y", "A", or R, G, B (and A).
std::vector<std::string> channel_names(int channels) {
  switch (channels) {
    case 1: return {"Y"};
    case 2: return {"Y", "A"};
    case 3: return {"R", "G", "B"};
    default: return {"R", "G", "B", "A"};
  }
}

// Opens the file and reads its header into `spec`; "" or what failed.
std::string open_png(const std::string& path, File& file, Reader& r, Spec& spec, int& depth) {
  file.reset(std::fopen(path.c_str(), "rb"));
  if (!file) return std::string("cannot open: ") + std::strerror(errno);
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r.errors, on_error, on_warning);
  if (!r.png) return "cannot create a PNG reader";
  r.info = png_create_info_struct(r.png);
  if (!r.info) return "cannot create a PNG reader";
  if (!read_header(r, file.get(), spec, depth)) return failure(r.errors, "cannot read the header");
  if (spec.channels < 1 || spec.channels > 4 || (depth != 8 && depth != 16))
    return "unexpected PNG layout after expansion";
  return "";
}

std::string read_spec(const std::string& path, Spec& spec) {
  File file;
  Reader r;
  int depth = 0;
  spec = Spec{};
  if (std::string why = open_png(path, file, r, spec, depth); !why.empty()) return why;
  spec.channel_names = channel_names(spec.channels);
  return "";
}

// Integer samples to floats with OpenImageIO's scale (float(v) * (1 / max)), bit for bit.
template <typename Sample>
void to_floats(const Sample* samples, size_t count, float* out) {
  constexpr float scale = 1.0f / float(Sample(~Sample(0)));
  for (size_t i = 0; i < count; ++i) out[i] = float(samples[i]) * scale;
}

std::string read_pixels(const std::string& path, const Spec& spec, float* pixels) {
  File file;
  Reader r;
  Spec found;
  int depth = 0;
  if (std::string why = open_png(path, file, r, found, depth); !why.empty()) return why;
  if (found.width != spec.width || found.height != spec.height || found.channels != spec.channels)
    return "the file changed while it was read";
  const size_t row_samples = size_t(spec.width) * size_t(spec.channels);
  const size_t sample_bytes = depth / 8;
  std::vector<unsigned char> buffer(row_samples * sample_bytes * size_t(spec.height));
  std::vector<png_bytep> rows(spec.height);
  for (int y = 0; y < spec.height; ++y)
    rows[y] = buffer.data() + size_t(y) * row_samples * sample_bytes;
  if (!read_rows(r, rows)) return failure(r.errors, "cannot read pixels");
  const size_t samples = row_samples * size_t(spec.height);
  if (depth == 16)
    to_floats(reinterpret_cast<const uint16_t*>(buffer.data()), samples, pixels);
  else
    to_floats(buffer.data(), samples, pixels);
  return "";
}

struct Writer {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ErrorSink errors;
  ~Writer() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

// The chunks and settings of OpenImageIO's writer (pngoutput.cpp, png_pvt.h write_info) for
// what mapray asks of it, so the files are the same bytes: zlib level 6 and its default
// strategy with no row filters asked for, an oFFs of 0, sRGB with its gAMA and cHRM, and the
// colour space as a tEXt.
bool write_png(Writer& w, std::FILE* file, const WriteSpec& spec, std::vector<png_bytep>& rows,
               png_text* text) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_init_io(w.png, file);
  png_set_compression_level(w.png, 6);
  png_set_compression_strategy(w.png, Z_DEFAULT_STRATEGY);
  png_set_filter(w.png, 0, PNG_NO_FILTERS);
  png_set_option(w.png, PNG_SKIP_sRGB_CHECK_PROFILE, PNG_OPTION_ON);
  png_set_IHDR(w.png, w.info, spec.width, spec.height, 8,
               spec.channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_oFFs(w.png, w.info, 0, 0, PNG_OFFSET_PIXEL);
  if (text) {
    png_set_sRGB_gAMA_and_cHRM(w.png, w.info, PNG_sRGB_INTENT_ABSOLUTE);
    png_set_text(w.png, w.info, text, 1);
  }
  png_write_info(w.png, w.info);
  png_write_image(w.png, rows.data());
  png_write_end(w.png, nullptr);
  return true;
}

std::string write(const std::string& path, const WriteSpec& spec, const void* pixels) {
  // No alpha: OpenImageIO would divide the colour by it, and mapray writes none.
  if (!spec.uint8 || (spec.channels != 1 && spec.channels != 3))
    return "the PNG writer takes grey or RGB 8-bit samples";
  if (!spec.color_space.empty() && spec.color_space != "sRGB")
    return "the PNG writer knows no colour space but sRGB";
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) return std::string("cannot open for writing: ") + std::strerror(errno);
  Writer w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w.errors, on_error, on_warning);
  if (!w.png) return "cannot create a PNG writer";
  w.info = png_create_info_struct(w.png);
  if (!w.info) return "cannot create a PNG writer";
  const size_t row_bytes = size_t(spec.width) * size_t(spec.channels);
  std::vector<png_bytep> rows(spec.height);
  for (int y = 0; y < spec.height; ++y)
    rows[y] = const_cast<png_bytep>(static_cast<const unsigned char*>(pixels) + y * row_bytes);
  char key[] = "oiio:ColorSpace", value[] = "sRGB";
  png_text text{};
  text.compression = PNG_TEXT_COMPRESSION_NONE;
  text.key = key;
  text.text = value;
  text.text_length = std::strlen(value);
  const bool srgb = !spec.color_space.empty();
  if (!write_png(w, file.get(), spec, rows, srgb ? &text : nullptr))
    return failure(w.errors, "cannot write the PNG");
  if (std::fclose(file.release()) != 0)
    return std::string("cannot finish the file: ") + std::strerror(errno);
  return "";
}

const Functions kFunctions = {kAbiVersion, sizeof(Spec), sizeof(WriteSpec),
                              &write,      &read_spec,   &read_pixels};

}  // namespace

const Functions& png_codec() { return kFunctions; }

bool has_png_signature(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) return false;
  unsigned char head[8];
  return std::fread(head, 1, sizeof(head), file.get()) == sizeof(head) &&
         png_sig_cmp(head, 0, sizeof(head)) == 0;
}

}  // namespace mapray::image_file
