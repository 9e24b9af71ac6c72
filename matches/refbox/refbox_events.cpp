#include "matches/refbox/refbox_events.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

namespace mslsim::refbox {
namespace {

constexpr std::array<std::pair<RefboxCode, std::string_view>, 20> kDescriptions{{
    {RefboxCode::Start, "START"},
    {RefboxCode::Stop, "STOP"},
    {RefboxCode::Kickoff, "Kickoff"},
    {RefboxCode::FreeKick, "Freekick"},
    {RefboxCode::GoalKick, "Goalkick"},
    {RefboxCode::ThrowIn, "Throw In"},
    {RefboxCode::Corner, "Corner"},
    {RefboxCode::Penalty, "Penalty Kick"},
    {RefboxCode::DropBall, "Drop Ball"},
    {RefboxCode::GoalPlus, "Goal+"},
    {RefboxCode::GoalMinus, "Goal-"},
    {RefboxCode::FirstHalf, "1st half"},
    {RefboxCode::SecondHalf, "2nd half"},
    {RefboxCode::OvertimeFirstHalf, "Overtime 1st half"},
    {RefboxCode::OvertimeSecondHalf, "Overtime 2nd half"},
    {RefboxCode::HalfTime, "Halftime"},
    {RefboxCode::EndGame, "End Game"},
    {RefboxCode::ResetGame, "Reset Game"},
    {RefboxCode::YellowCard, "Yellow Card"},
    {RefboxCode::RedCard, "Red Card"},
}};

std::string squeezed_lower(std::string_view s) {
  std::string out;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c)) && c != '_')
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t at = line.find(sep, from);
    out.push_back(
        line.substr(from, at == std::string_view::npos ? std::string_view::npos : at - from));
    if (at == std::string_view::npos) return out;
    from = at + 1;
  }
}

std::optional<std::int64_t> integer(std::string_view s) {
  s = trim(s);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// "CYAN Throw In" -> (team A, "Throw In").
std::pair<int, std::string_view> colour_prefix(std::string_view d) {
  for (const auto& [word, team] :
       {std::pair<std::string_view, int>{"CYAN ", kTeamA}, {"MAGENTA ", kTeamB}})
    if (d.size() > word.size() && squeezed_lower(d.substr(0, word.size())) == squeezed_lower(word))
      return {team, trim(d.substr(word.size()))};
  return {kNoTeam, d};
}

int team_of_field(std::string_view f, const std::vector<std::string>& a,
                  const std::vector<std::string>& b) {
  const std::string s = squeezed_lower(f);
  if (s.empty()) return kNoTeam;
  if (s == "cyan" || s == "a") return kTeamA;
  if (s == "magenta" || s == "b") return kTeamB;
  for (const auto& n : a)
    if (squeezed_lower(n) == s) return kTeamA;
  for (const auto& n : b)
    if (squeezed_lower(n) == s) return kTeamB;
  return kNoTeam;
}

}  // namespace

std::string_view description_of(RefboxCode code) {
  for (const auto& [c, d] : kDescriptions)
    if (c == code) return d;
  return "";
}

RefboxCode code_of(std::string_view description) {
  const std::string want = squeezed_lower(description);
  for (const auto& [c, d] : kDescriptions)
    if (squeezed_lower(d) == want) return c;
  if (want == "penalty") return RefboxCode::Penalty;
  if (want == "dropball" || want == "droppedball") return RefboxCode::DropBall;
  return RefboxCode::Other;
}

bool is_set_piece(RefboxCode c) {
  return c == RefboxCode::Kickoff || c == RefboxCode::FreeKick || c == RefboxCode::GoalKick ||
         c == RefboxCode::ThrowIn || c == RefboxCode::Corner || c == RefboxCode::Penalty ||
         c == RefboxCode::DropBall;
}

