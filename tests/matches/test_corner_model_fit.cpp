// The learned corner selector's fit (matches/corners/corner_model_fit.h) and its evaluation
// (agents/corner_model.h): the L-BFGS fit against Newton's iterations on the same penalised log
// loss (a second method, by Eigen's LDLT), the coefficients' signs and sizes on data drawn from a
// known logistic model, worked predictions, the standardiser on a column with gaps, and the
// cross-validated policy on a synthetic training set whose best play is known per situation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

#include "agents/corner_features.h"
#include "agents/corner_model.h"
#include "matches/config/config.h"
#include "matches/config/corner_model_file.h"
#include "matches/corners/corner_model_fit.h"

namespace mslsim {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using nlohmann::json;

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }

// n rows of d standard normal features and outcomes drawn from P(y) = logistic(b + w . x).
struct Drawn {
  MatrixXd x;
  VectorXd y;
};
Drawn draw_logistic(int n, double b, const VectorXd& w, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Drawn d{MatrixXd(n, w.size()), VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < w.size(); ++j) d.x(i, j) = normal(rng);
    d.y[i] = u(rng) < logistic(b + d.x.row(i).dot(w)) ? 1.0 : 0.0;
  }
  return d;
}

// Newton's method on (1/n) sum log-loss + lambda/2 |w|^2 (intercept unpenalised): the Hessian
// (1/n) X1^T S X1 + lambda diag(0, 1, .., 1), solved by LDLT, from zero.
VectorXd newton(const MatrixXd& x, const VectorXd& y, double lambda) {
  const Eigen::Index n = x.rows(), d = x.cols();
  MatrixXd x1(n, d + 1);
  x1 << VectorXd::Ones(n), x;
  VectorXd theta = VectorXd::Zero(d + 1);
  MatrixXd penalty = lambda * MatrixXd::Identity(d + 1, d + 1);
  penalty(0, 0) = 0.0;
  for (int it = 0; it < 50; ++it) {
    const VectorXd p = (x1 * theta).unaryExpr(&logistic);
    const VectorXd grad = x1.transpose() * (p - y) / static_cast<double>(n) + penalty * theta;
    const VectorXd s = (p.array() * (1.0 - p.array())).matrix();
    const MatrixXd h = x1.transpose() * s.asDiagonal() * x1 / static_cast<double>(n) + penalty;
    theta -= h.ldlt().solve(grad);
  }
  return theta;
}

TEST(CornerModelFit, LbfgsAgreesWithNewtonOnTwoFeatures) {
  VectorXd w(2);
  w << 1.5, -0.8;
  for (const double lambda : {1e-4, 1e-2, 0.3}) {
    const Drawn d = draw_logistic(400, -0.5, w, 7);
    const LogisticFit fit = fit_logistic(d.x, d.y, lambda);
    const VectorXd theta = newton(d.x, d.y, lambda);
    EXPECT_NEAR(fit.intercept, theta[0], 1e-5) << lambda;
    EXPECT_NEAR(fit.coef[0], theta[1], 1e-5) << lambda;
    EXPECT_NEAR(fit.coef[1], theta[2], 1e-5) << lambda;
  }
}

TEST(CornerModelFit, RecoversAKnownModelsSignsAndSizes) {
  VectorXd w(3);
  w << 2.0, -1.0, 0.0;
  const Drawn d = draw_logistic(20000, 0.5, w, 3);
  const LogisticFit fit = fit_logistic(d.x, d.y, 1e-6);
  // 20000 rows: the maximum-likelihood estimate's standard error is about 0.03 here.
  EXPECT_NEAR(fit.intercept, 0.5, 0.1);
  EXPECT_NEAR(fit.coef[0], 2.0, 0.15);
  EXPECT_NEAR(fit.coef[1], -1.0, 0.1);
  EXPECT_NEAR(fit.coef[2], 0.0, 0.1);
  // A strong penalty shrinks every slope towards 0, keeping its sign.
  const LogisticFit shrunk = fit_logistic(d.x, d.y, 1.0);
  EXPECT_GT(shrunk.coef[0], 0.0);
  EXPECT_LT(shrunk.coef[0], fit.coef[0]);
  EXPECT_LT(shrunk.coef[1], 0.0);
  EXPECT_GT(shrunk.coef[1], fit.coef[1]);
}

TEST(CornerModelFit, WorkedPredictions) {
  agents::CornerPlayModel m{0.0, {1.0, -2.0}, {2.0, 0.0}, {2.0, 1.0}, 0.0};
  // z = (4 - 2) / 2 - 2 (0.5 - 0) / 1 = 0: one half.
  EXPECT_NEAR(agents::predicted_success(m, std::vector<double>{4.0, 0.5}), 0.5, 1e-15);
  // z = 1 (the second feature unmeasured: its mean): 1 / (1 + e^-1).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NEAR(agents::predicted_success(m, std::vector<double>{4.0, nan}), 0.7310585786300049,
              1e-15);
  // Far out both ways without overflow.
  m.intercept = 800.0;
  EXPECT_EQ(agents::predicted_success(m, std::vector<double>{2.0, 0.0}), 1.0);
  m.intercept = -800.0;
  EXPECT_EQ(agents::predicted_success(m, std::vector<double>{2.0, 0.0}), 0.0);
}

