// The whole numbers of a part's description, read with their range checked: nlohmann::json
// converts 2^32 + 24 to the int 24, 1.5 to 1, and 1e308 to whatever the CPU gives, so a
// damaged or forged part could pass as another.
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mapray {

class WholeNumberError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `value` as an int; throws WholeNumberError naming `what` when it is not a whole number an
// int holds.
inline int whole_number(const nlohmann::json& value, const std::string& what) {
  constexpr int64_t kLow = std::numeric_limits<int>::min();
  constexpr int64_t kHigh = std::numeric_limits<int>::max();
  bool fits = false;
  if (value.is_number_unsigned()) fits = value.get<uint64_t>() <= uint64_t(kHigh);
  else if (value.is_number_integer())
    fits = value.get<int64_t>() >= kLow && value.get<int64_t>() <= kHigh;
  if (!fits) throw WholeNumberError(what + " is " + value.dump() + ", not a whole number in range");
  return int(value.get<int64_t>());
}

inline std::vector<int> whole_numbers(const nlohmann::json& values, const std::string& what) {
  if (!values.is_array()) throw WholeNumberError(what + " is not a list");
  std::vector<int> numbers;
  for (const nlohmann::json& value : values) numbers.push_back(whole_number(value, what));
  return numbers;
}

}  // namespace mapray
