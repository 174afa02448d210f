#include "tests/fuzz/forged_parts.h"

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/parts/part_exr.h"
#include "renderer/parts/part_file.h"
#include "tests/fuzz/fuzz_files.h"

namespace mapray::fuzz {

namespace {

using nlohmann::json;

// Where every value of `value` sits (but the root), containers and leaves alike.
void collect_places(const json& value, const json::json_pointer& at,
                    std::vector<json::json_pointer>& places) {
  if (!at.empty()) places.push_back(at);
  if (value.is_object()) {
    for (auto item = value.begin(); item != value.end(); ++item)
      collect_places(item.value(), at / item.key(), places);
  } else if (value.is_array()) {
    for (size_t i = 0; i < value.size(); ++i) collect_places(value[i], at / i, places);
  }
}

json edge_number(Random& random) {
  static const std::vector<json> kNumbers = {
      0, -1, 1, 2, 15, 16, 17, 2147483647, -2147483648LL, 4294967296LL, 9007199254740993LL,
      18446744073709551615ULL, 0.5, -0.0, 1e308, -1e308};
  return random.pick(kNumbers);
}

json other_type(Random& random) {
  switch (random.below(5)) {
    case 0: return nullptr;
    case 1: return "x";
    case 2: return json::object();
    case 3: return json::array({1, 2});
    default: return true;
  }
}

// One edit of the value at `place`, described in `label`.
void edit(json& description, const json::json_pointer& place, Random& random,
          std::string& label) {
  json& value = description[place];
  label.append(" ").append(place.to_string());  // (not " " + ...: GCC 12 warns falsely)
  switch (random.below(4)) {
    case 0:
      value = other_type(random);
      label += " of another type";
      return;
    case 1:
      if (!place.empty()) {
        json& parent = description[place.parent_pointer()];
        if (parent.is_object()) parent.erase(place.back());
        else parent.erase(std::stoul(place.back()));
        label += " removed";
        return;
      }
      [[fallthrough]];
    default:
      break;
  }
  if (value.is_number()) {
    value = edge_number(random);
    label.append(" = ").append(value.dump());
  } else if (value.is_string()) {
    value = random.below(2) ? std::string() : std::string(100000, 'a');
    label += value.get_ref<const std::string&>().empty() ? " emptied" : " made long";
  } else if (value.is_array()) {
    if (random.below(2)) {
      value = json::array();
      label += " emptied";
    } else {
      for (int k = 0; k < 3; ++k) value.push_back(value.empty() ? json(0) : value.back());
      label += " grown";
    }
  } else {
    value = edge_number(random);
    label.append(" = ").append(value.dump());
  }
}

std::string forged_description(const std::string& description, Random& random,
                               std::string& label) {
  json forged = json::parse(description);
  if (random.below(8) == 0) {  // a part of another release
    const int step = random.below(2) ? 1 : -1;  // the release before or after
    if (random.below(2)) forged["format"] = forged.value("format", 0) + step;
    else forged["version"] = "0.0.1";
    label += " format " + forged["format"].dump() + ", version " + forged["version"].dump();
    return forged.dump();
  }
  const int edits = 1 + int(random.below(3));
  for (int e = 0; e < edits; ++e) {
    std::vector<json::json_pointer> places;
    collect_places(forged, json::json_pointer(), places);
    if (places.empty()) break;
    edit(forged, random.pick(places), random, label);
  }
  return forged.dump();
}

}  // namespace

std::string forged_part(const std::string& bytes, Random& random, std::string& label,
                        const std::string& scratch) {
  write_bytes(scratch, bytes);
  const std::string own = read_part_attribute(scratch, kPartAttribute);
  const std::string description = forged_description(own, random, label);
  const std::string forged = scratch + ".forged.exr";
  std::filesystem::remove(forged);
  copy_part_with_description(scratch, forged, kPartAttribute, description);
  return read_bytes(forged);
}

}  // namespace mapray::fuzz
