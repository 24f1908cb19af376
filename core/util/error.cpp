#include "util/error.h"

namespace nefbm {

std::string FileLocation::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.push_back(':');
    s.append(std::to_string(line));
    if (column > 0) {
      s.push_back(':');
      s.append(std::to_string(column));
    }
  }
  return s;
}

std::string excerpt(const std::string& text) {
  if (text.size() <= kMaxExcerptBytes) return text;
  size_t n = kMaxExcerptBytes;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;  // not inside a UTF-8 character
  return text.substr(0, n) + "...";
}

namespace {
// A control character (a NUL, an escape sequence) in a name or value quoted
// from the input would cut the message short or drive the terminal: each is
// shown as \xNN instead.
std::string printable(const std::string& text) {
  static const char* const hex = "0123456789abcdef";
  std::string s;
  s.reserve(text.size());
  for (const char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (b >= 0x20 && b != 0x7f) {
      s.push_back(c);
      continue;
    }
    s += "\\x";
    s.push_back(hex[b >> 4]);
    s.push_back(hex[b & 15]);
  }
  return s;
}

std::string compose(const FileLocation& loc, const std::string& field, const std::string& message) {
  std::string s = loc.str() + ": ";
  // A field is a dotted path of keys, each an excerpt: longer is a key quoted whole by mistake.
  if (!field.empty()) s += (field.size() > 4 * kMaxExcerptBytes ? field.substr(0, 4 * kMaxExcerptBytes) + "..." : field) + ": ";
  return printable(s + message);
}
}  // namespace

InputError::InputError(FileLocation location, std::string field, const std::string& message)
    : std::runtime_error(compose(location, field, message)),
      location_(std::move(location)),
      field_(std::move(field)),
      message_(message) {}

}  // namespace nefbm
