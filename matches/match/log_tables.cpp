#include "matches/match/log_tables.h"

#include <cmath>
#include <unordered_map>

#include "matches/config/config.h"
#include "matches/match/match_log.h"

namespace mslsim {

using nlohmann::json;

namespace {

double number(const json& o, const char* key, const std::string& where) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_number())
    throw InputError(where + ": \"" + key + "\" is missing or not a number");
  return it->get<double>();
}

std::string_view text_or_empty(const json& o, const char* key) {
  const auto it = o.find(key);
  return it != o.end() && it->is_string() ? std::string_view(it->get_ref<const std::string&>())
                                          : std::string_view();
}

std::int16_t id_or_none(const json& o) {
  const auto it = o.find("id");
  return it != o.end() && it->is_number_integer() ? static_cast<std::int16_t>(it->get<int>())
                                                  : std::int16_t{-1};
}

void add_frame(const json& f, double t, RobotTable& r, BallTable& b, const std::string& where) {
  const std::int64_t ms = to_ms(t);
  const auto ball = f.find("ball");
  if (ball == f.end() || !ball->is_object())
    throw InputError(where + ": a frame without a \"ball\"");
  b.t_ms.push_back(ms);
  b.x.push_back(number(*ball, "x", where));
  b.y.push_back(number(*ball, "y", where));
  b.z.push_back(number(*ball, "z", where));
  b.vx.push_back(number(*ball, "vx", where));
  b.vy.push_back(number(*ball, "vy", where));
  b.vz.push_back(number(*ball, "vz", where));
  b.play_mode.push(text_or_empty(f, "play_mode"));
  const auto robots = f.find("robots");
  if (robots == f.end() || !robots->is_array())
    throw InputError(where + ": a frame without \"robots\"");
  for (const json& o : *robots) {
    r.t_ms.push_back(ms);
    r.team.push(text_or_empty(o, "team"));
    r.id.push_back(id_or_none(o));
    r.x.push_back(number(o, "x", where));
    r.y.push_back(number(o, "y", where));
    r.theta.push_back(number(o, "theta", where));
    r.vx.push_back(number(o, "vx", where));
    r.vy.push_back(number(o, "vy", where));
    r.omega.push_back(number(o, "omega", where));
    const auto hb = o.find("has_ball");
    r.has_ball.push_back(hb != o.end() && hb->is_boolean() && hb->get<bool>() ? 1 : 0);
    r.role.push(text_or_empty(o, "role"));
    r.action.push(text_or_empty(o, "action"));
  }
}

// An event's fields other than t, kind, team and id, nested objects flattened with '.'.
void flatten(const json& o, const std::string& prefix,
             std::vector<std::pair<std::string, const json*>>& out) {
  for (const auto& [key, value] : o.items()) {
    if (prefix.empty() &&
        (key == "type" || key == "t" || key == "kind" || key == "team" || key == "id"))
      continue;
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object() && !value.empty())
      flatten(value, name, out);
    else
      out.emplace_back(name, &value);
  }
}

class EventColumns {
 public:
  explicit EventColumns(EventTable& table) : t_(table) {}
  void add(const json& e, double t) {
    t_.t_ms.push_back(to_ms(t));
    t_.kind.push(text_or_empty(e, "kind"));
    t_.team.push(text_or_empty(e, "team"));
    t_.id.push_back(id_or_none(e));
    const std::size_t row = t_.t_ms.size() - 1;
    fields_.clear();
    flatten(e, "", fields_);
    for (const auto& [name, value] : fields_) {
      auto [it, fresh] = index_.try_emplace(name, t_.field_names.size());
      if (fresh) {
        t_.field_names.push_back(name);
        t_.fields.emplace_back(row, json(nullptr));
      }
      std::vector<json>& column = t_.fields[it->second];
      column.resize(row, json(nullptr));
      column.push_back(*value);
    }
  }
  void finish() {
    for (auto& column : t_.fields) column.resize(t_.t_ms.size(), json(nullptr));
  }

 private:
  EventTable& t_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::pair<std::string, const json*>> fields_;
};

}  // namespace

std::int64_t to_ms(double t) { return std::llround(t * 1000.0); }

void CategoryColumn::push(std::string_view name) {
  if (name.empty()) {
    codes.push_back(-1);
    return;
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) {
      codes.push_back(static_cast<std::int16_t>(i));
      return;
    }
  codes.push_back(static_cast<std::int16_t>(names.size()));
  names.emplace_back(name);
}

LogTables read_log_tables(const std::string& path) {
  MatchLogReader reader(path);
  LogTables out;
  out.header = reader.header();
  EventColumns events(out.events);
  json record;
  while (reader.next(record)) {
    const std::string& type = record["type"].get_ref<const std::string&>();
    if (type == "summary") {
      out.summary = std::move(record);
      continue;
    }
    const double t = number(record, "t", reader.where());
    if (type == "frame")
      add_frame(record, t, out.robots, out.ball, reader.where());
    else if (type == "event")
      events.add(record, t);
  }
  events.finish();
  return out;
}

}  // namespace mslsim
