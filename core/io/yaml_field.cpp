#include "io/yaml_field.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <string_view>

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "util/ascii_case.h"
#include "util/number_text.h"

namespace nefbm {

namespace {
FileLocation at(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

// Where an implicit null (a key or '-' with no value) stands in `text`:
// yaml-cpp marks it at the next token, often on a later line or past the end.
// Its place is the last character before that token outside blanks and
// comments, the ':' or '-' the value should have followed. nullopt for a null
// written out (~, null), which the mark places rightly.
std::optional<FileLocation> empty_value_at(const std::string& file, const std::string& text, const YAML::Mark& m) {
  if (m.is_null() || m.pos < 0 || static_cast<size_t>(m.pos) > text.size()) return std::nullopt;
  const std::string_view rest(text.data() + m.pos, text.size() - m.pos);
  for (const std::string_view written : {"~", "null", "Null", "NULL"})
    if (rest.substr(0, written.size()) == written &&
        (rest.size() == written.size() || std::string_view(" \t\r\n,]}#").find(rest[written.size()]) != std::string_view::npos))
      return std::nullopt;
  size_t end = static_cast<size_t>(m.pos);  // one past the part of the line examined
  for (;;) {
    const size_t begin = end == 0 ? 0 : text.rfind('\n', end - 1) + 1;  // npos + 1 == 0
    std::string_view line(text.data() + begin, end - begin);
    for (size_t hash = line.find('#'); hash != std::string_view::npos; hash = line.find('#', hash + 1))
      if (hash == 0 || line[hash - 1] == ' ' || line[hash - 1] == '\t') {
        line = line.substr(0, hash);
        break;
      }
    const size_t last = line.find_last_not_of(" \t\r\n");
    if (last != std::string_view::npos) {
      const int line_no = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(begin), '\n')) + 1;
      return FileLocation{file, line_no, static_cast<int>(last) + 1};
    }
    if (begin == 0) return std::nullopt;
    end = begin - 1;  // the previous line, less its newline
  }
}

}  // namespace

YamlField::YamlField(YAML::Node node, std::shared_ptr<const YamlSource> source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

FileLocation YamlField::location() const {
  if (node_.IsNull())
    if (auto empty = empty_value_at(source_->file, source_->text, node_.Mark())) return *empty;
  return at(source_->file, node_.Mark());
}

void YamlField::fail(const std::string& message) const { throw InputError(location(), path_, message); }

bool YamlField::is_map() const { return node_.IsMap(); }
bool YamlField::is_sequence() const { return node_.IsSequence(); }
bool YamlField::is_scalar() const { return node_.IsScalar(); }

void YamlField::expect_map() const {
  if (!node_.IsMap()) fail("expected a mapping of keys to values");
}

void YamlField::expect_root(const std::vector<std::string>& known, const std::string& kind) const {
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  const FileLocation start{source_->file, 1, 1};
  if (!node_.IsMap()) throw InputError(start, "", "not " + kind + ": " + kind + " must be a mapping (" + list + ")");
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && std::find(known.begin(), known.end(), it->first.Scalar()) != known.end()) return;
  throw InputError(start, "",
                   "not " + kind + ": none of its keys is one " + kind + " has (" + list +
                       "), so none of it is quoted here; check the path");
}

void YamlField::expect_sequence(bool non_empty) const {
  if (!node_.IsSequence()) fail("expected a sequence");
  if (non_empty && node_.size() == 0) fail("must have at least one entry");
}

std::vector<std::string> YamlField::keys() const {
  expect_map();
  std::vector<std::string> keys;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar())
      throw InputError(at(source_->file, it->first.Mark()), path_, "a key must be a plain name");
    const std::string k = it->first.Scalar();
    // yaml-cpp 0.7 reads a merge key as a key named "<<" and merges nothing.
    if (k == "<<" && it->first.Tag() == "?")
      throw InputError(at(source_->file, it->first.Mark()), path_.empty() ? k : path_ + "." + k,
                       "YAML merge keys (<<) are not supported: write the fields out (anchors & and aliases * work)");
    if (std::find(keys.begin(), keys.end(), k) != keys.end())
      throw InputError(at(source_->file, it->first.Mark()), path_.empty() ? excerpt(k) : path_ + "." + excerpt(k),
                       "duplicate key");
    keys.push_back(k);
  }
  return keys;
}

