#include "agents/corner_model.h"

#include <cmath>

namespace mslsim::agents {

double predicted_success(const CornerPlayModel& m, std::span<const double> x) {
  double z = m.intercept;
  for (std::size_t j = 0; j < m.coef.size(); ++j)
    if (std::isfinite(x[j])) z += m.coef[j] * (x[j] - m.mean[j]) / m.sd[j];
  // The logistic function, written so that neither branch overflows.
  return z >= 0.0 ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z) / (1.0 + std::exp(z));
}

std::vector<double> model_inputs(const CornerModel& model, const CornerFeatures& f) {
  const auto fields = corner_feature_fields();
  std::vector<double> x;
  x.reserve(model.features.size());
  for (const int i : model.features) x.push_back(f.*(fields[static_cast<std::size_t>(i)].member));
  return x;
}

Skill corner_model_choice(const CornerModel& model, const CornerFeatures& f) {
  const std::vector<double> x = model_inputs(model, f);
  return predicted_success(model.push, x) > predicted_success(model.handle, x) ? Skill::Push
                                                                               : Skill::Pass;
}

}  // namespace mslsim::agents
