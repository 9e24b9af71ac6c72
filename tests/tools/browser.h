// Headless Chromium for the browser tests (ctest label `browser`): loads a page from disk, waits
// for its scripts (virtual time), and hands back the DOM after them, the screenshot and the
// browser's log. No download: Debian's chromium package, or MSLSIM_CHROMIUM naming a binary.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "tests/tools/cli_runner.h"

namespace mslsim::testing {

// The browser binary, or empty when none is installed.
inline std::string find_chromium() {
  if (const char* env = std::getenv("MSLSIM_CHROMIUM"); env && *env) return env;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    for (const char* name : {"chromium", "chromium-browser"}) {
      const std::filesystem::path p = std::filesystem::path(dirs.substr(start, end - start)) / name;
      if (!p.empty() && std::filesystem::exists(p)) return p.string();
    }
    start = end + 1;
  }
  return {};
}

// Outside CI a machine without a browser skips (ctest reports it as skipped); CI installs
// chromium (.ci/run), so there its absence is a failure.
#define MSLSIM_REQUIRE_CHROMIUM(binary)                                                           \
  const std::string binary = ::mslsim::testing::find_chromium();                                  \
  if (binary.empty()) {                                                                           \
    if (std::getenv("CI"))                                                                        \
      FAIL() << "chromium is not installed, and CI must run the browser tests";                   \
    GTEST_SKIP() << "chromium is not installed (apt-get install chromium): browser test skipped"; \
  }

struct PageLoad {
  int exit_code = -1;
  std::string dom;         // the document after its scripts ran (--dump-dom)
  std::string log;         // the browser's log, console messages included
  std::string screenshot;  // PNG path
  std::string body_attributes;

  bool has_attribute(const std::string& a) const {
    return body_attributes.find(a) != std::string::npos;
  }
  // Script errors the page caught (data-error) or the console reported (uncaught ones).
  std::string script_errors() const {
    std::string out;
    const std::regex error(R"re(data-error="([^"]*)")re");
    std::smatch m;
    if (std::regex_search(body_attributes, m, error)) out += "data-error: " + m[1].str() + "\n";
    std::size_t at = 0;
    while ((at = log.find("Uncaught", at)) != std::string::npos) {
      out += log.substr(at, log.find('\n', at) - at) + "\n";
      ++at;
    }
    return out;
  }
  // The text of the element with this id (HTML entities of text nodes undone).
  std::string element_text(const std::string& id) const {
    const std::size_t open = dom.find("id=\"" + id + "\"");
    if (open == std::string::npos) return {};
    const std::size_t start = dom.find('>', open) + 1, end = dom.find("</", start);
    std::string s = dom.substr(start, end - start);
    for (const auto& [entity, c] : {std::pair<std::string, std::string>{"&lt;", "<"},
                                    {"&gt;", ">"},
                                    {"&quot;", "\""},
                                    {"&amp;", "&"}})
      for (std::size_t k = 0; (k = s.find(entity, k)) != std::string::npos; k += c.size())
        s.replace(k, entity.size(), c);
    return s;
  }
};

// Loads file://PATH#FRAGMENT in a fresh profile, at a device scale of 1 (CSS pixels are the
// screenshot's pixels), with every network host unresolvable: a page that needed the network
// would show it. `tag` names the files kept beside the test's other outputs.
inline PageLoad load_page(const std::string& chromium, const std::string& html,
                          const std::string& fragment, const std::string& tag, int width = 1400,
                          int height = 1000) {
  PageLoad r;
  const std::string profile = tmp_path("chromium-profile-" + tag);
  std::filesystem::remove_all(profile);
  r.screenshot = tmp_path(tag + ".png");
  std::filesystem::remove(r.screenshot);
  const std::string dom = tmp_path(tag + ".dom.html"), log = tmp_path(tag + ".browser.log");
  const std::string url = "file://" + std::filesystem::absolute(html).string() +
                          (fragment.empty() ? "" : "#" + fragment);
  const std::string cmd =
      "timeout 120 '" + chromium +
      "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --host-resolver-rules='MAP * ~NOTFOUND' --user-data-dir='" +
      profile +
      "' --force-device-scale-factor=1 --hide-scrollbars --window-size=" + std::to_string(width) +
      "," + std::to_string(height) +
      " --virtual-time-budget=5000 --enable-logging=stderr --v=0 --dump-dom --screenshot='" +
      r.screenshot + "' '" + url + "' >'" + dom + "' 2>'" + log + "' </dev/null";
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.dom = slurp(dom);
  r.log = slurp(log);
  std::filesystem::remove_all(profile);
  const std::regex body(R"(<body([^>]*)>)");
  std::smatch m;
  if (std::regex_search(r.dom, m, body)) r.body_attributes = m[1].str();
  return r;
}

}  // namespace mslsim::testing
