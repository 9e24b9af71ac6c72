// The replay and report pages in headless Chromium, opened from disk as a user opens them: no
// script error, data-ready set, a picture that is not blank, seeking that changes it, robots
// drawn where the log puts them, and reports that show the result's own figures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "matches/config/default_team.h"
#include "matches/match/log_file.h"
#include "matches/match/match_log.h"
#include "tests/tools/browser.h"
#include "tests/tools/png_image.h"

namespace mslsim::testing {
namespace {

using nlohmann::json;

// The documented view (docs/viewing.md, docs/design.md §5c): the field's length across the screen,
// global +y to the right and +x down, one scale; the page reports its scale and the pixel of
// the world origin. Written out here on its own, not taken from the code under test.
struct Pixel {
  double u, v;
};
Pixel expected_pixel(const json& drawn, double x, double y) {
  const double ppm = drawn["ppm"], ou = drawn["origin"][0], ov = drawn["origin"][1];
  return {ou + ppm * y, ov + ppm * x};
}

constexpr const char* kHome = "#1f5fd6";
constexpr const char* kAway = "#d62f8c";

std::array<int, 3> hex(const std::string& c) {
  return {std::stoi(c.substr(1, 2), nullptr, 16), std::stoi(c.substr(3, 2), nullptr, 16),
          std::stoi(c.substr(5, 2), nullptr, 16)};
}
double colour_distance(std::array<std::uint8_t, 3> a, std::array<int, 3> b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

void expect_loaded(const PageLoad& p) {
  EXPECT_EQ(p.exit_code, 0) << p.log.substr(0, 2000);
  EXPECT_TRUE(p.has_attribute("data-ready=\"1\"")) << "body: " << p.body_attributes << "\n"
                                                   << p.script_errors();
  EXPECT_EQ(p.script_errors(), "");
}

// Not blank: many colours, none covering more than `max_share` of the picture (a report's
// background covers most of a tall page).
void expect_not_blank(const PngImage& img, double max_share = 0.6) {
  ASSERT_GT(img.width, 100);
  std::map<std::array<std::uint8_t, 3>, int> counts;
  for (const auto& c : img.rgb) ++counts[c];
  int most = 0;
  for (const auto& [c, n] : counts) most = std::max(most, n);
  EXPECT_GT(counts.size(), 200u);
  EXPECT_LT(most, max_share * static_cast<double>(img.rgb.size()));
}

std::string make_match_log(const std::string& name) {
  const std::string log = tmp_path(name);
  const auto r = run_mslsim("match --half-duration 15 --seed 2 --log " + log + " --json " +
                            tmp_path(name + ".json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return log;
}

const json& frame_near(const MatchLog& log, double t) {
  return *std::min_element(log.frames.begin(), log.frames.end(), [&](const json& a, const json& b) {
    return std::abs(a["t"].get<double>() - t) < std::abs(b["t"].get<double>() - t);
  });
}

std::string time_fragment(double t) {
  char s[32];
  std::snprintf(s, sizeof s, "t=%.3f", t);
  return s;
}

// Every robot and the ball of the log's frame where the page drew them, each robot's front face
// towards its heading, and each robot's housing in its team's colour on the screenshot.
void expect_frame_drawn(const json& frame, const json& drawn, const PngImage& img) {
  ASSERT_TRUE(drawn.contains("robots")) << drawn.dump().substr(0, 300);
  EXPECT_NEAR(drawn["t"].get<double>(), frame["t"].get<double>(), 1e-6);
  EXPECT_EQ(drawn["alpha"].get<double>(), 0.0) << "a frame's own time shows that frame";
  std::map<std::pair<std::string, int>, json> by_robot;
  for (const auto& r : drawn["robots"]) by_robot[{r["team"], r["id"]}] = r;
  ASSERT_EQ(by_robot.size(), frame["robots"].size());
  const double ppm = drawn["ppm"];
  const double tolerance = 0.5;  // px: the page keeps positions to 5 mm, well under a pixel
  int coloured = 0;
  std::string seen;  // the colours sampled, for the message
  for (const auto& r : frame["robots"]) {
    const json& d = by_robot.at({r["team"], r["id"]});
    const double x = r["x"], y = r["y"], theta = r["theta"];
    const Pixel c = expected_pixel(drawn, x, y);
    EXPECT_NEAR(d["u"].get<double>(), c.u, tolerance) << r.dump();
    EXPECT_NEAR(d["v"].get<double>(), c.v, tolerance) << r.dump();
    const Pixel m = expected_pixel(drawn, x + 0.258 * std::cos(theta),
                                   y + 0.258 * std::sin(theta));  // the mouth
    EXPECT_NEAR(d["mouth"][0].get<double>(), m.u, tolerance + 0.001 * ppm) << r.dump();
    EXPECT_NEAR(d["mouth"][1].get<double>(), m.v, tolerance + 0.001 * ppm) << r.dump();
    // A point inside the housing's back corner (robot frame (-0.2, 0.12), 0.06 m inside its
    // outline and 0.233 m from the centre, beyond the id's 0.17 x 0.28 m): the team's colour.
    const double bx = -0.2, by = 0.12;
    const Pixel back = expected_pixel(drawn, x + std::cos(theta) * bx - std::sin(theta) * by,
                                      y + std::sin(theta) * bx + std::cos(theta) * by);
    const int px = static_cast<int>(std::lround(back.u + drawn["canvas"]["left"].get<double>()));
    const int py = static_cast<int>(std::lround(back.v + drawn["canvas"]["top"].get<double>()));
    if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
    const auto rgb = img.at(px, py);
    seen += r["team"].get<std::string>() + " " + std::to_string(r["id"].get<int>()) + " at (" +
            std::to_string(px) + ", " + std::to_string(py) + "): " + std::to_string(rgb[0]) + "," +
            std::to_string(rgb[1]) + "," + std::to_string(rgb[2]) + "\n";
    if (colour_distance(rgb, hex(r["team"] == "home" ? kHome : kAway)) < 40) ++coloured;
  }
  EXPECT_GE(coloured, static_cast<int>(0.8 * static_cast<double>(frame["robots"].size()))) << seen;
  const Pixel b = expected_pixel(drawn, frame["ball"]["x"], frame["ball"]["y"]);
  EXPECT_NEAR(drawn["ball"]["u"].get<double>(), b.u, tolerance);
  EXPECT_NEAR(drawn["ball"]["v"].get<double>(), b.v, tolerance);
  // Labels: inside the canvas, apart from each other and off every housing (circumradius 0.3 m).
  const auto& labels = drawn["labels"];
  const double w = drawn["canvas"]["width"], h = drawn["canvas"]["height"];
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const auto a = labels[i]["box"].get<std::vector<double>>();
    EXPECT_GE(a[0], 0.0);
    EXPECT_GE(a[1], 0.0);
    EXPECT_LE(a[0] + a[2], w);
    EXPECT_LE(a[1] + a[3], h);
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      const auto o = labels[j]["box"].get<std::vector<double>>();
      EXPECT_FALSE(a[0] < o[0] + o[2] && o[0] < a[0] + a[2] && a[1] < o[1] + o[3] &&
                   o[1] < a[1] + a[3])
          << labels[i].dump() << " overlaps " << labels[j].dump();
    }
    for (const auto& r : frame["robots"]) {
      const Pixel c = expected_pixel(drawn, r["x"], r["y"]);
      const double nu = std::clamp(c.u, a[0], a[0] + a[2]), nv = std::clamp(c.v, a[1], a[1] + a[3]);
      EXPECT_GT(std::hypot(nu - c.u, nv - c.v), 0.3 * ppm - 0.5)
          << labels[i].dump() << " covers " << r.dump();
    }
  }
  EXPECT_GE(labels.size(), frame["robots"].size() / 2) << "most labels find a place";
}

TEST(Browser, ReplayDrawsTheLogsFramesAndSeekingChangesThePicture) {
  MSLSIM_REQUIRE_CHROMIUM(chromium);
  const std::string log_path = make_match_log("browser_match.log"),
                    html = tmp_path("browser_match.html");
  auto r = run_mslsim("replay " + log_path + " -o " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Self-contained: no address outside the page but the SVG namespace.
  const std::string page = slurp(html);
  std::string stripped = page;
  for (std::size_t k; (k = stripped.find("http://www.w3.org/2000/svg")) != std::string::npos;)
    stripped.erase(k, 26);
  EXPECT_EQ(stripped.find("http://"), std::string::npos);
  EXPECT_EQ(stripped.find("https://"), std::string::npos);

  const MatchLog log = read_match_log(log_path);
  const json& early = frame_near(log, 9.0);
  const json& later = frame_near(log, 21.0);
  const PageLoad a = load_page(chromium, html, time_fragment(early["t"]), "browser_replay_a");
  const PageLoad b =
      load_page(chromium, html, time_fragment(later["t"]) + "&robot=home:2", "browser_replay_b");
  expect_loaded(a);
  expect_loaded(b);
  const PngImage ia = read_png(a.screenshot), ib = read_png(b.screenshot);
  expect_not_blank(ia);
  const json da = json::parse(a.element_text("mslsim-drawn")),
             db = json::parse(b.element_text("mslsim-drawn"));
  expect_frame_drawn(early, da, ia);
  expect_frame_drawn(later, db, ib);
  // Seeking changed the picture: many pixels of the field differ.
  ASSERT_EQ(ia.width, ib.width);
  int changed = 0;
  for (std::size_t k = 0; k < ia.rgb.size(); ++k) changed += ia.rgb[k] != ib.rgb[k];
  EXPECT_GT(changed, 2000);
  // The selected robot's decisions are listed under its team's name (the log header's; both
  // sides play the default team here).
  const std::size_t panel = b.dom.find("id=\"robot-panel\""),
                    events = b.dom.find("id=\"events-panel\"");
  ASSERT_LT(panel, events);
  EXPECT_NE(b.dom.substr(panel, events - panel).find(std::string(kDefaultTeam) + " 2"),
            std::string::npos)
      << b.dom.substr(panel, 400);
}

TEST(Browser, GzipCornerLogReplays) {
  MSLSIM_REQUIRE_CHROMIUM(chromium);
  const std::string dir = tmp_path("browser_corner_logs");
  auto r = run_mslsim("corners --episodes 1 --strategy push --threads 1 --quiet --log-dir " + dir +
                      " --json " + dir + ".json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string plain = dir + "/corner_0_push.log", packed = tmp_path("browser_corner.log.gz");
  {
    LogLineReader in(plain);
    LogLineWriter out(packed);
    std::string line;
    while (in.next(line)) out.write_line(line);
    out.close();
  }
  const std::string html = tmp_path("browser_corner.html");
  r = run_mslsim("replay " + packed + " -o " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MatchLog log = read_match_log(plain);
  const json& frame = frame_near(log, 1.5);
  const PageLoad p = load_page(chromium, html, time_fragment(frame["t"]), "browser_corner");
  expect_loaded(p);
  const PngImage img = read_png(p.screenshot);
  expect_not_blank(img);
  expect_frame_drawn(frame, json::parse(p.element_text("mslsim-drawn")), img);
}

// The fields mslsim.log/2 adds to logs (docs/design.md §5c, docs/logs.md), as a real corner log has
// them, gzip: the header's version, teams, episode, strategy and situation; the push_plan, the
// impact with its velocity vectors, the push touch, the goal with its crossing point and the
// closing outcome. The page draws the plan where the view puts its POI and target, and names the
// rest.
TEST(Browser, ReplayDrawsTheNewerLogFields) {
  MSLSIM_REQUIRE_CHROMIUM(chromium);
  const std::string dir = tmp_path("browser_newer_logs");
  std::filesystem::remove_all(dir);
  // Seed 1's episode 1 is a push that scores.
  auto r = run_mslsim(
      "corners --episodes 2 --seed 1 --strategy push --threads 1 --quiet --log-gz --log-dir " +
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string path = dir + "/corner_1_push.log.gz";
  const MatchLog log = read_match_log(path);
  json plan, impact, outcome, goal;
  for (const auto& e : log.events) {
    if (e["kind"] == "push_plan" && plan.is_null()) plan = e;
    if (e["kind"] == "impact" && e["how"] == "push") impact = e;
    if (e["kind"] == "outcome") outcome = e;
    if (e["kind"] == "goal") goal = e;
  }
  ASSERT_FALSE(plan.is_null());
  ASSERT_FALSE(impact.is_null()) << "the push met the ball";
  ASSERT_EQ(outcome["outcome"], "goal");
  ASSERT_TRUE(goal.is_object());
  const std::string html = tmp_path("browser_newer.html");
  r = run_mslsim("replay " + path + " -o " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json& frame = frame_near(log, plan["t"].get<double>() + 0.1);
  const PageLoad p = load_page(chromium, html, time_fragment(frame["t"]), "browser_newer");
  expect_loaded(p);
  const json drawn = json::parse(p.element_text("mslsim-drawn"));
  ASSERT_EQ(drawn["plans"].size(), 1u);
  const Pixel at = expected_pixel(drawn, plan["poi"][0], plan["poi"][1]);
  const Pixel to = expected_pixel(drawn, plan["target"][0], plan["target"][1]);
  // Within the page's packing of positions (to 5 mm), as the robots above.
  EXPECT_NEAR(drawn["plans"][0]["poi"][0].get<double>(), at.u, 0.5);
  EXPECT_NEAR(drawn["plans"][0]["poi"][1].get<double>(), at.v, 0.5);
  EXPECT_NEAR(drawn["plans"][0]["target"][0].get<double>(), to.u, 0.5);
  EXPECT_NEAR(drawn["plans"][0]["target"][1].get<double>(), to.v, 0.5);
  const auto speed = [](const json& v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.2f", std::hypot(v[0].get<double>(), v[1].get<double>()));
    return std::string(s);
  };
  const json& h = log.header;
  const std::string side = h["situation"]["side"];
  const std::string impact_text = "impact home " + impact["id"].dump() + " face " +
                                  impact["face"].dump() + " " + speed(impact["v_in"]) + " → " +
                                  speed(impact["v_out"]) + " m/s";
  for (const std::string& text :
       {h["teams"]["home"]["name"].get<std::string>() + " v " +
            h["teams"]["away"]["name"].get<std::string>(),
        std::string("corner episode 1"), std::string("strategy push"), "corner " + side,
        "mslsim " + h["version"].get<std::string>(), impact_text,
        "push plan home " + plan["id"].dump() + " (" + plan["action"].get<std::string>() + ")",
        "GOAL home by home " + goal["scorer"]["id"].dump(), std::string("outcome: goal")})
    EXPECT_NE(p.dom.find(text), std::string::npos) << text;
}

std::string percent(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f%%", 100 * v);
  return s;
}

TEST(Browser, CornersReportShowsTheResultsOwnFigures) {
  MSLSIM_REQUIRE_CHROMIUM(chromium);
  const std::string result = tmp_path("browser_corners.json"),
                    html = tmp_path("browser_corners.html");
  auto r = run_mslsim("corners --episodes 12 --threads 2 --quiet --json " + result);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("report " + result + " -o " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PageLoad p = load_page(chromium, html, "", "browser_corners_report", 1300, 2400);
  expect_loaded(p);
  expect_not_blank(read_png(p.screenshot), 0.97);
  const json j = json::parse(slurp(result));
  EXPECT_NE(p.dom.find("mslsim " + j["version"].get<std::string>()), std::string::npos)
      << "the binary that made it";
  // The error bars span the Wilson intervals of the result, in the strategies' order.
  const std::regex bar(R"re(data-lo="([^"]+)" data-hi="([^"]+)")re");
  std::vector<std::pair<double, double>> bars;
  for (std::sregex_iterator it(p.dom.begin(), p.dom.end(), bar), end; it != end; ++it)
    bars.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  const auto order = j["strategy_order"].get<std::vector<std::string>>();
  ASSERT_EQ(bars.size(), order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_NEAR(bars[k].first, j["strategies"][order[k]]["ci95"][0].get<double>(), 1e-12)
        << order[k];
    EXPECT_NEAR(bars[k].second, j["strategies"][order[k]]["ci95"][1].get<double>(), 1e-12)
        << order[k];
  }
  for (const auto& [name, s] : j["strategies"].items()) {
    EXPECT_NE(p.dom.find("<td class=\"name\">" + name + "</td><td>" +
                         std::to_string(s["episodes"].get<int>()) + "</td><td>" +
                         std::to_string(s["goals"].get<int>()) + "</td><td>" +
                         percent(s["success_rate"]) + "</td>"),
              std::string::npos)
        << name;
  }
  for (const auto& pair : j["paired"])
    EXPECT_NE(p.dom.find("<td>" + std::to_string(pair["a_only"].get<int>()) + "</td><td>" +
                         std::to_string(pair["b_only"].get<int>()) + "</td><td>" +
                         std::to_string(pair["neither"].get<int>()) + "</td><td>" +
                         percent(pair["difference"]) + " [" + percent(pair["difference_ci95"][0]) +
                         ", " + percent(pair["difference_ci95"][1]) + "]</td>"),
              std::string::npos)
        << pair.dump();
  // The selector's section: the oracle's and the regret's goals, as the result has them.
  const json& sel = j["selection"];
  EXPECT_NE(p.dom.find("per-episode best of push and handle</td><td>" +
                       std::to_string(sel["oracle"]["goals"].get<int>()) + "</td>"),
            std::string::npos);
  EXPECT_NE(p.dom.find("auto's regret against it</td><td>" +
                       std::to_string(sel["regret"]["goals"].get<int>()) + "</td>"),
            std::string::npos);
}

TEST(Browser, SweepAndTournamentReportsDraw) {
  MSLSIM_REQUIRE_CHROMIUM(chromium);
  const std::string sweep = tmp_path("browser_sweep.json"),
                    sweep_html = tmp_path("browser_sweep.html");
  auto r = run_mslsim(
      "sweep --param impact.e_n=0.6,0.8 --param agents.model.e_n=0.6,0.8 --strategy push "
      "--episodes 3 --threads 2 "
      "--quiet --json " +
      sweep);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("report " + sweep + " -o " + sweep_html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PageLoad s = load_page(chromium, sweep_html, "", "browser_sweep_report", 1300, 2000);
  expect_loaded(s);
  // The heat map: one cell per grid point, holding that point's success rate.
  const json j = json::parse(slurp(sweep));
  std::multiset<double> cells, rates;
  const std::size_t heat = s.dom.find("class=\"chart heat\"");
  ASSERT_NE(heat, std::string::npos) << "a two-key grid has a heat map";
  const std::string map = s.dom.substr(heat, s.dom.find("</svg>", heat) - heat);
  for (std::size_t at = 0; (at = map.find("data-value=\"", at)) != std::string::npos; ++at)
    cells.insert(std::stod(map.substr(at + 12)));
  for (const auto& row : j["rows"])
    rates.insert(row["strategies"]["push"]["success_rate"].get<double>());
  EXPECT_EQ(cells, rates);

  // A real tournament, with a field of a later version added: the page draws what the command
  // writes and still shows what it does not know.
  const std::string tour = tmp_path("browser_tournament.json"),
                    tour_html = tmp_path("browser_tournament.html");
  r = run_mslsim(
      "tournament --teams thesis2013,rigid_planner,push_averse --games 2 --half-duration 60 --seed "
      "2 --threads 2 --quiet --json " +
      tour);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json tj = json::parse(slurp(tour));
  tj["a_field_from_the_future"] = {{"answer", 42}};
  {
    std::ofstream out(tour);
    out << tj.dump(1);
  }
  r = run_mslsim("report " + tour + " -o " + tour_html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PageLoad t = load_page(chromium, tour_html, "", "browser_tournament_report", 1300, 1600);
  expect_loaded(t);
  expect_not_blank(read_png(t.screenshot), 0.97);
  EXPECT_NE(t.dom.find("a_field_from_the_future"), std::string::npos)
      << "a field the report does not know is shown";
  EXPECT_EQ(t.dom.find("game_results</h3>"), std::string::npos)
      << "the games are drawn as a table of their own, not as other fields";
  // Each team's row of the matrix against each other team holds the pairing's mean goal
  // difference from the row's side: as written for a against b, negated for b against a.
  const auto& pairings = tj["pairings"];
  ASSERT_EQ(pairings.size(), 3u);
  ASSERT_TRUE(std::any_of(pairings.begin(), pairings.end(), [](const json& p) {
    return p["mean_goal_difference"] != 0.0;
  })) << "seed 2 gives pairings that are not level, so that a cell's sign is tested";
  std::multiset<double> means, expected;
  for (std::size_t at = 0; (at = t.dom.find("data-mean=\"", at)) != std::string::npos; ++at)
    means.insert(std::stod(t.dom.substr(at + 11)));
  for (const auto& p : pairings) {
    expected.insert(p["mean_goal_difference"].get<double>());
    expected.insert(-p["mean_goal_difference"].get<double>());
  }
  ASSERT_EQ(means.size(), 6u);
  auto e = expected.begin();
  for (const double c : means) EXPECT_NEAR(c, *e++, 1e-9);
  // The leader's rating interval and every team's shots, as the result has them.
  const json& first = tj["standings"][0];
  char interval[64];
  const auto sign = [](double v) { return std::string(v > 0 ? "+" : v < 0 ? "\u2212" : ""); };
  const double lo = first["rating_ci"][0].get<double>(), hi = first["rating_ci"][1].get<double>();
  std::snprintf(interval, sizeof interval, "%.3f, ", std::fabs(lo));
  EXPECT_NE(t.dom.find("[" + sign(lo) + interval + sign(hi)), std::string::npos) << first.dump();
  const std::size_t kpi_section = t.dom.find("<h2>KPIs</h2>");
  ASSERT_NE(kpi_section, std::string::npos);
  for (const auto& [team, k] : tj["kpis"].items())
    EXPECT_NE(t.dom.find("<td class=\"name\">" + team + "</td><td>" +
                             std::to_string(k["shots"].get<int>()) + "</td><td>" +
                             std::to_string(k["shots_on_target"].get<int>()) + "</td>",
                         kpi_section),
              std::string::npos)
        << team;
}

// The page's drawn width (body data-document-width, set once drawn) at a window of `width`.
int document_width(const PageLoad& p) {
  std::smatch m;
  const std::regex w(R"re(data-document-width="([0-9]+)")re");
  return std::regex_search(p.body_attributes, m, w) ? std::stoi(m[1]) : -1;
}

// Reports that fit a laptop: a tournament of long variant names (its matrix, KPI table and
// ratings), the standings of its ledger, and a sweep grid of two long keys and three
// strategies, each no wider than a 1280 px window; long names are given a key.
TEST(Browser, ReportsOfLongNamesFitA1280PxWindow) {
  MSLSIM_REQUIRE_CHROMIUM(chromium);
  const std::string tour = tmp_path("browser_wide_tournament.json"),
                    ledger = tmp_path("browser_wide.sqlite");
  const std::string standings = tmp_path("browser_wide_standings.json");
  std::filesystem::remove(ledger);
  auto r = run_mslsim(
      "tournament --teams thesis2013,push_averse --vary "
      "agents.push.ranking.dist.lambda_max=0.3,0.35 "
      "--vary agents.skill_selector.weights.push=1.25 --games 1 --half-duration 10 --threads 2 "
      "--quiet "
      "--ledger " +
      ledger + " --json " + tour);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("standings " + ledger + " --json " + standings);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string longest =
      "thesis2013[agents.push.ranking.dist.lambda_max=0.35,agents.skill_selector.weights.push=1."
      "25]";
  for (const auto& [result, tag] :
       {std::pair<std::string, std::string>{tour, "browser_wide_tournament"},
        {standings, "browser_wide_standings"}}) {
    const std::string html = tmp_path(tag + ".html");
    r = run_mslsim("report " + result + " -o " + html);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const PageLoad p = load_page(chromium, html, "", tag, 1280, 1000);
    expect_loaded(p);
    const int width = document_width(p);
    EXPECT_GT(width, 0) << tag;
    EXPECT_LE(width, 1280) << tag << " is wider than the window";
    EXPECT_NE(p.dom.find("<h2>Key</h2>"), std::string::npos) << tag << ": long names get a key";
    EXPECT_NE(p.dom.find(longest), std::string::npos) << tag << ": the key spells the name out";
    EXPECT_NE(p.dom.find("<h2>Pairwise</h2>"), std::string::npos) << tag;
  }

  const std::string sweep = tmp_path("browser_wide_sweep.json"),
                    sweep_html = tmp_path("browser_wide_sweep.html");
  r = run_mslsim(
      "sweep --param home.agents.push.ranking.orientation.lambda_max=0.2,0.3 "
      "--param home.agents.skill_selector.weights.push=0.25,1 --strategy push,handle,auto "
      "--episodes 2 --threads 2 --quiet --json " +
      sweep);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("report " + sweep + " -o " + sweep_html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PageLoad s = load_page(chromium, sweep_html, "", "browser_wide_sweep", 1280, 1000);
  expect_loaded(s);
  EXPECT_GT(document_width(s), 0);
  EXPECT_LE(document_width(s), 1280) << "the sweep grid is wider than the window";
  EXPECT_NE(s.dom.find("auto chose"), std::string::npos) << "the grid shows auto's choices";
}

// A tune's report: the trace has one point per evaluation at its training success, and the best
// point's row is the highlighted one.
TEST(Browser, TuneReportDrawsTheSearchTrace) {
  MSLSIM_REQUIRE_CHROMIUM(chromium);
  const std::string result = tmp_path("browser_tune.json"), html = tmp_path("browser_tune.html");
  auto r = run_mslsim(
      "tune --param agents.skill_selector.weights.push=0.1:2 --param "
      "agents.skill_selector.weights.pass=0.2:2 "
      "--episodes 6 --evaluations 5 --validate-seed 3 --threads 2 --quiet --json " +
      result);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_mslsim("report " + result + " -o " + html);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PageLoad p = load_page(chromium, html, "", "browser_tune_report", 1300, 2200);
  expect_loaded(p);
  expect_not_blank(read_png(p.screenshot), 0.97);
  const json j = json::parse(slurp(result));
  const std::regex point(
      R"re(data-series="auto success per evaluation" data-evaluation="(\d+)" data-value="([^"]+)")re");
  std::map<int, double> drawn;
  for (std::sregex_iterator it(p.dom.begin(), p.dom.end(), point), end; it != end; ++it)
    drawn[std::stoi((*it)[1])] = std::stod((*it)[2]);
  ASSERT_EQ(drawn.size(), j["evaluations"].size());
  for (std::size_t i = 0; i < j["evaluations"].size(); ++i) {
    const json& t = j["evaluations"][i]["train"];
    EXPECT_NEAR(drawn[static_cast<int>(i)], t["goals"].get<double>() / t["episodes"].get<double>(),
                1e-12)
        << i;
  }
  // Each parameter has its trace, and the start and best table shows the validation goals.
  for (const auto& s : j["params"])
    EXPECT_NE(p.dom.find(s["key"].get<std::string>() + " over the evaluations"), std::string::npos);
  const json& v = j["best"]["validation"];
  EXPECT_NE(p.dom.find(std::to_string(v["goals"].get<int>()) + "/" +
                       std::to_string(v["episodes"].get<int>())),
            std::string::npos);
}

}  // namespace
}  // namespace mslsim::testing
