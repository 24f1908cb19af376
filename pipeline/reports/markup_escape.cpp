#include "reports/markup_escape.h"

#include "reports/utf8_text.h"

namespace nefbm {

namespace {

// The rules both languages share, with their one difference: HTML 4 has no &apos;.
std::string escape(std::string_view s, const char* apostrophe, bool controls_to_space) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += apostrophe; break;
      default: out += controls_to_space && static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    }
  }
  return out;
}

}  // namespace

std::string xml_escape(std::string_view text) { return escape(valid_utf8(text), "&apos;", true); }

std::string html_escape(std::string_view text) { return escape(text, "&#39;", false); }

std::string url_path(std::string_view path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '_' || c == '.' || c == '~' || c == '/';
    if (plain) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace nefbm
