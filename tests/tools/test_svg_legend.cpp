// The render's legend (tools/svg_legend.h) at every allowed --scale (5 to 400 px/m, tools/
// cmd_render.cpp), for a match log and a corner log, long team names included: every entry's box
// lies inside the SVG's viewBox (to the rounding of its printed numbers), no two boxes overlap,
// and each text line fits in its box by an independent estimate of its width (0.62 em per
// character, DejaVu Sans' mean advance).
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "matches/config/team_file.h"
#include "matches/match/match_log.h"
#include "tools/svg_legend.h"
#include "tools/svg_render.h"

namespace mslsim::tools {
namespace {

using nlohmann::json;

struct Rect {
  double u, v, w, h;
};

std::string write_log(const std::string& name, const json& teams, const json& extra) {
  const std::string path = std::string(MSLSIM_TEST_TMPDIR) + "/legend_" + name;
  MatchLogWriter w(path, 3, Config::defaults(), kFieldMsl2024, teams, extra);
  w.frame({{"t", 12.5},
           {"play_mode", "play"},
           {"ball", {{"x", 0.5}, {"y", 9.0}, {"z", 0.0}, {"vx", 0.0}, {"vy", 0.0}, {"vz", 0.0}}},
           {"robots", json::array({{{"team", "home"},
                                    {"id", 2},
                                    {"x", 0.0},
                                    {"y", 8.0},
                                    {"theta", 1.0},
                                    {"role", "attacker_main"},
                                    {"action", "push_dynamic"},
                                    {"has_ball", false}}})}});
  w.summary({{"score", {{"home", 0}, {"away", 0}}}});
  return path;
}

json teams(const std::string& home, const std::string& away) {
  return {{"home", {{"name", home}, {"origin", home}, {"config_hash", "0"}}},
          {"away", {{"name", away}, {"origin", away}, {"config_hash", "0"}}}};
}

std::size_t code_points(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

std::string unescape(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
    for (std::size_t p; (p = s.find(from)) != std::string::npos;) s.replace(p, from.size(), to);
  return s;
}

void check_legend(const std::string& svg, double scale, const std::string& what) {
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex(R"re(viewBox="0 0 ([0-9.]+) ([0-9.]+)")re")))
      << what;
  const double width = std::stod(m[1]), height = std::stod(m[2]);
  const std::regex item(
      R"re(<g class="legend-item" data-box="([-0-9.]+) ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)">(.*?)</g>)re");
  const std::regex text(
      R"re(<text x="([-0-9.]+)" y="([-0-9.]+)" font-size="([0-9.]+)"[^>]*>([^<]*)</text>)re");
  std::vector<Rect> boxes;
  for (std::sregex_iterator it(svg.begin(), svg.end(), item), end; it != end; ++it) {
    const Rect r{std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]),
                 std::stod((*it)[4])};
    const std::string tag =
        what + " at --scale " + std::to_string(scale) + ", entry " + std::to_string(boxes.size());
    EXPECT_GE(r.u, 0.0) << tag;
    EXPECT_GE(r.v, 0.0) << tag;
    EXPECT_LE(r.u + r.w, width + 0.03) << tag;
    EXPECT_LE(r.v + r.h, height + 0.03) << tag;
    const std::string inner = (*it)[5];
    for (std::sregex_iterator t(inner.begin(), inner.end(), text); t != end; ++t) {
      const double x = std::stod((*t)[1]), y = std::stod((*t)[2]), fs = std::stod((*t)[3]);
      const double line_w = 0.62 * fs * static_cast<double>(code_points(unescape((*t)[4])));
      EXPECT_LE(x + line_w, r.u + r.w + 0.03) << tag << ": '" << (*t)[4] << "' runs out of its box";
      EXPECT_LE(x + line_w, width + 0.03) << tag << ": '" << (*t)[4] << "' is clipped";
      EXPECT_GE(y - fs, r.v - 0.03) << tag;
      EXPECT_LE(y + 0.25 * fs, r.v + r.h + 0.03) << tag << ": a descender below the box";
    }
    boxes.push_back(r);
  }
  ASSERT_EQ(boxes.size(), 5u) << what;  // both teams, the score, the time, the key to the labels
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const Rect &a = boxes[i], &b = boxes[j];
      const bool apart =
          a.u + a.w <= b.u || b.u + b.w <= a.u || a.v + a.h <= b.v || b.v + b.h <= a.v;
      EXPECT_TRUE(apart) << what << " at --scale " << scale << ": entries " << i << " and " << j
                         << " overlap";
    }
}

TEST(SvgLegend, InsideThePictureAndApartAtEveryScale) {
  const std::string variant =
      "thesis2013[agents.push.ranking.dist.lambda_max=0.5,agents.skill_selector.weights.push=1.25]";
  const std::vector<std::pair<std::string, std::string>> logs = {
      {"match log", write_log("match.log", teams("thesis2013", "heading_prediction"), nullptr)},
      {"corner log",
       write_log(
           "corner.log", teams("thesis2013", "thesis2013"),
           {{"episode", 217}, {"strategy", "handle"}, {"situation", {{"receiver_dist", 3.0}}}})},
      {"match log of long variant names",
       write_log("variants.log", teams(variant, variant + "x"), nullptr)}};
  for (const auto& [what, path] : logs) {
    std::vector<double> scales;
    for (int s = 5; s <= 400; ++s) scales.push_back(s);
    for (double s : {5.5, 12.3, 19.9, 20.1, 33.3}) scales.push_back(s);
    for (double scale : scales) {
      MatchLogReader log(path);
      const SvgScene scene = scene_at(log, 100.0);
      check_legend(render_frame_svg(scene, {.pixels_per_metre = scale, .labels = true}), scale,
                   what);
      if (::testing::Test::HasFailure()) return;  // one scale's report is enough
    }
  }
}

LegendEntry plain(const std::string& text) { return {text, 10.0, "white", false, ""}; }

// The layout wraps words onto lines and rows, and a word wider than the picture is cut.
TEST(SvgLegend, WrapsAndCutsToTheWidth) {
  const LegendLayout wide = layout_legend({plain("a b"), plain("c d")}, 1000);
  ASSERT_EQ(wide.entries.size(), 2u);
  EXPECT_EQ(wide.entries[0].lines, (std::vector<std::string>{"a b"}));
  EXPECT_DOUBLE_EQ(wide.entries[0].box.v, wide.entries[1].box.v);  // one row
  const LegendLayout narrow =
      layout_legend({plain("aaaa bbbb"), plain("cccc")}, 8 + 8 + 0.64 * 10 * 4);
  EXPECT_EQ(narrow.entries[0].lines, (std::vector<std::string>{"aaaa", "bbbb"}));
  EXPECT_GT(narrow.entries[1].box.v, narrow.entries[0].box.v);  // a row of its own
  const LegendLayout cut = layout_legend({plain(std::string(200, 'x'))}, 100);
  EXPECT_GT(cut.entries[0].lines.size(), 1u);
  for (const auto& line : cut.entries[0].lines)
    EXPECT_LE(legend_text_width(line, cut.entries[0].font_px), 100 - 16 + 1e-9);
}

}  // namespace
}  // namespace mslsim::tools
