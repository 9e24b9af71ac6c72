#include "tools/grid_options.h"

#include "matches/config/config.h"

namespace mslsim::tools {

GridParam parse_grid_param(const std::string& text, const std::string& flag) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError(flag + " '" + text + "': expected key=v1,v2,...");
  GridParam p{text.substr(0, eq), {}};
  std::size_t start = eq + 1;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string v =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      p.values.push_back(Config::parse_value(p.key, v, flag));
    } catch (const InputError& e) {
      throw InputError(flag + " '" + text + "': " + e.what());
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return p;
}

}  // namespace mslsim::tools
