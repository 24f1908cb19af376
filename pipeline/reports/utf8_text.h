#pragma once
// UTF-8 text from files and names made safe to draw: SVG text, cairo labels.

#include <cstddef>
#include <string>
#include <string_view>

namespace nefbm {

// `text` as valid UTF-8: each byte that neither starts nor continues a
// well-formed sequence becomes U+FFFD. Overlong forms, surrogates and code
// points past U+10FFFF are not well-formed.
std::string valid_utf8(std::string_view text);

// The bytes of `text` that are not continuation bytes (10xxxxxx): its code
// points, where it is valid UTF-8.
size_t code_point_count(std::string_view text);

// Drops the last code point of valid UTF-8: its continuation bytes, then its first.
void pop_code_point(std::string& text);

}  // namespace nefbm
