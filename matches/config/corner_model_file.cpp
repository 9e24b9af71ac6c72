#include "matches/config/corner_model_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "matches/config/config.h"
#include "matches/config/guarded_json.h"
#include "matches/config/json_schema.h"

namespace mslsim {

using nlohmann::json;

namespace {

std::vector<double> numbers(const json& play, const char* field, std::size_t n,
                            const std::string& where) {
  if (!play.contains(field) || !play[field].is_array() || play[field].size() != n)
    throw InputError(where + "." + field + ": expected an array of " + std::to_string(n) +
                     " numbers (one per feature)");
  std::vector<double> v;
  for (const json& x : play[field]) {
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      throw InputError(where + "." + field + ": expected finite numbers, got " + x.dump());
    v.push_back(x.get<double>());
  }
  return v;
}

agents::CornerPlayModel play_model(const json& doc, const char* play, std::size_t n,
                                   std::string_view source) {
  const std::string where = std::string(source) + ": plays." + play;
  if (!doc.contains("plays") || !doc["plays"].is_object() || !doc["plays"].contains(play) ||
      !doc["plays"][play].is_object())
    throw InputError(where + ": missing (expected an object per play, push and handle)");
  const json& p = doc["plays"][play];
  agents::CornerPlayModel m;
  for (const char* field : {"intercept", "lambda"})
    if (!p.contains(field) || !p[field].is_number() || !std::isfinite(p[field].get<double>()))
      throw InputError(where + "." + field + ": expected a finite number");
  m.intercept = p["intercept"].get<double>();
  m.lambda = p["lambda"].get<double>();
  m.coef = numbers(p, "coef", n, where);
  m.mean = numbers(p, "mean", n, where);
  m.sd = numbers(p, "sd", n, where);
  for (double sd : m.sd)
    if (!(sd > 0.0)) throw InputError(where + ".sd: expected positive standard deviations");
  return m;
}

}  // namespace

agents::CornerModel corner_model_from_json(const json& doc, std::string_view source) {
  const std::string src(source);
  if (!doc.is_object() || !doc.contains("schema") ||
      doc["schema"] != std::string(kCornerModelSchema))
    throw InputError(src + ": not a corner model (expected schema " +
                     std::string(kCornerModelSchema) + ")");
  if (const auto bad = schema_violation(doc, embedded_schema("corner_model")))
    throw InputError(src + ": " + *bad + " (docs/schemas/corner_model.json)");
  if (!doc.contains("features") || !doc["features"].is_array() || doc["features"].empty())
    throw InputError(src + ": features: expected a non-empty array of feature names");
  const auto fields = agents::corner_feature_fields();
  agents::CornerModel model;
  int last = -1;
  for (const json& name : doc["features"]) {
    if (!name.is_string()) throw InputError(src + ": features: expected names, got " + name.dump());
    int index = -1;
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (name.get<std::string>() == fields[i].name) index = static_cast<int>(i);
    if (index < 0)
      throw InputError(src + ": feature '" + name.get<std::string>() +
                       "' is not one this binary knows (docs/corners.md)");
    if (index <= last)
      throw InputError(src + ": feature '" + name.get<std::string>() +
                       "' is out of this binary's order (or twice): retrain the model");
    last = index;
    model.features.push_back(index);
  }
  const std::size_t n = model.features.size();
  model.push = play_model(doc, "push", n, source);
  model.handle = play_model(doc, "handle", n, source);
  return model;
}

CornerModelFile load_corner_model(const std::string& path, std::string_view source) {
  const std::string label = std::string(source) + ": corner model '" + path + "'";
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) throw InputError(label + ": cannot be read");
  const json doc = read_guarded_json(text.str(), label);
  return {std::make_shared<const agents::CornerModel>(corner_model_from_json(doc, label)),
          config_hash_of(doc)};
}

}  // namespace mslsim
