#include "tools/replay_data.h"

#include <cmath>
#include <map>
#include <optional>

#include "tools/field_view.h"
#include "tools/log_fields.h"

namespace mslsim::tools {
namespace {

using nlohmann::json;

// A column of a fixed-precision quantity, each entry the difference from the one before.
class DeltaColumn {
 public:
  explicit DeltaColumn(double unit) : unit_(unit) {}
  void push(double value) {
    const long long q = std::llround(value / unit_);
    deltas_.push_back(q - last_);
    last_ = q;
  }
  void repeat() { deltas_.push_back(0); }  // the value of the frame before, again
  json to_json() const { return deltas_; }

 private:
  double unit_;
  long long last_ = 0;
  std::vector<long long> deltas_;
};

// A column that rarely changes: [frame index, value] at each change.
class RunColumn {
 public:
  void push(std::size_t frame, int value) {
    if (runs_.empty() || value != last_) runs_.push_back({frame, value});
    last_ = value;
  }
  json to_json() const {
    json out = json::array();
    for (const auto& [frame, value] : runs_) out.push_back({frame, value});
    return out;
  }

 private:
  int last_ = 0;
  std::vector<std::pair<std::size_t, int>> runs_;
};

class StringTable {
 public:
  int id(const std::string& s) {
    auto [it, added] = ids_.try_emplace(s, static_cast<int>(strings_.size()));
    if (added) strings_.push_back(s);
    return it->second;
  }
  json to_json() const { return strings_; }

 private:
  std::map<std::string, int> ids_;
  std::vector<std::string> strings_;
};

// The ball as one team saw it (a RefBox log's worldstates): its own columns beside the truth's.
struct BallViewColumns {
  std::string team;
  DeltaColumn x{kReplayPositionUnit}, y{kReplayPositionUnit};
  RunColumn present;
};

struct RobotColumns {
  std::string team;
  int id = 0;
  DeltaColumn x{kReplayPositionUnit}, y{kReplayPositionUnit}, theta{kReplayAngleUnit};
  RunColumn present, role, action, has_ball;
  std::size_t frames = 0;  // frames filled so far (a robot may join late)
};

// Numbers rounded to a millimetre (or a thousandth), all the way down: events read better and
// weigh less, and nothing drawn needs more.
json rounded(const json& j) {
  if (j.is_number_float()) return std::round(j.get<double>() * 1000.0) / 1000.0;
  if (j.is_array() || j.is_object()) {
    json out = j;
    for (auto& v : out) v = rounded(v);
    return out;
  }
  return j;
}

class Packer {
 public:
  explicit Packer(const ReplayOptions& o) : options_(o) {}

  void frame(const json& f) {
    const double t = num(f, "t");
    if (options_.max_rate_hz > 0.0) {
      if (kept_ > 0 && t + 1e-9 < next_keep_) return;
      next_keep_ = t + 1.0 / options_.max_rate_hz;
    }
    time_.push(t);
    const json ball = f.contains("ball") && f["ball"].is_object() ? f["ball"] : json::object();
    ball_x_.push(num(ball, "x"));
    ball_y_.push(num(ball, "y"));
    ball_z_.push(num(ball, "z"));
    mode_.push(kept_, strings_.id(str(f, "play_mode")));
    if (auto views = f.find("ball_views"); views != f.end() && views->is_array())
      for (const auto& v : *views) {
        BallViewColumns& c = ball_view(str(v, "team"));
        const bool seen = v.contains("x") && v["x"].is_number();
        if (seen) {
          c.x.push(num(v, "x"));
          c.y.push(num(v, "y"));
        } else {
          c.x.repeat();
          c.y.repeat();
        }
        c.present.push(kept_, seen ? 1 : 0);
      }
    if (f.contains("robots") && f["robots"].is_array())
      for (const auto& r : f["robots"]) {
        RobotColumns& c = robot(str(r, "team"), r.value("id", 0));
        if (c.frames > kept_) continue;  // one entry per robot and frame: the first
        c.x.push(num(r, "x"));
        c.y.push(num(r, "y"));
        c.theta.push(num(r, "theta"));
        c.present.push(kept_, 1);
        c.role.push(kept_, strings_.id(str(r, "role")));
        c.action.push(kept_, strings_.id(str(r, "action")));
        c.has_ball.push(kept_, r.value("has_ball", false) ? 1 : 0);
        c.frames = kept_ + 1;
      }
    for (std::size_t i = 0; i < robots_.size(); ++i)
      if (robots_[i].frames <= kept_) absent(robots_[i]);
    ++kept_;
  }

