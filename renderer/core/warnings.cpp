#include "renderer/core/warnings.h"

#include <algorithm>
#include <mutex>

namespace mapray {

namespace {
std::mutex warnings_mutex;
std::vector<std::string>& pending() {
  static std::vector<std::string> warnings;
  return warnings;
}
}  // namespace

void report_warning(const std::string& message) {
  std::lock_guard<std::mutex> lock(warnings_mutex);
  std::vector<std::string>& warnings = pending();
  if (std::find(warnings.begin(), warnings.end(), message) == warnings.end())
    warnings.push_back(message);
}

std::vector<std::string> take_warnings() {
  std::lock_guard<std::mutex> lock(warnings_mutex);
  std::vector<std::string> out;
  out.swap(pending());
  return out;
}

}  // namespace mapray
