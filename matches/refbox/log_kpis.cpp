#include "matches/refbox/log_kpis.h"

#include <algorithm>
#include <map>
#include <optional>

namespace mslsim::refbox {

using nlohmann::json;

namespace {

int team_index(const json& v) {
  if (!v.is_string()) return kNoTeam;
  return v.get<std::string>() == "home"   ? kTeamA
         : v.get<std::string>() == "away" ? kTeamB
                                          : kNoTeam;
}

// The action names of agents/ (docs/design.md §5: snake_case names that contain their skill).
bool is_push(const std::string& a) { return a == "push_static" || a == "push_dynamic"; }
bool is_shot_kick(const std::string& a) {
  return a == "shoot" || a == "turn_and_shoot" || a == "lob_shot" || a == "lob";
}
bool is_pass_kick(const std::string& a) {
  return a == "pass" || a == "push_pass" || a == "lob_pass";
}

struct Contact {
  int team = 0, id = 0;
  friend bool operator==(const Contact&, const Contact&) = default;
};

// The tournament's KPIs (kpi.h) over the log's events in file order.
class TournamentKpis {
 public:
  explicit TournamentKpis(int goalkeeper_id) : keeper_(goalkeeper_id) {}

  void action(const json& e) {
    actions_[{team_index(e["team"]), e.value("id", 0)}] = e.value("to", std::string());
  }

  void touch(const json& e) {
    const Contact by{team_index(e["team"]), e.value("id", 0)};
    if (by.team == kNoTeam) return;
    const std::string how = e.value("how", std::string());
    const std::string act = actions_[{by.team, by.id}];
    const bool new_contact = !last_ || !(*last_ == by);
    if (pending_ != Pending::None && !(by == pending_by_)) {
      if (pending_ == Pending::Shot && by.team != pending_by_.team && by.id == keeper_)
        ++k_[pending_by_.team].on_target;
      if (pending_ == Pending::Pass && by.team == pending_by_.team &&
          (how == "capture" || is_push(act)))
        ++k_[pending_by_.team].passes_completed;
      pending_ = Pending::None;
    }
    Team& k = k_[by.team];
    if (is_push(act) && new_contact) {
      ++k.pushes;
      ++k.shots;
      pending_ = Pending::Shot;
      pending_by_ = by;
      pending_push_ = true;
    } else if (how == "kick") {
      pending_ = Pending::None;
      if (is_shot_kick(act)) {
        ++k.shots;
        pending_ = Pending::Shot;
      } else if (is_pass_kick(act)) {
        ++k.passes;
        pending_ = Pending::Pass;
      }
      pending_by_ = by;
      pending_push_ = false;
    }
    last_ = by;
  }

  // A goal event: the ball entered a goal (valid or not), then the referee's decision.
  void goal(const json& e) {
    const int attacking =
        e.value("y", 0.0) > 0 ? kTeamA : kTeamB;  // home attacks +y (docs/design.md §2)
    std::optional<Contact> from_push;
    if (pending_ == Pending::Shot && pending_by_.team == attacking) {
      ++k_[attacking].on_target;
      if (pending_push_) from_push = pending_by_;
    }
    pending_ = Pending::None;
    const int credited = team_index(e["team"]);
    if (e.value("valid", false) && credited != kNoTeam && from_push &&
        from_push->team == credited && e.contains("scorer") &&
        team_index(e["scorer"]["team"]) == from_push->team &&
        e["scorer"].value("id", 0) == from_push->id)
      ++k_[credited].pushes_scored;
  }
  void out() { pending_ = Pending::None; }
  void refbox() {
    pending_ = Pending::None;
    last_.reset();
  }
  void foul(const json& e) {
    if (const int t = team_index(e["team"]); t != kNoTeam) ++k_[t].fouls;
  }
  void frame(double t, const std::string& mode) {
    if (last_t_ && mode == "play" && last_) k_[last_->team].possession += t - *last_t_;
    last_t_ = t;
  }

