#include "tools/bench_table.h"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

namespace mslsim::tools {
namespace {

using nlohmann::json;

// Numbers to four significant digits (a benchmark's figures are rough beyond that).
std::string figure(const json& v) {
  if (v.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

void flatten(const json& node, const std::string& path,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (node.is_object()) {
    for (const auto& [k, v] : node.items()) flatten(v, path.empty() ? k : path + "." + k, out);
  } else if (node.is_array()) {
    if (std::all_of(node.begin(), node.end(), [](const json& v) { return v.is_primitive(); })) {
      std::string list;
      for (const auto& v : node) list += (list.empty() ? "" : ", ") + figure(v);
      out.emplace_back(path, "[" + list + "]");
    } else {
      for (std::size_t i = 0; i < node.size(); ++i)
        flatten(node[i], path + "[" + std::to_string(i) + "]", out);
    }
  } else {
    out.emplace_back(path, figure(node));
  }
}

}  // namespace

std::string bench_table(const std::string& part, const json& figures) {
  std::vector<std::pair<std::string, std::string>> rows;
  flatten(figures, "", rows);
  std::size_t width = 0;
  for (const auto& [k, _] : rows) width = std::max(width, k.size());
  std::string text = part + "\n";
  for (const auto& [k, v] : rows)
    text += "  " + k + std::string(width - k.size() + 2, ' ') + v + "\n";
  return text;
}

}  // namespace mslsim::tools
