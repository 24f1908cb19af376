#pragma once
// A YAML node that knows its file and its dotted field name, so every rule a
// reader enforces can name file, line, column and field (exit status 2).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/node/impl.h>
#include <yaml-cpp/node/node.h>

#include "io/text_file.h"
#include "util/error.h"

namespace nefbm {

// The file a node came from: its name, and its text (to place a value left
// empty, which yaml-cpp marks at the token after it).
struct YamlSource {
  std::string file, text;
};

class YamlField {
 public:
  YamlField(YAML::Node node, std::shared_ptr<const YamlSource> source, std::string path);

  const std::string& path() const { return path_; }
  const std::string& file() const { return source_->file; }
  // Where the node stands; for a value left empty (`key:` with nothing after
  // it), the ':' or '-' it should follow.
  FileLocation location() const;
  [[noreturn]] void fail(const std::string& message) const;

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;

  // Maps. Keys in file order; a duplicate or non-scalar key is refused.
  std::vector<std::string> keys() const;
  std::optional<YamlField> find(const std::string& key) const;
  // Refused at this map's location when absent.
  YamlField require(const std::string& key) const;
  // Where a key itself stands (for warnings about the key).
  FileLocation key_location(const std::string& key) const;

  // Sequences.
  size_t size() const;
  YamlField operator[](size_t i) const;

  // Scalars. number() accepts only a plain (unquoted) finite decimal number,
  // 0 or normal (a denormal is refused).
  double number() const;
  // An integer written as one (640, not 640.0 or 6.4e2) in [lo, hi].
  int integer(int lo, int hi) const;
  std::string text() const;
  // True for an unquoted scalar (YAML's "?" tag).
  bool plain() const;
  // A scalar's text as written, anything else as one line of flow YAML: for
  // showing kept extra keys.
  std::string dump() const;

  // The root of a file of `kind` ("a scene file"): a mapping with at least
  // one key of `known`. Refused otherwise at line 1, column 1, quoting
  // nothing of the file, which may be anything a user named by mistake.
  void expect_root(const std::vector<std::string>& known, const std::string& kind) const;

  // Shapes used by many readers: a map, a sequence (optionally non-empty), a
  // [x, y] pair of numbers.
  void expect_map() const;
  void expect_sequence(bool non_empty) const;
  std::pair<double, double> number_pair() const;

 private:
  YAML::Node node_;
  std::shared_ptr<const YamlSource> source_;
  std::string path_;
};

// The bounds on a YAML file besides its size (kMaxSpecFileBytes): nesting,
// and nodes with aliases expanded. With them the parser's memory stays under
// about 256 MiB for any file (measured: 250 MiB for 1 MiB of "0,0,0,...",
// the densest nodes YAML has; jobs/README.md, "Limits").
inline constexpr size_t kMaxYamlDepth = 64;
inline constexpr uint64_t kMaxYamlNodes = 1'000'000;

// Parse YAML text; a syntax error is an InputError at its line and column;
// text past the bounds above is refused before a node is built.
YamlField parse_yaml(const std::string& text, const std::string& file);
// Read (io/text_file.h, up to kMaxSpecFileBytes) and parse a file; an
// unreadable file is an InputError naming it.
YamlField load_yaml_file(const std::string& path);

// Whether an unknown key looks like a misspelling of a known one (case, a
// missing unit suffix such as tau for tau_deg, or an edit or two); returns the
// known key it resembles.
std::optional<std::string> resembles(const std::string& key, const std::vector<std::string>& known);

}  // namespace nefbm
