// The pages of `replay` and `report`: one self-contained HTML file each (docs/design.md §5c), its
// style, markup and scripts taken from tools/web/ (embedded in the binary at build time) and its
// data as JSON in <script id="mslsim-data" type="application/json">. Nothing comes from the
// network.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace mslsim::tools {

// The text of tools/web/NAME; std::logic_error when the build embedded no such file.
std::string_view web_asset(std::string_view name);

struct PageSpec {
  std::string title;
  std::initializer_list<std::string_view> styles;   // tools/web/*.css, in order
  std::string_view body;                            // tools/web/*.html: the body's markup
  std::initializer_list<std::string_view> scripts;  // tools/web/*.js, in order
};

// The page with `data` embedded (every '<' escaped, so no string in it can end the script).
std::string html_page(const PageSpec& spec, const nlohmann::json& data);

// Writes `text` to `path` through a temporary beside it, so that a failed write leaves an older
// file as it was. InputError naming the path when it cannot be written.
void write_text_file(const std::string& path, const std::string& text,
                     const std::string& option = "-o");

}  // namespace mslsim::tools
