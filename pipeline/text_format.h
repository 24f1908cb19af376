#pragma once
// Sentences and table cells as text: printf-style formatting into a
// std::string, and counted nouns.

#include <string>

namespace nefbm {

// printf-style formatting into a std::string (for CSV rows and sentences).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// "1 material", "3 materials": n and the noun, plural (with an s) unless n is 1.
std::string counted(unsigned long long n, const char* noun);

}  // namespace nefbm