std::optional<YamlField> YamlField::find(const std::string& key) const {
  expect_map();
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key)
      return YamlField(it->second, source_, path_.empty() ? excerpt(key) : path_ + "." + excerpt(key));
  return std::nullopt;
}

YamlField YamlField::require(const std::string& key) const {
  if (auto f = find(key)) {
    if (f->node_.IsNull()) f->fail("has no value");
    return *f;
  }
  throw InputError(location(), path_.empty() ? key : path_ + "." + key, "missing required field");
}

FileLocation YamlField::key_location(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return at(source_->file, it->first.Mark());
  return location();
}

size_t YamlField::size() const { return node_.size(); }

YamlField YamlField::operator[](size_t i) const {
  return YamlField(node_[i], source_, path_ + "[" + std::to_string(i) + "]");
}

bool YamlField::plain() const { return node_.Tag() == "?"; }

std::string YamlField::text() const {
  if (!node_.IsScalar()) fail("expected a single value");
  // Plain, quoted, or tagged a string (!!str): a text. Another tag (!foo,
  // !!binary) asks for a meaning nefbm does not give it.
  const std::string& tag = node_.Tag();
  if (tag != "?" && tag != "!" && tag != "tag:yaml.org,2002:str")
    fail("expected a plain value, got '" + excerpt(node_.Scalar()) + "' with the tag " + excerpt(tag) +
         "; write it without a tag");
  return node_.Scalar();
}

double YamlField::number() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string& s = node_.Scalar();
  if (node_.Tag() == "!") fail("expected a number, got the quoted string \"" + excerpt(s) + "\"");
  if (!plain())
    fail("expected a plain number, got '" + excerpt(s) + "' with the tag " + excerpt(node_.Tag()) + "; write it without a tag");
  const std::optional<double> parsed = parse_number(s);
  if (!parsed) fail("expected a number, got '" + excerpt(s) + "'");
  const double v = *parsed;
  if (!std::isfinite(v)) fail("must be a finite number, got '" + excerpt(s) + "'");
  // A denormal keeps fewer than 53 bits and its reciprocal overflows: no input
  // may bring one into the computation.
  if (v != 0.0 && !std::isnormal(v))
    fail("must not be a denormal number (nonzero, below 2.2250738585072014e-308 in magnitude), got '" + excerpt(s) + "'");
  return v;
}

std::pair<double, double> YamlField::number_pair() const {
  if (!node_.IsSequence() || node_.size() != 2) fail("expected a pair [x, y]");
  return {(*this)[0].number(), (*this)[1].number()};
}

int YamlField::integer(int lo, int hi) const {
  number();  // a plain, finite number
  const std::string s = text();
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const char* last = s.data() + s.size();
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec == std::errc::invalid_argument || ptr != last) fail("must be an integer, got " + excerpt(s));
  const std::string range = "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (ec == std::errc::result_out_of_range || v < lo || v > hi) fail("must be an integer " + range + ", got " + excerpt(s));
  return static_cast<int>(v);
}

