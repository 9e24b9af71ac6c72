// Fitting the learned corner selector (docs/corners.md "A selector that learns"): per play, push
// and ball handling, an L2-regularised logistic regression of the play's success on the
// standardised decision-time features, its strength chosen by k-fold cross-validation with the
// folds grouped by situation (the draws of one situation never straddle training and test), and
// the cross-validated figures: log loss and Brier per play, and the policy value of choosing the
// play with the higher predicted success on the held-out folds. The model is written as
// mslsim.corner_model/1 (docs/schemas/corner_model.json), read by
// matches/config/corner_model_file.h and evaluated by agents/corner_model.h.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "matches/corners/corner_training_set.h"

namespace mslsim {

// A feature matrix's mean and standard deviation per column over its finite values (a column
// without spread gets 1, one without values mean 0).
struct Standardiser {
  Eigen::VectorXd mean, sd;
};
Standardiser standardiser_of(const Eigen::MatrixXd& x);
// (x - mean) / sd per column; a value that is not finite becomes 0 (its column's mean).
Eigen::MatrixXd standardised(const Standardiser& s, const Eigen::MatrixXd& x);

// The minimiser of (1/n) sum_i [log(1 + e^{z_i}) - y_i z_i] + lambda / 2 |w|^2 with
// z_i = b + w . x_i (the intercept b unpenalised), by NLopt's L-BFGS on the analytic gradient
// (1/n) X^T (p - y) + lambda w, (1/n) sum (p - y).
struct LogisticFit {
  double intercept = 0.0;
  Eigen::VectorXd coef;
};
LogisticFit fit_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double lambda);
Eigen::VectorXd logistic_predict(const LogisticFit& fit, const Eigen::MatrixXd& x);

struct LearnOptions {
  int folds = 5;                                             // k of the cross-validation
  std::vector<double> lambdas{1e-4, 1e-3, 1e-2, 1e-1, 1.0};  // the grid of L2 strengths
};

// The model (mslsim.corner_model/1) fitted on all of `set` with each play's strength that has the
// least cross-validated log loss, with the training inputs and the cross-validated figures.
// InputError when a play has no goal, or only goals, or there are fewer situations than folds.
nlohmann::json learn_corner_model(const TrainingSet& set, const LearnOptions& options);

// The short table `mslsim learn corner-selector` prints.
std::string corner_model_table(const nlohmann::json& model);

}  // namespace mslsim
