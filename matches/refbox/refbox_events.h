// The RefBox's event lines, `<stem>.msl` of a match-log zip (docs/refbox.md), read in both the
// layouts real files use and written in today's:
//   2016:  epochMs,gametime(gameruntime),GameState,LETTER,[COLOUR ]Description
//   today: epochMs,gametime(gameruntime),GameState,Description[,robotID:n],team
// Lines that are not events (connections, "ERR ...", "Team X dropped") are counted and skipped.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mslsim::refbox {

enum class RefboxCode : std::uint8_t {
  Start,
  Stop,
  Kickoff,
  FreeKick,
  GoalKick,
  ThrowIn,
  Corner,
  Penalty,
  DropBall,
  GoalPlus,
  GoalMinus,
  FirstHalf,
  SecondHalf,
  OvertimeFirstHalf,
  OvertimeSecondHalf,
  HalfTime,
  EndGame,
  ResetGame,
  YellowCard,
  RedCard,
  Other
};

// The RefBox's description of a code ("START", "Throw In", "Goal+", ...).
std::string_view description_of(RefboxCode code);
// The code of a description, matched without regard to case or spaces; Other when unknown.
RefboxCode code_of(std::string_view description);
bool is_set_piece(RefboxCode code);
// mslsim's name of the command (messages.h to_string: "START", "THROWIN", "GOAL", ...), or a
// name of the same style for codes mslsim has no command for ("OVERTIME_FIRST_HALF", "RED_CARD").
std::string_view command_name_of(RefboxCode code);
// The code of an mslsim command name; Other when it has none.
RefboxCode code_of_command(std::string_view command);  // kick-off, free kick, goal kick, throw-in,
                                                       // corner, penalty, drop ball

// Team A of a RefBox log plays CYAN, team B MAGENTA (the RefBox's own default colours).
inline constexpr int kNoTeam = -1;
inline constexpr int kTeamA = 0;
inline constexpr int kTeamB = 1;

struct EventLine {
  std::int64_t epoch_ms = 0;
  std::string gametime;    // "MM:SS(MM:SS)": the game clock and the running clock, as written
  std::string game_state;  // "1st Half", "2nd Half - STOP", ...
  RefboxCode code = RefboxCode::Other;
  std::string description;  // as written, without the colour
  int team = kNoTeam;       // kTeamA, kTeamB or kNoTeam
  std::optional<int> robot;
};

struct EventLines {
  std::vector<EventLine> lines;  // in file order
  int skipped = 0;               // lines that are not events
  int layout_2016 = 0, layout_today = 0;
  int unknown_descriptions = 0;  // events whose description is not one of RefboxCode's
};

// `team_names`: the names (long and short) of team A and B, to read today's team field when it
// names a team rather than a colour.
EventLines parse_event_lines(std::string_view text,
                             const std::vector<std::string>& team_a_names = {},
                             const std::vector<std::string>& team_b_names = {});

// One line in today's layout; the team field is CYAN, MAGENTA or empty.
std::string format_event_line(const EventLine& e);
// "MM:SS" of a number of seconds (minutes may exceed 59).
std::string clock_text(double seconds);

}  // namespace mslsim::refbox