  json to_json(int team) const {
    const Team& k = k_[team];
    const double both = k_[0].possession + k_[1].possession;
    return {{"shots", k.shots},
            {"shots_on_target", k.on_target},
            {"passes", k.passes},
            {"passes_completed", k.passes_completed},
            {"pushes", k.pushes},
            {"pushes_scored", k.pushes_scored},
            {"possession_s", k.possession},
            {"possession_share", both > 0 ? k.possession / both : 0.0},
            {"fouls", k.fouls}};
  }

 private:
  enum class Pending { None, Shot, Pass };
  struct Team {
    int shots = 0, on_target = 0, passes = 0, passes_completed = 0, pushes = 0, pushes_scored = 0,
        fouls = 0;
    double possession = 0;
  };
  int keeper_;
  Team k_[2];
  std::map<std::pair<int, int>, std::string> actions_;
  std::optional<Contact> last_;
  Pending pending_ = Pending::None;
  Contact pending_by_;
  bool pending_push_ = false;
  std::optional<double> last_t_;
};

}  // namespace

KpiSource kpi_source(MatchLogReader& log) {
  KpiSource s;
  s.source = log.path();
  s.kind = "mslsim";
  const json& h = log.header();
  for (int t = 0; t < 2; ++t) {
    const char* key = t == kTeamA ? "home" : "away";
    s.names[static_cast<std::size_t>(t)] =
        h.contains("teams") && h["teams"].contains(key) ? h["teams"][key].value("name", key) : key;
  }
  int keeper = 1;
  if (h.contains("config") && h["config"].contains("referee") &&
      h["config"]["referee"].contains("goalkeeper_id"))
    keeper = h["config"]["referee"]["goalkeeper_id"].get<int>();
  TournamentKpis tk(keeper);
  json r;
  while (log.next(r)) {
    const std::string& type = r["type"].get_ref<const std::string&>();
    if (type == "frame") {
      const double t = r.value("t", 0.0);
      tk.frame(t, r.value("play_mode", std::string()));
      std::array<TeamSample, 2> ts;
      ts[0].t = ts[1].t = t;
      if (r.contains("robots"))
        for (const auto& rb : r["robots"]) {
          const int team = team_index(rb["team"]);
          if (team == kNoTeam) continue;
          RobotPose p;
          p.id = rb.value("id", 0);
          p.x = rb.value("x", 0.0);
          p.y = rb.value("y", 0.0);
          p.theta = rb.value("theta", 0.0);
          p.vx = rb.value("vx", 0.0);
          p.vy = rb.value("vy", 0.0);
          p.omega = rb.value("omega", 0.0);
          p.ball_engaged = rb.value("has_ball", false);
          ts[static_cast<std::size_t>(team)].robots.push_back(p);
        }
      if (r.contains("ball") && r["ball"].is_object())
        for (auto& x : ts)
          x.ball = BallSeen{r["ball"].value("x", 0.0),  r["ball"].value("y", 0.0),
                            r["ball"].value("z", 0.0),  r["ball"].value("vx", 0.0),
                            r["ball"].value("vy", 0.0), 1.0};
      for (std::size_t t2 = 0; t2 < 2; ++t2) s.samples[t2].push_back(std::move(ts[t2]));
    } else if (type == "event") {
      const std::string kind = r.value("kind", std::string());
      if (kind == "action")
        tk.action(r);
      else if (kind == "touch")
        tk.touch(r);
      else if (kind == "goal")
        tk.goal(r);
      else if (kind == "out")
        tk.out();
      else if (kind == "foul")
        tk.foul(r);
      else if (kind == "refbox") {
        tk.refbox();
        const RefboxCode code = code_of_command(r.value("command", std::string()));
        s.events.push_back({r.value("t", 0.0), code, team_index(r.value("team", json(nullptr)))});
      }
    }
  }
  for (std::size_t t = 0; t < 2; ++t) s.tournament[t] = tk.to_json(static_cast<int>(t));
  s.missing.push_back(
      "world-model error: the log holds the truth only, not what each team believed (its world "
      "model)");
  return s;
}

}  // namespace mslsim::refbox