namespace {
constexpr std::array<std::pair<RefboxCode, std::string_view>, 20> kCommandNames{{
    {RefboxCode::Start, "START"},
    {RefboxCode::Stop, "STOP"},
    {RefboxCode::Kickoff, "KICKOFF"},
    {RefboxCode::FreeKick, "FREEKICK"},
    {RefboxCode::GoalKick, "GOALKICK"},
    {RefboxCode::ThrowIn, "THROWIN"},
    {RefboxCode::Corner, "CORNER"},
    {RefboxCode::Penalty, "PENALTY"},
    {RefboxCode::DropBall, "DROP_BALL"},
    {RefboxCode::GoalPlus, "GOAL"},
    {RefboxCode::GoalMinus, "SUBGOAL"},
    {RefboxCode::FirstHalf, "FIRST_HALF"},
    {RefboxCode::SecondHalf, "SECOND_HALF"},
    {RefboxCode::OvertimeFirstHalf, "OVERTIME_FIRST_HALF"},
    {RefboxCode::OvertimeSecondHalf, "OVERTIME_SECOND_HALF"},
    {RefboxCode::HalfTime, "HALF_TIME"},
    {RefboxCode::EndGame, "END_GAME"},
    {RefboxCode::ResetGame, "RESET"},
    {RefboxCode::YellowCard, "YELLOW_CARD"},
    {RefboxCode::RedCard, "RED_CARD"},
}};
}  // namespace

std::string_view command_name_of(RefboxCode code) {
  for (const auto& [c, n] : kCommandNames)
    if (c == code) return n;
  return "OTHER";
}

RefboxCode code_of_command(std::string_view command) {
  for (const auto& [c, n] : kCommandNames)
    if (n == command) return c;
  return RefboxCode::Other;
}

EventLines parse_event_lines(std::string_view text, const std::vector<std::string>& team_a,
                             const std::vector<std::string>& team_b) {
  EventLines out;
  for (std::string_view raw : split(text, '\n')) {
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    const auto f = split(line, ',');
    const auto epoch = f.size() >= 5 ? integer(f[0]) : std::nullopt;
    if (!epoch || f[1].find('(') == std::string_view::npos) {
      ++out.skipped;
      continue;
    }
    EventLine e;
    e.epoch_ms = *epoch;
    e.gametime = std::string(trim(f[1]));
    e.game_state = std::string(trim(f[2]));
    const std::string_view fourth = trim(f[3]);
    if (f.size() == 5 && fourth.size() == 1) {
      // 2016: a command letter, then the colour and the description in one field.
      const auto [team, desc] = colour_prefix(trim(f[4]));
      e.team = team;
      e.description = std::string(desc);
      ++out.layout_2016;
    } else {
      e.description = std::string(fourth);
      std::size_t team_field = f.size() - 1;
      for (std::size_t k = 4; k < f.size(); ++k) {
        const std::string_view v = trim(f[k]);
        if (squeezed_lower(v).rfind("robotid:", 0) == 0) {
          if (const auto id = integer(v.substr(v.find(':') + 1))) e.robot = static_cast<int>(*id);
        }
      }
      if (f.size() >= 5 && squeezed_lower(trim(f[team_field])).rfind("robotid:", 0) != 0)
        e.team = team_of_field(trim(f[team_field]), team_a, team_b);
      if (e.team == kNoTeam) {  // a colour written into the description
        const auto [team, desc] = colour_prefix(e.description);
        if (team != kNoTeam) {
          e.team = team;
          e.description = std::string(desc);
        }
      }
      ++out.layout_today;
    }
    e.code = code_of(e.description);
    if (e.code == RefboxCode::Other) ++out.unknown_descriptions;
    out.lines.push_back(std::move(e));
  }
  return out;
}

std::string clock_text(double seconds) {
  const long long s = std::max(0LL, std::llround(std::floor(seconds)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02lld:%02lld", s / 60, s % 60);
  return buf;
}

std::string format_event_line(const EventLine& e) {
  std::string out =
      std::to_string(e.epoch_ms) + "," + e.gametime + "," + e.game_state + "," + e.description;
  if (e.robot) out += ",robotID:" + std::to_string(*e.robot);
  out += ",";
  if (e.team == kTeamA)
    out += "CYAN";
  else if (e.team == kTeamB)
    out += "MAGENTA";
  return out;
}

}  // namespace mslsim::refbox
