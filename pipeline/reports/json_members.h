#pragma once
// Members of JSON that report.html reads leniently (manifests, summaries): a
// member that is absent or of the wrong type reads as blank, so that a damaged
// field shows as such rather than hiding the page.

#include <nlohmann/json.hpp>
#include <string>

namespace nefbm {

// A string member's text; "" when absent or not a string.
inline std::string text_of(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

// A number member; 0 when absent or not a number.
inline double number_of(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

// Whether a member is the boolean true.
inline bool true_at(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_boolean() && it->get<bool>();
}

// An array member; an empty array when absent (most of the report convention is optional).
inline const nlohmann::json& member(const nlohmann::json& j, const char* key) {
  static const nlohmann::json none = nlohmann::json::array();
  const auto it = j.find(key);
  return it == j.end() ? none : *it;
}

}  // namespace nefbm
