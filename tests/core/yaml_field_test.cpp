// YAML files as the readers see them: one document a file.

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "io/yaml_field.h"
#include "render/scene_file.h"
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

// A value left empty is placed at the ':' or '-' it should follow, not at
// the next token (which yaml-cpp marks: a later line, or past the end).
TEST(YamlField, AnEmptyValueIsPlacedWhereItIsMissing) {
  const auto at = [](const std::string& text, const std::string& key) {
    const YamlField root = parse_yaml(text, "t.yaml");
    try {
      root.require(key);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("has no value"), std::string::npos) << e.what();
      return e.location().str();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(at("camera:\nimage: 1\n", "camera"), "t.yaml:1:7");
  EXPECT_EQ(at("a: 1\nsweep:\n", "sweep"), "t.yaml:2:6");
  EXPECT_EQ(at("a: 1\nsweep:", "sweep"), "t.yaml:2:6");
  EXPECT_EQ(at("lights:   # none yet\n\n  # still none\nobjects: []\n", "lights"), "t.yaml:1:7");
  EXPECT_EQ(at("{a: 1, b: }\n", "b"), "t.yaml:1:9");
  // Written out, a null stands where it is written.
  EXPECT_EQ(at("a: 1\nb: ~\n", "b"), "t.yaml:2:4");
  EXPECT_EQ(at("a: 1\nb: null\n", "b"), "t.yaml:2:4");
  // A bare '-' item: at its '-'.
  const YamlField seq = parse_yaml("s:\n  - 1\n  -\n  - 3\n", "t.yaml").require("s");
  EXPECT_EQ(seq[1].location().str(), "t.yaml:3:3");
}

// A number is written plain: quoted, it is a string; tagged (!!int, a custom
// tag), it is refused as such, not called a quoted string.
TEST(YamlField, ANumberIsWrittenPlain) {
  const auto refusal = [](const std::string& text) {
    try {
      parse_yaml(text, "t.yaml").require("n").number();
      return std::string("accepted");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(refusal("n: 2\n"), "accepted");
  EXPECT_EQ(refusal("n: \"2\"\n"), "t.yaml:1:4: n: expected a number, got the quoted string \"2\"");
  EXPECT_EQ(refusal("n: !!int 2\n"),
            "t.yaml:1:4: n: expected a plain number, got '2' with the tag tag:yaml.org,2002:int; write it without a tag");
  EXPECT_NE(refusal("n: !custom 2\n").find("with the tag !custom"), std::string::npos);
}

// A text value is plain, quoted or !!str; another tag (!foo) asks for a
// meaning the reader does not give it, and is refused rather than dropped.
TEST(YamlField, ATaggedTextIsRefused) {
  const auto refusal = [](const std::string& text) {
    try {
      return parse_yaml(text, "t.yaml").require("c").text();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(refusal("c: soil\n"), "soil");
  EXPECT_EQ(refusal("c: 'soil'\n"), "soil");
  EXPECT_EQ(refusal("c: !!str 0221\n"), "0221");
  EXPECT_EQ(refusal("c: !foo soil\n"), "t.yaml:1:4: c: expected a plain value, got 'soil' with the tag !foo; write it without a tag");
}

// yaml-cpp reads a merge key as a key named "<<" and merges nothing: refused
// where it stands, wherever the map is read, with what to write instead.
TEST(YamlField, AMergeKeyIsRefusedWhereItStands) {
  const YamlField root = parse_yaml("base: &b {spp: 4}\nscenes:\n  - <<: *b\n    tile: 8\n", "t.yaml");
  try {
    root.require("scenes")[0].keys();
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 34), "t.yaml:3:5: scenes[0].<<: YAML mer") << e.what();
  }
  // A quoted "<<" is an ordinary key, and anchors and aliases themselves work.
  EXPECT_EQ(parse_yaml("'<<': 1\n", "t.yaml").keys().front(), "<<");
  EXPECT_EQ(parse_yaml("a: &x 3\nb: *x\n", "t.yaml").require("b").number(), 3.0);
}

// A control character quoted from the input (a NUL in a key, an escape
// sequence) is shown as \xNN: it neither cuts the message short nor reaches
// the terminal.
TEST(YamlField, ControlCharactersInMessagesAreEscaped) {
  const InputError e({"t.yaml", 2, 1}, std::string("a\0b", 3), "unknown key \x1b[2J");
  EXPECT_STREQ(e.what(), "t.yaml:2:1: a\\x00b: unknown key \\x1b[2J");
}

// A file named as a scene, job or material that is not one (a password
// file) is refused at line 1, column 1 without quoting any of it; before,
// its first line came back as an "unknown key".
TEST(YamlField, AFileOfAnotherKindIsNotQuoted) {
  const std::string shadow = "root:$y$j9T$secretsalt$secrethash:19000:0:99999:7:::\ndaemon:*:19000:0:99999:7:::\n";
  for (const std::string& text : {shadow, std::string("just one secret line\n"), std::string("- secret\n")}) {
    try {
      parse_scene(text, "/etc/shadow");
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.location().line, 1);
      EXPECT_EQ(e.location().column, 1);
      EXPECT_NE(e.message().find("not a scene file"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("secret"), std::string::npos) << e.what();
    }
  }
  try {
    parse_material(shadow, "/etc/shadow");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("not a material file"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("secret"), std::string::npos) << e.what();
  }
}

// In a file of the right kind a quoted key or value is a short excerpt, at
// its line and column.
TEST(YamlField, QuotedInputIsAShortExcerpt) {
  const std::string long_key(300, 'k'), long_value(300, 'v');
  try {
    parse_scene("camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\n" + long_key + ": 1\n", "s.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().line, 2);
    EXPECT_EQ(e.location().column, 1);
    EXPECT_NE(e.field().find(std::string(kMaxExcerptBytes, 'k') + "..."), std::string::npos) << e.what();
    EXPECT_EQ(e.field().find(std::string(kMaxExcerptBytes + 1, 'k')), std::string::npos) << e.what();
  }
  try {
    parse_yaml("width: " + long_value + "\n", "s.yaml").require("width").number();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().line, 1);
    EXPECT_NE(e.message().find(std::string(kMaxExcerptBytes, 'v') + "..."), std::string::npos) << e.what();
    EXPECT_EQ(e.message().find(std::string(kMaxExcerptBytes + 1, 'v')), std::string::npos) << e.what();
  }
  EXPECT_EQ(excerpt("short"), "short");
  EXPECT_EQ(excerpt(std::string(39, 'a') + "\xc3\xa9"), std::string(39, 'a') + "...");  // not cut inside the é
}

// The bounds on YAML (io/yaml_field.h), each refused where it is crossed and
// before a node is built: size, nesting, and aliases counted as all they name.
TEST(YamlField, SizeNestingAndAliasExpansionAreBounded) {
  const auto refused = [](const std::string& text) -> InputError {
    try {
      parse_yaml(text, "t.yaml");
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "accepted: " << text.substr(0, 60);
    return InputError({}, "", "");
  };
  std::string deep = "x: " + std::string(kMaxYamlDepth, '[') + std::string(kMaxYamlDepth, ']') + "\n";
  const InputError d = refused(deep);
  EXPECT_EQ(d.location().line, 1);
  EXPECT_NE(d.message().find("nested deeper than 64 levels"), std::string::npos) << d.what();
  EXPECT_NO_THROW(parse_yaml("x: " + std::string(kMaxYamlDepth - 1, '[') + std::string(kMaxYamlDepth - 1, ']') + "\n", "t.yaml"));
  // 1001 nodes named 1000 times over: a million and more, in a few KiB.
  std::string laughs = "a: &a [0";
  for (int i = 0; i < 999; ++i) laughs += ",0";
  laughs += "]\nb: [*a";
  for (int i = 0; i < 999; ++i) laughs += ",*a";
  laughs += "]\n";
  const InputError l = refused(laughs);
  EXPECT_EQ(l.location().line, 2);
  EXPECT_NE(l.message().find("more than 1000000 YAML nodes"), std::string::npos) << l.what();
  EXPECT_NO_THROW(parse_yaml("a: &a [0, 0]\nb: [*a, *a]\n", "t.yaml"));
  const InputError big = refused("x: 1\n#" + std::string(kMaxSpecFileBytes, ' ') + "\n");
  EXPECT_NE(big.message().find("a YAML file is read up to 1 MiB"), std::string::npos) << big.what();
}

}  // namespace nefbm
