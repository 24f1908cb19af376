#pragma once
// Numbers in messages: the shortest decimal text that reads back as the same
// double (std::to_chars), e.g. 0.1, 1e+12, 6.793815802745976e-201.

#include <string>

namespace nefbm {

std::string shortest_text(double v);

}  // namespace nefbm
