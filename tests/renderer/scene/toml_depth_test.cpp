// The bound on key nesting, checked before toml++ parses (and could overflow its stack).
#include <gtest/gtest.h>

#include <string>

#include "renderer/core/errors.h"
#include "renderer/scene/toml_depth.h"
#include "tests/test_util.h"

namespace mapray {
namespace {

std::string dotted(int parts) {
  std::string key = "a";
  for (int i = 1; i < parts; ++i) key += ".a";
  return key;
}

TEST(TomlDepth, AcceptsKeysUpToTheBound) {
  EXPECT_NO_THROW(check_key_depth("[" + dotted(kMaxKeyParts) + "]\n", "s.toml"));
  EXPECT_NO_THROW(check_key_depth(dotted(kMaxKeyParts) + " = 1\n", "s.toml"));
  EXPECT_NO_THROW(check_key_depth("a . \"b.c\" . 'd' = 1.5\n", "s.toml"));
}

TEST(TomlDepth, RefusesOnePartMoreAtTheKeysFirstPart) {
  const SceneError e = test::thrown_scene_error(
      [&] { check_key_depth("x = 1\n  " + dotted(kMaxKeyParts + 1) + " = 2\n", "s.toml"); });
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 3);
  EXPECT_THROW(check_key_depth("[[" + dotted(100) + "]]\n", "s.toml"), SceneError);
  EXPECT_THROW(check_key_depth("x = {" + dotted(100) + " = 1}\n", "s.toml"), SceneError);
  // Quoted parts count like bare ones.
  std::string quoted = "\"q\"";
  for (int i = 0; i < kMaxKeyParts; ++i) quoted += ".\"q\"";
  EXPECT_THROW(check_key_depth(quoted + " = 1\n", "s.toml"), SceneError);
}

TEST(TomlDepth, BoundsNestedArraysAndInlineTablesAtTheBracket) {
  auto nested = [](int depth) {
    std::string text = "x = ";
    for (int i = 0; i < depth; ++i) text += (i % 2 ? "[" : "{a = ");
    text += "1";
    for (int i = depth - 1; i >= 0; --i) text += (i % 2 ? "]" : "}");
    return text + "\n";
  };
  EXPECT_NO_THROW(check_key_depth(nested(kMaxValueNesting), "s.toml"));
  const SceneError e = test::thrown_scene_error(
      [&] { check_key_depth("y = 2\n" + nested(kMaxValueNesting + 1), "s.toml"); });
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_NE(e.message().find("nest more than 64 levels"), std::string::npos) << e.what();
  // Brackets in strings and comments do not count; closed ones free their level.
  EXPECT_NO_THROW(check_key_depth("s = \"" + std::string(500, '[') + "\" # " +
                                      std::string(500, '{') + "\n" + nested(60) + nested(60),
                                  "s.toml"));
}

TEST(TomlDepth, DotsInStringsCommentsAndNumbersAreNoKeys) {
  const std::string many_dots(5000, '.');
  EXPECT_NO_THROW(check_key_depth("s = \"" + many_dots + "\"\n", "s.toml"));
  EXPECT_NO_THROW(check_key_depth("s = '" + many_dots + "'\n", "s.toml"));
  EXPECT_NO_THROW(check_key_depth("s = \"\"\"\n" + dotted(200) + "\n\"\"\"\n", "s.toml"));
  EXPECT_NO_THROW(check_key_depth("s = '''\n" + dotted(200) + "\n'''\n", "s.toml"));
  EXPECT_NO_THROW(check_key_depth("# " + dotted(200) + "\n", "s.toml"));
  EXPECT_NO_THROW(
      check_key_depth("s = [1.5, 2.5, 3.5, 4.5, 1e-3, 1979-05-27T07:32:00.999]\n", "s.toml"));
  // An escaped quote does not end a string early.
  EXPECT_NO_THROW(check_key_depth("s = \"\\\"" + dotted(200) + "\"\n", "s.toml"));
}

}  // namespace
}  // namespace mapray
