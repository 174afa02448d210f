// The scene reference against the readers: every key a reader accepts is documented for its
// table, and every documented key is one the reader accepts. The docs mark each key table with
// `<!-- keys: KIND ... -->` (docs/scene-reference.md says how); the readers' keys are recorded
// while every scene under scenes/ (and a few below, for types no scene uses) loads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "renderer/lights/light_desc.h"
#include "renderer/materials/material_desc.h"
#include "renderer/pipeline/scene_loader.h"
#include "renderer/scene/toml_reader.h"
#include "renderer/shapes/shape_desc.h"
#include "renderer/textures/texture_desc.h"
#include "tests/test_util.h"

namespace mapray {
namespace {
namespace fs = std::filesystem;

using KeySet = std::set<std::string>;

// Kind → the keys its tables list, and where the first of them is (for messages).
struct DocumentedKeys {
  std::map<std::string, KeySet> keys;
  std::map<std::string, std::string> where;
};

// The backticked names in a table row's first cell: "| `s`, `t` | ..." gives s and t.
std::vector<std::string> row_keys(const std::string& row) {
  const size_t end = row.find('|', 1);
  const std::string cell = row.substr(1, end == std::string::npos ? std::string::npos : end - 1);
  static const std::regex name("`([A-Za-z0-9_]+)`");
  std::vector<std::string> keys;
  for (std::sregex_iterator it(cell.begin(), cell.end(), name), last; it != last; ++it)
    keys.push_back((*it)[1]);
  return keys;
}

// Reads every `<!-- keys: ... -->` marker of one page and the table right after it.
void read_marked_tables(const fs::path& page, DocumentedKeys& docs) {
  std::istringstream text(test::read_file(page));
  static const std::regex marker(R"(^<!-- keys: ([a-z_. ]+) -->$)");
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  for (size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, marker)) continue;
    const std::string here = page.filename().string() + ":" + std::to_string(i + 1);
    size_t row = i + 1;
    while (row < lines.size() && lines[row].empty()) ++row;
    if (row >= lines.size() || lines[row].rfind("| key |", 0) != 0) {
      ADD_FAILURE() << here << ": a keys marker must be followed by a table whose header "
                    << "starts '| key |'";
      continue;
    }
    std::istringstream kinds(m[1].str());
    for (std::string kind; kinds >> kind;) {
      docs.where.emplace(kind, here);
      KeySet& keys = docs.keys[kind];
      for (size_t r = row + 2; r < lines.size() && lines[r].rfind('|', 0) == 0; ++r)
        for (const std::string& key : row_keys(lines[r])) keys.insert(key);
    }
  }
}

DocumentedKeys documented_keys() {
  DocumentedKeys docs;
  for (const auto& entry : fs::directory_iterator(test::source_dir() / "docs"))
    if (entry.path().extension() == ".md") read_marked_tables(entry.path(), docs);
  return docs;
}

// A table's kind: "top", "render", "camera", "textures", ... for the tables themselves, the
// sub-table's path under its family for a sub-table ("lights.shadow"), and its type ("image")
// beside it for a typed family's entry.
struct TableKind {
  std::string kind;
  std::string type;  // empty when the table has no type
};

const std::set<std::string> kTypedFamilies = {"camera", "textures", "materials", "lights",
                                              "objects"};

TableKind kind_of(const std::string& table, const toml::table& doc) {
  if (table.empty()) return {"top", ""};
  std::vector<std::string> parts;
  std::istringstream path(table);
  for (std::string part; std::getline(path, part, '.');) parts.push_back(part);
  const std::string& family = parts[0];
  const bool entry = family == "camera" ? parts.size() == 1 : parts.size() == 2;
  if (!entry) {
    std::string kind = family;
    for (size_t i = family == "camera" ? 1 : 2; i < parts.size(); ++i) kind += "." + parts[i];
    return {kind, ""};
  }
  if (!kTypedFamilies.count(family)) return {family, ""};
  const toml::node_view type = doc.at_path(table)["type"];
  return {family, type.value_or(std::string(family == "camera" ? "perspective" : ""))};
}

// What the readers accepted, by kind and type ("textures" → "image" → keys), over the corpus.
using AcceptedByKind = std::map<std::string, std::map<std::string, KeySet>>;

void record(const std::string& text, const fs::path& path, AcceptedByKind& accepted) {
  const toml::table doc = toml::parse(text, path.string());
  KeyRecording recording;
  try {
    load_scene_from_string(text, path.string());
  } catch (const SceneError& e) {
    ADD_FAILURE() << path << " does not load: " << e.what();
  }
  for (const AcceptedKeys& table : recording.tables()) {
    const TableKind kind = kind_of(table.table, doc);
    KeySet& keys = accepted[kind.kind][kind.type];
    keys.insert(table.keys.begin(), table.keys.end());
  }
}

