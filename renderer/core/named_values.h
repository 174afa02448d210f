// An option's scene names and the enum values they stand for: parsed once by the scene
// loader (TableReader::choice), written back by name in reports. Nothing after loading
// compares option strings.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mapray {

template <typename T>
using NamedValues = std::vector<std::pair<std::string_view, T>>;

// The scene name of `value` ("" when the table lacks it).
template <typename T>
std::string_view name_of(const NamedValues<T>& names, T value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return {};
}

// The value named `name`; throws std::out_of_range when none is (a caller's bug: scene input
// goes through TableReader::choice, which reports it properly).
template <typename T>
T value_of(const NamedValues<T>& names, std::string_view name) {
  for (const auto& [n, v] : names)
    if (n == name) return v;
  throw std::out_of_range("no option named '" + std::string(name) + "'");
}

// A family's types (records with a `name`, listed once) by name: what a table's `type` key is
// read against.
template <typename Type, size_t N>
NamedValues<const Type*> named_types(const Type (&types)[N]) {
  NamedValues<const Type*> named;
  for (const Type& type : types) named.emplace_back(type.name, &type);
  return named;
}

}  // namespace mapray
