#include "renderer/core/module_file.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <filesystem>

#include "renderer/core/errors.h"

namespace mapray {

std::string module_path(const char* file_name) {
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n <= 0) return file_name;
  exe[n] = '\0';
  return (std::filesystem::path(exe).parent_path() / file_name).string();
}

void* module_symbol(const char* file_name, const char* symbol) {
  const std::string path = module_path(file_name);
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw RuntimeFailure("cannot load the module " + path + ": " + (why ? why : "unknown error"));
  }
  void* address = dlsym(handle, symbol);
  if (!address) {
    const char* why = dlerror();
    dlclose(handle);
    throw RuntimeFailure("the module " + path + " has no " + symbol + ": " +
                         (why ? why : "unknown error"));
  }
  return address;
}

}  // namespace mapray
