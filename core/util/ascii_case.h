#pragma once
// Letter case of ASCII text, whatever the locale: keys, file extensions, anchors.

#include <string>

namespace nefbm {

// `s` with A-Z as a-z; every other byte (UTF-8 included) unchanged.
inline std::string ascii_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

}  // namespace nefbm