  void event(const json& e) {
    const std::string kind = str(e, "kind");
    if (kind == "action" || kind == "role") {
      json d = rounded(e);
      d.erase("type");
      decisions_.push_back(std::move(d));
      return;
    }
    json out = rounded(e);
    out.erase("type");
    out.erase("robots");  // a refbox command's snapshot of positions: the frames draw those
    events_.push_back(std::move(out));
  }

  json finish(const json& header, const json& summary, const std::string& source) {
    json robots = json::array();
    for (auto& r : robots_) {
      while (r.frames < kept_) absent(r);
      robots.push_back({{"team", r.team},
                        {"id", r.id},
                        {"x", r.x.to_json()},
                        {"y", r.y.to_json()},
                        {"theta", r.theta.to_json()},
                        {"present", r.present.to_json()},
                        {"role", r.role.to_json()},
                        {"action", r.action.to_json()},
                        {"has_ball", r.has_ball.to_json()}});
    }
    json views = json::array();
    for (const auto& v : ball_views_)
      views.push_back({{"team", v.team},
                       {"x", v.x.to_json()},
                       {"y", v.y.to_json()},
                       {"present", v.present.to_json()}});
    json head = header;
    head.erase("config");  // thousands of keys; the page needs only the few below
    const FieldGeometry field =
        field_from_json(header.contains("field") ? header["field"] : json::object());
    const FieldView view(field, 1.0, kViewMargin);
    return {
        {"format", "mslsim.replay/1"},
        {"source", source},
        {"header", head},
        {"ball_radius", logged_ball_radius(header)},
        {"view", view.to_json()},
        {"shapes", field_shapes_to_json(field_shapes(field))},
        {"line_width", field.line_width},
        {"housing", housing_to_json()},
        {"team_colours", {{"home", kHomeColour}, {"away", kAwayColour}}},
        {"units",
         {{"t", kReplayTimeUnit}, {"position", kReplayPositionUnit}, {"angle", kReplayAngleUnit}}},
        {"frames",
         {{"count", kept_},
          {"t", time_.to_json()},
          {"ball", {{"x", ball_x_.to_json()}, {"y", ball_y_.to_json()}, {"z", ball_z_.to_json()}}},
          {"play_mode", mode_.to_json()},
          {"robots", robots},
          {"ball_views", views}}},
        {"strings", strings_.to_json()},
        {"events", events_},
        {"decisions", decisions_},
        {"summary", summary}};
  }

 private:
  RobotColumns& robot(const std::string& team, int id) {
    for (auto& r : robots_)
      if (r.team == team && r.id == id) return r;
    robots_.emplace_back();
    RobotColumns& r = robots_.back();
    r.team = team;
    r.id = id;
    while (r.frames < kept_) absent(r);
    return r;
  }

  BallViewColumns& ball_view(const std::string& team) {
    for (auto& v : ball_views_)
      if (v.team == team) return v;
    ball_views_.emplace_back();
    ball_views_.back().team = team;
    for (std::size_t i = 0; i < kept_; ++i) {
      ball_views_.back().x.repeat();
      ball_views_.back().y.repeat();
    }
    ball_views_.back().present.push(0, 0);
    return ball_views_.back();
  }

  void absent(RobotColumns& r) {
    r.x.repeat();
    r.y.repeat();
    r.theta.repeat();
    r.present.push(r.frames, 0);
    ++r.frames;
  }

  ReplayOptions options_;
  std::size_t kept_ = 0;
  double next_keep_ = 0.0;
  DeltaColumn time_{kReplayTimeUnit}, ball_x_{kReplayPositionUnit}, ball_y_{kReplayPositionUnit},
      ball_z_{kReplayPositionUnit};
  RunColumn mode_;
  StringTable strings_;
  std::vector<RobotColumns> robots_;
  std::vector<BallViewColumns> ball_views_;
  json events_ = json::array(), decisions_ = json::array();
};

}  // namespace

json replay_data(MatchLogReader& log, const ReplayOptions& options) {
  return replay_data(
      log.header(), [&log](json& record) { return log.next(record); }, log.path(), options);
}

json replay_data(const json& header, const std::function<bool(json&)>& next,
                 const std::string& source, const ReplayOptions& options) {
  Packer packer(options);
  json record, summary;
  while (next(record)) {
    const std::string& type = record["type"].get_ref<const std::string&>();
    if (type == "frame")
      packer.frame(record);
    else if (type == "event")
      packer.event(record);
    else
      summary = record;
  }
  json data = packer.finish(header, summary, source);
  if (data["frames"]["count"] == 0)
    throw InputError("log file '" + source + "': no frames to replay");
  return data;
}

}  // namespace mslsim::tools
