// A log line's optional fields as the pictures read them (render, replay): a number or a text
// where the line has one of that type, a default where it has not.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace mslsim::tools {

inline double num(const nlohmann::json& j, const char* key, double fallback = 0.0) {
  auto it = j.find(key);
  return (it != j.end() && it->is_number()) ? it->get<double>() : fallback;
}

inline std::string str(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  return (it != j.end() && it->is_string()) ? it->get<std::string>() : std::string();
}

}  // namespace mslsim::tools
