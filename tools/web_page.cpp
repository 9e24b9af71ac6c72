#include "tools/web_page.h"
#include "tools/output_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "matches/config/config.h"
#include "tools/web_assets.h"

namespace mslsim::tools {

std::string_view web_asset(std::string_view name) {
  for (const auto& a : web_assets())
    if (a.name == name) return a.text;
  throw std::logic_error("web asset '" + std::string(name) + "' was not embedded (tools/web/)");
}

std::string html_page(const PageSpec& spec, const nlohmann::json& data) {
  const std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(json.size() + json.size() / 64);
  for (char c : json) {
    if (c == '<')
      escaped += "\\u003c";  // only inside strings: JSON itself has no '<'
    else
      escaped += c;
  }
  std::string title;
  for (char c : spec.title)
    title += c == '<' ? std::string("&lt;") : c == '&' ? std::string("&amp;") : std::string(1, c);
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      title + "</title>\n<style>\n";
  for (auto name : spec.styles) page += std::string(web_asset(name)) + "\n";
  page += "</style>\n</head>\n<body>\n" + std::string(web_asset(spec.body)) +
          "\n<script id=\"mslsim-data\" type=\"application/json\">" + escaped +
          "</script>\n<script>\n";
  for (auto name : spec.scripts) page += std::string(web_asset(name)) + "\n";
  page += "</script>\n</body>\n</html>\n";
  return page;
}

void write_text_file(const std::string& path, const std::string& text, const std::string& option) {
  write_output_file(path, text, option);
}

}  // namespace mslsim::tools
