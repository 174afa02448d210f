#include "renderer/core/image_file_module.h"

#include "renderer/core/errors.h"
#include "renderer/core/module_file.h"

namespace mapray::image_file {

namespace {

constexpr const char* kModuleName = "libmapray_image_io.so";

const Functions* load() {
  using Entry = const Functions* (*)();
  const auto entry = reinterpret_cast<Entry>(module_symbol(kModuleName, kEntryPoint));
  const Functions* functions = entry();
  // The interface passes C++ types: a module of another build could lay them out otherwise.
  if (!functions || functions->abi_version != kAbiVersion ||
      functions->spec_bytes != sizeof(Spec) || functions->write_spec_bytes != sizeof(WriteSpec)) {
    throw RuntimeFailure("the image-file module " + module_path(kModuleName) +
                         " is not this build's");
  }
  return functions;  // the module stays loaded for the process
}

}  // namespace

const Functions& module() {
  static const Functions* functions = load();
  return *functions;
}

}  // namespace mapray::image_file
