#include "tools/corner_options.h"

#include <algorithm>
#include <stdexcept>

#include "matches/config/config.h"
#include "matches/corners/corner_logs.h"

namespace mslsim::tools {

std::vector<agents::CornerStrategy> parse_corner_strategies(const std::vector<std::string>& names) {
  std::vector<agents::CornerStrategy> out;
  for (const auto& s : names) {
    if (s == "push")
      out.push_back(agents::CornerStrategy::Push);
    else if (s == "handle")
      out.push_back(agents::CornerStrategy::Handle);
    else if (s == "auto")
      out.push_back(agents::CornerStrategy::Auto);
    else
      throw InputError("--strategy: unknown strategy '" + s + "' (expected push, handle, auto)");
    if (std::count(out.begin(), out.end(), out.back()) > 1)
      throw InputError("--strategy: '" + s + "' given twice");
  }
  return out;
}

void set_log_options(CornerRequest& request, bool gzip, const std::string& only) {
  if ((gzip || !only.empty()) && !request.log_dir)
    throw InputError(std::string(gzip ? "--log-gz" : "--log-only") +
                     " needs --log-dir DIR (the logs it applies to)");
  request.log_gzip = gzip;
  if (!only.empty()) request.log_only = parse_corner_log_filter(only);
}

void add_draws_option(CLI::App& cmd, int& draws) {
  cmd.add_option("--draws", draws,
                 "noise draws of every situation: draw d of episode k is episode k with "
                 "corner.noise_draw=d")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t a = 0, b = 0;
    const int k = std::stoi(text.substr(0, slash), &a);
    const int n = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1 || n < 1 || k < 1 || k > n)
      throw std::invalid_argument("range");
    return {k, n};
  } catch (const std::exception&) {
    throw InputError("--shard '" + text + "': expected K/N with 1 <= K <= N");
  }
}

}  // namespace mslsim::tools
