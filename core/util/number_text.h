#pragma once
// Numbers as text: the shortest decimal text that reads back as the same
// double (std::to_chars), e.g. 0.1, 1e+12, 6.793815802745976e-201, for
// messages; and a token of input read as a number.

#include <optional>
#include <string>
#include <string_view>

namespace nefbm {

std::string shortest_text(double v);

// The whole of `token` as a decimal number (an optional leading '+', then
// what std::from_chars reads, nothing after it); nullopt when it is not one.
// "inf" and "nan" read as such, a number beyond double range as +-inf
// (callers that need a finite value check std::isfinite), and one too small
// to hold (1e-400) as nullopt.
std::optional<double> parse_number(std::string_view token);

}  // namespace nefbm
