// Shared libraries that mapray opens on first use, beside its own executable: OpenImageIO's
// (image_file_module.h) and OpenVDB's (textures/solid/vdb_grid_impl.h). Linked into the
// executable, their libraries cost every process their dynamic loading (a third of a second
// for OpenImageIO's 250, 50 ms for OpenVDB's symbol bindings); opened so, only a run that
// needs them pays.
#pragma once

#include <string>

namespace mapray {

// The module file_name beside the running executable (mapray, its tests and its fuzzer are
// built side by side).
std::string module_path(const char* file_name);

// The address of `symbol` in that module, which stays loaded for the process. Throws
// RuntimeFailure naming the module when it cannot be opened or has no such symbol.
void* module_symbol(const char* file_name, const char* symbol);

}  // namespace mapray
