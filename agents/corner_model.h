// A learned corner selector (docs/corners.md "A selector that learns"): per play, push and
// ball handling, a logistic regression of the play's success on the decision-time features
// (agents/corner_features.h), standardised. Auto's corner decision then chooses the play with
// the higher predicted success, from the same features the robots knew at the decision. The
// model is fitted by `mslsim learn corner-selector` (matches/corners/corner_model_fit.h) and
// read from its file by matches/config/corner_model_file.h; here it is only evaluated.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "agents/corner_features.h"
#include "agents/params.h"

namespace mslsim::agents {

// One play's regression: p = 1 / (1 + exp(-(intercept + sum_j coef_j (x_j - mean_j) / sd_j))).
struct CornerPlayModel {
  double intercept = 0.0;
  std::vector<double> coef, mean, sd;  // one per feature of the model, in its order
  double lambda = 0.0;                 // the L2 strength it was fitted with
};

struct CornerModel {
  std::vector<int> features;  // indices into corner_feature_fields(), increasing
  CornerPlayModel push, handle;
};

// The play's predicted success for the feature values `x` (the model's features, in order). A
// value that could not be measured (NaN, as a result's null) counts as its training mean.
double predicted_success(const CornerPlayModel& m, std::span<const double> x);

// The model's features taken from a decision's features.
std::vector<double> model_inputs(const CornerModel& model, const CornerFeatures& f);

// The play with the higher predicted success: the push when it is strictly higher, else the
// pass (ball handling).
Skill corner_model_choice(const CornerModel& model, const CornerFeatures& f);

}  // namespace mslsim::agents