// Types no scene under scenes/ uses.
const char* const kExtraScenes[] = {
    R"(format = 1
[camera]
type = "orthographic"
[textures.grey]
type = "constant"
[materials.m]
type = "diffuse"
albedo = "grey"
[objects.floor]
type = "plane"
material = "m"
)",
};

AcceptedByKind accepted_keys() {
  AcceptedByKind accepted;
  const fs::path scenes = test::source_dir() / "scenes";
  for (const auto& entry : fs::recursive_directory_iterator(scenes))
    if (entry.path().extension() == ".toml")
      record(test::read_file(entry.path()), entry.path(), accepted);
  for (const char* text : kExtraScenes) record(text, scenes / "docs_keys_extra.toml", accepted);
  return accepted;
}

std::string listed(const KeySet& keys) {
  std::string out;
  for (const std::string& key : keys) out += (out.empty() ? "'" : ", '") + key + "'";
  return out;
}

class DocsKeys : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    docs_ = new DocumentedKeys(documented_keys());
    accepted_ = new AcceptedByKind(accepted_keys());
  }
  static void TearDownTestSuite() {
    delete docs_;
    delete accepted_;
  }
  static const KeySet& documented(const std::string& kind) {
    static const KeySet none;
    const auto it = docs_->keys.find(kind);
    return it == docs_->keys.end() ? none : it->second;
  }
  static DocumentedKeys* docs_;
  static AcceptedByKind* accepted_;
};
DocumentedKeys* DocsKeys::docs_ = nullptr;
AcceptedByKind* DocsKeys::accepted_ = nullptr;

// For a typed table, its family's table (keys every type takes) and its type's table together.
TEST_F(DocsKeys, EveryAcceptedKeyIsDocumentedAndNoOther) {
  for (const auto& [kind, by_type] : *accepted_) {
    for (const auto& [type, keys] : by_type) {
      const std::string name = type.empty() ? kind : kind + "." + type;
      KeySet docs = documented(kind);
      if (!type.empty()) docs.merge(KeySet(documented(name)));
      KeySet undocumented, refused;
      std::set_difference(keys.begin(), keys.end(), docs.begin(), docs.end(),
                          std::inserter(undocumented, undocumented.end()));
      std::set_difference(docs.begin(), docs.end(), keys.begin(), keys.end(),
                          std::inserter(refused, refused.end()));
      EXPECT_TRUE(undocumented.empty())
          << "[" << name << "] accepts " << listed(undocumented)
          << " but no docs table marked '" << kind << "'" << (type.empty() ? "" : " or '")
          << (type.empty() ? "" : name + "'") << " lists them";
      EXPECT_TRUE(refused.empty()) << "the docs list " << listed(refused) << " for [" << name
                                   << "], which its reader refuses";
    }
  }
}

// A marked table no scene reads would go unchecked.
TEST_F(DocsKeys, EveryDocumentedKindIsRead) {
  for (const auto& [kind, where] : docs_->where) {
    bool read = accepted_->count(kind) > 0;
    const size_t dot = kind.rfind('.');
    if (!read && dot != std::string::npos) {
      const auto family = accepted_->find(kind.substr(0, dot));
      read = family != accepted_->end() && family->second.count(kind.substr(dot + 1)) > 0;
    }
    EXPECT_TRUE(read) << where << ": no scene reads a table of kind '" << kind
                      << "'; a misspelt kind, or a type that needs a scene in kExtraScenes";
  }
}

template <typename T>
std::vector<std::string> names_of(const NamedValues<T>& types) {
  std::vector<std::string> names;
  for (const auto& [name, type] : types) names.emplace_back(name);
  return names;
}

// Every type of every family is documented and read by some scene.
TEST_F(DocsKeys, EveryTypeHasItsTable) {
  const std::map<std::string, std::vector<std::string>> families = {
      {"textures", names_of(texture_types())},
      {"materials", names_of(material_types())},
      {"lights", names_of(light_types())},
      {"objects", names_of(shape_types())},
      {"camera", {"perspective", "orthographic"}},
  };
  for (const auto& [family, types] : families) {
    for (const std::string& type : types) {
      EXPECT_TRUE(docs_->keys.count(family + "." + type))
          << "no docs table is marked '" << family << "." << type << "'";
      EXPECT_TRUE((*accepted_)[family].count(type))
          << "no scene has a [" << family << "] entry of type '" << type
          << "'; add one to scenes/ or to kExtraScenes";
    }
  }
}

}  // namespace
}  // namespace mapray
