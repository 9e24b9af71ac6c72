// A learned corner selector's file (schema "mslsim.corner_model/1", docs/schemas/corner_model.json,
// written by `mslsim learn corner-selector`), read and checked here and nowhere else: the team key
// agents.skill_selector.corner_model names it (relative to the team file that names it).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "agents/corner_model.h"

namespace mslsim {

inline constexpr std::string_view kCornerModelSchema = "mslsim.corner_model/1";
inline constexpr std::string_view kCornerModelKey = "agents.skill_selector.corner_model";

// The model in a parsed document. InputError "<source>: <what>" when it is of another schema,
// lacks a field, has one of the wrong type or size, a standard deviation that is not positive,
// or features this binary does not know or in another order than its own
// (agents::corner_feature_fields()).
agents::CornerModel corner_model_from_json(const nlohmann::json& doc, std::string_view source);

// A model file read (guarded: malformed JSON and duplicate keys are refused) and checked, and the
// digest of its content (what a configuration hash covers).
struct CornerModelFile {
  std::shared_ptr<const agents::CornerModel> model;
  std::string digest;
};
CornerModelFile load_corner_model(const std::string& path, std::string_view source);

}  // namespace mslsim
