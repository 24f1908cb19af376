#include "json_file.h"

#include <filesystem>

#include "util/error.h"

namespace nefbm {

namespace {

// The 1-based line of the top-level key `key` in a JSON object's text, 0 when
// it is not there. Strings are skipped whole (escapes included), so a key
// spelled inside a value or a nested object is not taken for it.
int line_of_key(const std::string& text, const std::string& key) {
  int line = 1, depth = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == '{' || c == '[') ++depth;
    if (c == '}' || c == ']') --depth;
    if (c != '"') continue;
    std::string s;
    size_t j = i + 1;
    for (; j < text.size() && text[j] != '"'; ++j) {
      if (text[j] == '\\') ++j;
      else s += text[j];
    }
    size_t k = j + 1;
    while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\r' || text[k] == '\n')) ++k;
    if (depth == 1 && s == key && k < text.size() && text[k] == ':') return line;
    i = j;  // a string holds no newline a JSON writer leaves unescaped
  }
  return 0;
}

const char* type_name(const nlohmann::json& v) {
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

}  // namespace

std::optional<JsonFile> JsonFile::read(const std::string& path, size_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec)) || ec) return std::nullopt;
  return JsonFile(path, read_text_file(path, max_bytes));
}

JsonFile::JsonFile(const std::string& path, const std::string& text) : path_(path), text_(text) {
  root_ = nlohmann::json::parse(text_, nullptr, false);
  if (root_.is_discarded() || !root_.is_object())
    throw InputError({path_, 0, 0}, std::filesystem::path(path_).filename().string(), "not a JSON object");
}

void JsonFile::fail(const std::string& key, const std::string& field, const std::string& message) const {
  throw InputError({path_, line_of_key(text_, key), 0}, field, message);
}

const nlohmann::json& JsonFile::field(const std::string& key) const {
  const auto it = root_.find(key);
  if (it == root_.end()) fail(key, key, "missing");
  return *it;
}

std::string JsonFile::string(const std::string& key) const {
  const nlohmann::json& v = field(key);
  if (!v.is_string()) fail(key, key, std::string("expected a string, got ") + type_name(v));
  return v.get<std::string>();
}

std::string JsonFile::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

bool JsonFile::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const nlohmann::json& v = field(key);
  if (!v.is_boolean()) fail(key, key, std::string("expected true or false, got ") + type_name(v));
  return v.get<bool>();
}

int64_t JsonFile::integer(const std::string& key, int64_t lo, int64_t hi) const {
  const nlohmann::json& v = field(key);
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!v.is_number_integer()) fail(key, key, "expected an integer in " + range + ", got " + type_name(v) + " " + v.dump());
  bool in_range;  // an unsigned value past int64's range would read as a negative one through get<int64_t>
  if (v.is_number_unsigned()) {
    const uint64_t u = v.get<uint64_t>();
    in_range = hi >= 0 && u <= static_cast<uint64_t>(hi) && (lo <= 0 || u >= static_cast<uint64_t>(lo));
  } else {
    const int64_t i = v.get<int64_t>();
    in_range = i >= lo && i <= hi;
  }
  if (!in_range) fail(key, key, "must lie in " + range + ", got " + v.dump());
  return v.get<int64_t>();
}

int64_t JsonFile::integer(const std::string& key, int64_t lo, int64_t hi, int64_t fallback) const {
  return has(key) ? integer(key, lo, hi) : fallback;
}

const nlohmann::json& JsonFile::array(const std::string& key) const {
  const nlohmann::json& v = field(key);
  if (!v.is_array()) fail(key, key, std::string("expected an array, got ") + type_name(v));
  for (size_t i = 0; i < v.size(); ++i)
    if (!v[i].is_object())
      fail(key, key + "[" + std::to_string(i) + "]", std::string("expected an object, got ") + type_name(v[i]));
  return v;
}

std::string JsonFile::string_in(const nlohmann::json& object, const std::string& key, const std::string& field,
                                const std::string& fallback) const {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  const std::string top = field.substr(0, field.find_first_of(".["));
  if (!it->is_string()) fail(top, field, std::string("expected a string, got ") + type_name(*it));
  return it->get<std::string>();
}

}  // namespace nefbm
