#include "renderer/core/image_file_module.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <filesystem>

#include "renderer/core/errors.h"

namespace mapray::image_file {

namespace {

constexpr const char* kModuleName = "libmapray_image_io.so";

// Beside the running executable (mapray, its tests and its fuzzer are built side by side).
std::string module_path() {
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n <= 0) return kModuleName;
  exe[n] = '\0';
  return (std::filesystem::path(exe).parent_path() / kModuleName).string();
}

const Functions* load() {
  const std::string path = module_path();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw RuntimeFailure("cannot load the image-file module " + path + ": " +
                         (why ? why : "unknown error"));
  }
  using Entry = const Functions* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, kEntryPoint));
  if (!entry) {
    const char* why = dlerror();
    dlclose(handle);
    throw RuntimeFailure("the image-file module " + path + " has no " + kEntryPoint + ": " +
                         (why ? why : "unknown error"));
  }
  const Functions* functions = entry();
  // The interface passes C++ types: a module of another build could lay them out otherwise.
  if (!functions || functions->abi_version != kAbiVersion ||
      functions->spec_bytes != sizeof(Spec) || functions->write_spec_bytes != sizeof(WriteSpec)) {
    dlclose(handle);
    throw RuntimeFailure("the image-file module " + path + " is not this build's");
  }
  return functions;  // the module stays loaded for the process
}

}  // namespace

const Functions& module() {
  static const Functions* functions = load();
  return *functions;
}

}  // namespace mapray::image_file
