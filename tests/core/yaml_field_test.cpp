// YAML files as the readers see them: one document a file.

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "io/yaml_field.h"
#include "util/error.h"

namespace nefbm {

namespace {

// The line a second document is refused at, 0 when the text is accepted.
int refused_at(const std::string& text) {
  try {
    parse_yaml(text, "t.yaml");
    return 0;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a second YAML document"), std::string::npos) << e.what();
    return e.location().line;
  }
}

}  // namespace

TEST(YamlField, ASecondDocumentIsRefusedAtItsLine) {
  EXPECT_EQ(refused_at("a: 1\n---\nb: 2\n"), 2);
  EXPECT_EQ(refused_at("---\na: 1\n--- \nb: 2\n"), 3);
  EXPECT_EQ(refused_at("a: 1\n...\nb: 2\n"), 3);
  EXPECT_EQ(refused_at("a: 1\n...\n---\nb: 2\n"), 3);
  EXPECT_EQ(refused_at("--- {a: 1}\n---\n"), 2);
}

TEST(YamlField, OneDocumentWithItsOwnMarkersIsAccepted) {
  EXPECT_EQ(refused_at("---\na: 1\n"), 0);
  EXPECT_EQ(refused_at("%YAML 1.2\n---\na: 1\n...\n"), 0);
  EXPECT_EQ(refused_at("# notes\n--- # the job\na: 1\n...\n# end\n"), 0);
  EXPECT_EQ(refused_at("a: |\n  ---\n  text\nb: '---'\nc: ----\n"), 0);  // not markers
  EXPECT_EQ(refused_at(""), 0);
}

// Found by the fuzz smoke: yaml-cpp's LoadAll never returns on this text
// (the test's timeout fails it). Read once, it is no mapping, and a material
// file's reader refuses it.
TEST(YamlField, MalformedTextWithAnUndefinedAliasIsReadOnceAndRefused) {
  const std::string text = ",d: (01\"\nnam\x9a=\xc0 &s\n  - *r\n";
  EXPECT_FALSE(parse_yaml(text, "t.yaml").is_map());
  EXPECT_THROW(parse_material(text, "t.yaml"), InputError);
}

}  // namespace nefbm