std::string YamlField::dump() const {
  if (node_.IsScalar()) return node_.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node_;
  std::string s = out.c_str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

namespace {

// The line (1-based) where a second YAML document starts, 0 if none. Document
// markers ("---" and "...", alone or followed by a space, at column 1) can
// stand nowhere inside a document's content, so lines suffice. Not
// YAML::LoadAll: yaml-cpp 0.7's loops forever on some malformed input.
int second_document_line(const std::string& text) {
  bool content = false, ended = false;
  int line = 0;
  for (size_t start = 0; start < text.size(); ++line) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view l(text.data() + start, end - start);
    start = end + 1;
    const auto marker = [&](std::string_view m) {
      return l.substr(0, 3) == m && (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    };
    if (marker("---")) {
      if (content || ended) return line + 1;
      const size_t rest = l.find_first_not_of(" \t\r", 3);  // "--- value" starts the document's content
      content = rest != std::string_view::npos && l[rest] != '#';
      continue;
    }
    if (marker("...")) {
      ended = content || ended;
      continue;
    }
    const size_t first = l.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || l[first] == '#' || (first == 0 && l[0] == '%')) continue;
    if (ended) return line + 1;
    content = true;
  }
  return 0;
}

// A first pass over the parser's events, before any node is built: refuses
// nesting deeper than kMaxYamlDepth and more than kMaxYamlNodes nodes with
// every alias counted as the whole of what it names (so "a billion laughs"
// of aliases of aliases is refused, not walked by a reader), each at the
// node that crosses the bound.
class YamlBounds : public YAML::EventHandler {
 public:
  explicit YamlBounds(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override { leaf(m, anchor); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override {
    const auto it = sizes_.find(anchor);
    add(m, it == sizes_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, const std::string&) override {
    leaf(m, anchor);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(m, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(m, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    uint64_t nodes_before;
  };
  void add(const YAML::Mark& m, uint64_t n) {
    nodes_ += n;
    if (nodes_ > kMaxYamlNodes)
      throw InputError(at(file_, m), "",
                       "more than " + std::to_string(kMaxYamlNodes) +
                           " YAML nodes, an alias counted as all it names (jobs/README.md, \"Limits\")");
  }
  void leaf(const YAML::Mark& m, YAML::anchor_t anchor) {
    add(m, 1);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
  }
  void open(const YAML::Mark& m, YAML::anchor_t anchor) {
    if (stack_.size() >= kMaxYamlDepth)
      throw InputError(at(file_, m), "",
                       "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels (jobs/README.md, \"Limits\")");
    stack_.push_back({anchor, nodes_});
    add(m, 1);
  }
  void close() {
    const Open o = stack_.back();
    stack_.pop_back();
    if (o.anchor != YAML::NullAnchor) sizes_[o.anchor] = nodes_ - o.nodes_before;
  }

  const std::string& file_;
  std::vector<Open> stack_;
  std::map<YAML::anchor_t, uint64_t> sizes_;
  uint64_t nodes_ = 0;
};

}  // namespace

YamlField parse_yaml(const std::string& text, const std::string& file) {
  auto source = std::make_shared<const YamlSource>(YamlSource{file, text});
  if (text.size() > kMaxSpecFileBytes)
    throw InputError({file, 0, 0}, "",
                     "is " + std::to_string(text.size()) + " bytes; a YAML file is read up to " +
                         std::to_string(kMaxSpecFileBytes >> 20) + " MiB (jobs/README.md, \"Limits\")");
  try {
    if (const int line = second_document_line(text))
      throw InputError({file, line, 1}, "", "a second YAML document; a file holds one");
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      YamlBounds bounds(file);
      parser.HandleNextDocument(bounds);
    }
    return YamlField(YAML::Load(text), source, "");
  } catch (const YAML::Exception& e) {
    throw InputError(at(file, e.mark), "", "YAML syntax error: " + e.msg);
  }
}

YamlField load_yaml_file(const std::string& path) { return parse_yaml(read_text_file(path), path); }

namespace {
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::optional<std::string> resembles(const std::string& key, const std::vector<std::string>& known) {
  const std::string k = ascii_lower(key);
  for (const std::string& name : known) {
    const std::string n = ascii_lower(name);
    if (k == n) return name;
    if (n.rfind(k + "_", 0) == 0 || k.rfind(n + "_", 0) == 0) return name;
    const size_t shorter = std::min(n.size(), k.size());
    const size_t limit = shorter <= 2 ? 0 : shorter <= 4 ? 1 : 2;
    if (edit_distance(k, n) <= limit) return name;
  }
  return std::nullopt;
}

}  // namespace nefbm