TEST(CornerModelFit, StandardiserSkipsGapsAndConstantColumns) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MatrixXd x(4, 2);
  x << 1.0, 5.0, 3.0, 5.0, nan, 5.0, 5.0, 5.0;
  const Standardiser s = standardiser_of(x);
  EXPECT_DOUBLE_EQ(s.mean[0], 3.0);  // of 1, 3, 5
  EXPECT_DOUBLE_EQ(s.sd[0], std::sqrt(8.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.mean[1], 5.0);
  EXPECT_DOUBLE_EQ(s.sd[1], 1.0);  // no spread: 1
  const MatrixXd z = standardised(s, x);
  EXPECT_DOUBLE_EQ(z(2, 0), 0.0);  // the gap is the mean
  EXPECT_DOUBLE_EQ(z(0, 0), -2.0 / std::sqrt(8.0 / 3.0));
}

// Situations whose first feature says which play scores: the push where it is positive, ball
// handling where it is negative (each in 9 of 10 draws), the other play in 1 of 10. Every other
// feature is noise. Choosing by the model then scores about 0.9, either forced play about 0.5.
TrainingSet synthetic_set(int situations, int draws, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TrainingSet set;
  for (const auto& f : agents::corner_feature_fields()) set.features.push_back(f.name);
  const std::size_t d = set.features.size();
  for (int s = 0; s < situations; ++s) {
    std::vector<double> x(d);
    for (double& v : x) v = normal(rng);
    for (int k = 0; k < draws; ++k) {
      TrainingUnit t;
      t.situation = s;
      t.draw = k;
      t.push_x = t.handle_x = x;
      t.push_goal = u(rng) < (x[0] > 0.0 ? 0.9 : 0.1);
      t.handle_goal = u(rng) < (x[0] > 0.0 ? 0.1 : 0.9);
      set.units.push_back(t);
    }
  }
  set.situations = situations;
  return set;
}

TEST(CornerModelFit, TheCrossValidatedPolicyFindsTheBetterPlay) {
  const TrainingSet set = synthetic_set(300, 2, 5);
  const json model = learn_corner_model(set, {});
  EXPECT_EQ(model["schema"], "mslsim.corner_model/1");
  const json& cv = model["cv"];
  EXPECT_GT(cv["policy"]["rate"].get<double>(), 0.8);
  EXPECT_LT(cv["forced_push"]["rate"].get<double>(), 0.65);
  EXPECT_LT(cv["forced_handle"]["rate"].get<double>(), 0.65);
  EXPECT_LT(cv["policy_vs_better_forced"]["mcnemar_p"].get<double>(), 1e-6);
  EXPECT_TRUE(cv["auto"].is_null());  // no auto in the set
  for (const char* play : {"push", "handle"})
    EXPECT_LT(cv["plays"][play]["log_loss"].get<double>(),
              cv["plays"][play]["base_log_loss"].get<double>())
        << play;
  // The first feature's coefficient: positive for the push, negative for handling, the largest.
  const json& push = model["plays"]["push"];
  const json& handle = model["plays"]["handle"];
  EXPECT_GT(push["coef"][0].get<double>(), 0.5);
  EXPECT_LT(handle["coef"][0].get<double>(), -0.5);
  for (std::size_t j = 1; j < set.features.size(); ++j)
    EXPECT_LT(std::abs(push["coef"][j].get<double>()), push["coef"][0].get<double>()) << j;

  // The model as its file reads it chooses the push where the first feature is positive.
  const agents::CornerModel m = corner_model_from_json(model, "test");
  EXPECT_EQ(m.features.size(), set.features.size());
  agents::CornerFeatures f;
  const auto fields = agents::corner_feature_fields();
  f.*(fields[0].member) = 1.5;
  EXPECT_EQ(agents::corner_model_choice(m, f), agents::Skill::Push);
  f.*(fields[0].member) = -1.5;
  EXPECT_EQ(agents::corner_model_choice(m, f), agents::Skill::Pass);
}

TEST(CornerModelFit, NothingToLearnIsNamed) {
  TrainingSet set = synthetic_set(20, 1, 2);
  for (auto& u : set.units) u.push_goal = false;
  try {
    learn_corner_model(set, {});
    FAIL() << "a play without a goal was learned from";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("forced push never scored"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(learn_corner_model(synthetic_set(3, 2, 2), {}),
               InputError);  // 3 situations, 5 folds
}

// A bad model document: each named, never taken for a model.
TEST(CornerModelFit, BadModelDocumentsAreNamed) {
  const json good = learn_corner_model(synthetic_set(60, 2, 9), {});
  EXPECT_NO_THROW(corner_model_from_json(good, "m"));
  auto expect_bad = [&](json doc, const std::string& what) {
    try {
      corner_model_from_json(doc, "model 'm.json'");
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("model 'm.json'"), std::string::npos) << e.what();
    }
  };
  json j = good;
  j["schema"] = "mslsim.corners/1";
  expect_bad(j, "not a corner model");
  j = good;
  j["features"][3] = "wind_speed";
  expect_bad(j, "'wind_speed' is not one this binary knows");
  j = good;
  std::swap(j["features"][0], j["features"][1]);
  expect_bad(j, "out of this binary's order");
  j = good;
  j["plays"]["push"]["coef"].erase(0);
  expect_bad(j, "plays.push.coef");
  j = good;
  j["plays"]["handle"]["sd"][2] = 0.0;
  expect_bad(j, "positive standard deviations");
  j = good;
  j["plays"].erase("handle");
  expect_bad(j, "handle");
}

}  // namespace
}  // namespace mslsim
