#include "matches/corners/corner_model_fit.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlopt.h>

#include "matches/config/config.h"
#include "matches/config/corner_model_file.h"
#include "matches/corners/corner_analysis.h"
#include "matches/p_value_text.h"
#include "matches/statistics.h"

namespace mslsim {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using nlohmann::json;

namespace {

// Predictions this close to 0 or 1 are scored as that far from them: a held-out log loss stays
// finite when a play's training folds make it certain.
constexpr double kProbabilityFloor = 1e-12;
// The intercept's search range (logits): wide enough for any rate one in e^50 from 0 or 1, and
// a bound when a fold's training rows hold no goal (its optimum is then -infinity).
constexpr double kInterceptBound = 50.0;
// L-BFGS stops when an iteration changes the objective by less than this fraction of it, or
// after this many evaluations (far more than a 36-parameter problem needs).
constexpr double kRelativeTolerance = 1e-12;
constexpr int kMaxEvaluations = 20000;

double softplus(double z) {
  return z > 0.0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z));
}

struct Problem {
  const MatrixXd& x;
  const VectorXd& y;
  double lambda;
};

// The penalised mean log loss and its gradient (the logistic regression's, with L2 on w).
double objective(unsigned n, const double* theta, double* grad, void* data) {
  const Problem& p = *static_cast<const Problem*>(data);
  const Eigen::Map<const VectorXd> w(theta + 1, n - 1);
  const VectorXd z = (p.x * w).array() + theta[0];
  const double rows = static_cast<double>(p.x.rows());
  double loss = 0.0;
  VectorXd residual(z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    loss += softplus(z[i]) - p.y[i] * z[i];
    residual[i] = sigmoid(z[i]) - p.y[i];
  }
  if (grad) {
    grad[0] = residual.sum() / rows;
    Eigen::Map<VectorXd> g(grad + 1, n - 1);
    g = p.x.transpose() * residual / rows + p.lambda * w;
  }
  return loss / rows + 0.5 * p.lambda * w.squaredNorm();
}

double log_loss(double p, double y) {
  const double q = std::clamp(p, kProbabilityFloor, 1.0 - kProbabilityFloor);
  return -(y * std::log(q) + (1.0 - y) * std::log(1.0 - q));
}

MatrixXd rows_of(const MatrixXd& x, const std::vector<Eigen::Index>& rows) {
  MatrixXd out(static_cast<Eigen::Index>(rows.size()), x.cols());
  for (std::size_t i = 0; i < rows.size(); ++i)
    out.row(static_cast<Eigen::Index>(i)) = x.row(rows[i]);
  return out;
}
VectorXd rows_of(const VectorXd& y, const std::vector<Eigen::Index>& rows) {
  VectorXd out(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) out[static_cast<Eigen::Index>(i)] = y[rows[i]];
  return out;
}

// A play's regression fitted on some rows of raw features: the standardiser and the fit.
struct PlayFit {
  Standardiser standard;
  LogisticFit fit;
  VectorXd predict(const MatrixXd& raw) const {
    return logistic_predict(fit, standardised(standard, raw));
  }
};
PlayFit fit_play(const MatrixXd& raw, const VectorXd& y, double lambda) {
  PlayFit f;
  f.standard = standardiser_of(raw);
  f.fit = fit_logistic(standardised(f.standard, raw), y, lambda);
  return f;
}

struct Folds {
  std::vector<std::vector<Eigen::Index>> train, test;
};
// Situation s is in fold s mod k: every draw of a situation in the same fold.
Folds grouped_folds(const TrainingSet& set, int k) {
  Folds f{std::vector<std::vector<Eigen::Index>>(static_cast<std::size_t>(k)),
          std::vector<std::vector<Eigen::Index>>(static_cast<std::size_t>(k))};
  for (std::size_t i = 0; i < set.units.size(); ++i) {
    const int fold = set.units[i].situation % k;
    for (int j = 0; j < k; ++j)
      (j == fold ? f.test : f.train)[static_cast<std::size_t>(j)].push_back(
          static_cast<Eigen::Index>(i));
  }
  return f;
}

struct PlayData {
  const char* name;
  MatrixXd x;
  VectorXd y;
};

json play_model_json(const PlayFit& f, double lambda) {
  auto vec = [](const VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  return {{"intercept", f.fit.intercept},
          {"coef", vec(f.fit.coef)},
          {"mean", vec(f.standard.mean)},
          {"sd", vec(f.standard.sd)},
          {"lambda", lambda}};
}

}  // namespace

Standardiser standardiser_of(const MatrixXd& x) {
  Standardiser s{VectorXd::Zero(x.cols()), VectorXd::Ones(x.cols())};
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      if (std::isfinite(x(i, j))) {
        sum += x(i, j);
        ++n;
      }
    if (n == 0) continue;
    const double m = sum / n;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      if (std::isfinite(x(i, j))) sum2 += (x(i, j) - m) * (x(i, j) - m);
    const double sd = std::sqrt(sum2 / n);
    s.mean[j] = m;
    s.sd[j] = sd > 0.0 ? sd : 1.0;
  }
  return s;
}

MatrixXd standardised(const Standardiser& s, const MatrixXd& x) {
  MatrixXd z(x.rows(), x.cols());
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < x.cols(); ++j)
      z(i, j) = std::isfinite(x(i, j)) ? (x(i, j) - s.mean[j]) / s.sd[j] : 0.0;
  return z;
}

LogisticFit fit_logistic(const MatrixXd& x, const VectorXd& y, double lambda) {
  const auto n = static_cast<unsigned>(x.cols() + 1);
  std::vector<double> theta(n, 0.0), lo(n, -HUGE_VAL), hi(n, HUGE_VAL);
  const double rate = std::clamp(y.mean(), 1e-6, 1.0 - 1e-6);
  theta[0] = std::log(rate / (1.0 - rate));  // the start: the rate's logit, no slope
  lo[0] = -kInterceptBound;
  hi[0] = kInterceptBound;
  Problem problem{x, y, lambda};
  nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, n);
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, &objective, &problem);
  nlopt_set_ftol_rel(opt, kRelativeTolerance);
  nlopt_set_maxeval(opt, kMaxEvaluations);
  double value = 0.0;
  const nlopt_result r = nlopt_optimize(opt, theta.data(), &value);
  nlopt_destroy(opt);
  // Round-off limits the last digits near the optimum: the point found is still the minimiser.
  if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED)
    throw std::runtime_error("logistic fit: NLopt L-BFGS failed (" + std::to_string(r) + ")");
  LogisticFit fit;
  fit.intercept = theta[0];
  fit.coef = Eigen::Map<const VectorXd>(theta.data() + 1, n - 1);
  return fit;
}

VectorXd logistic_predict(const LogisticFit& fit, const MatrixXd& x) {
  const VectorXd z = (x * fit.coef).array() + fit.intercept;
  return z.unaryExpr(&sigmoid);
}

json learn_corner_model(const TrainingSet& set, const LearnOptions& options) {
  const auto n = static_cast<Eigen::Index>(set.units.size());
  const auto d = static_cast<Eigen::Index>(set.features.size());
  if (set.situations < options.folds)
    throw InputError("learn: " + std::to_string(set.situations) + " situations, fewer than the " +
                     std::to_string(options.folds) + " folds (--folds)");
  PlayData push{"push", MatrixXd(n, d), VectorXd(n)}, handle{"handle", MatrixXd(n, d), VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const TrainingUnit& u = set.units[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < d; ++j) {
      push.x(i, j) = u.push_x[static_cast<std::size_t>(j)];
      handle.x(i, j) = u.handle_x[static_cast<std::size_t>(j)];
    }
    push.y[i] = u.push_goal;
    handle.y[i] = u.handle_goal;
  }
  for (const PlayData* p : {&push, &handle}) {
    const double goals = p->y.sum();
    if (goals == 0.0 || goals == static_cast<double>(n))
      throw InputError(std::string("learn: forced ") + p->name +
                       (goals == 0.0 ? " never scored" : " always scored") +
                       " in the results: nothing to learn");
  }
  const Folds folds = grouped_folds(set, options.folds);
  const auto k = static_cast<std::size_t>(options.folds);

  // Per play: the held-out log loss of every strength; the best's held-out predictions.
  json cv_plays = json::object();
  std::map<std::string, double> best_lambda;
  std::map<std::string, VectorXd> held_out;
  for (const PlayData* p : {&push, &handle}) {
    json by_lambda = json::array();
    double best = HUGE_VAL;
    for (const double lambda : options.lambdas) {
      VectorXd pred(n);
      for (std::size_t f = 0; f < k; ++f) {
        const PlayFit fit =
            fit_play(rows_of(p->x, folds.train[f]), rows_of(p->y, folds.train[f]), lambda);
        const VectorXd q = fit.predict(rows_of(p->x, folds.test[f]));
        for (std::size_t i = 0; i < folds.test[f].size(); ++i)
          pred[folds.test[f][i]] = q[static_cast<Eigen::Index>(i)];
      }
      double loss = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) loss += log_loss(pred[i], p->y[i]);
      loss /= static_cast<double>(n);
      by_lambda.push_back({{"lambda", lambda}, {"log_loss", loss}});
      if (loss < best) {  // the first (weakest) of equal losses
        best = loss;
        best_lambda[p->name] = lambda;
        held_out[p->name] = pred;
      }
    }
    // The baseline: each fold's training rate as the prediction, no feature used.
    double base = 0.0;
    for (std::size_t f = 0; f < k; ++f) {
      const double rate = rows_of(p->y, folds.train[f]).mean();
      for (const Eigen::Index i : folds.test[f]) base += log_loss(rate, p->y[i]);
    }
    const VectorXd& pred = held_out[p->name];
    cv_plays[p->name] = {{"lambda", best_lambda[p->name]},
                         {"log_loss", best},
                         {"brier", (pred - p->y).squaredNorm() / static_cast<double>(n)},
                         {"base_log_loss", base / static_cast<double>(n)},
                         {"by_lambda", by_lambda}};
  }

  // The policy on held-out folds: both plays' models of the other folds, on the features the
  // decision was made on (the forced push's: both forced plays decide on the same view).
  std::vector<bool> choose_push(static_cast<std::size_t>(n));
  for (std::size_t f = 0; f < k; ++f) {
    const PlayFit pf = fit_play(rows_of(push.x, folds.train[f]), rows_of(push.y, folds.train[f]),
                                best_lambda["push"]);
    const PlayFit hf = fit_play(rows_of(handle.x, folds.train[f]),
                                rows_of(handle.y, folds.train[f]), best_lambda["handle"]);
    const MatrixXd test = rows_of(push.x, folds.test[f]);
    const VectorXd pp = pf.predict(test), ph = hf.predict(test);
    for (std::size_t i = 0; i < folds.test[f].size(); ++i)
      choose_push[static_cast<std::size_t>(folds.test[f][i])] =
          pp[static_cast<Eigen::Index>(i)] > ph[static_cast<Eigen::Index>(i)];
  }
  std::int64_t policy = 0, pushes = 0, push_goals = 0, handle_goals = 0, auto_goals = 0, oracle = 0;
  bool with_auto = true;
  std::map<int, std::pair<std::int64_t, std::int64_t>> per_situation;
  for (std::size_t i = 0; i < set.units.size(); ++i) {
    const TrainingUnit& u = set.units[i];
    policy += choose_push[i] ? u.push_goal : u.handle_goal;
    pushes += choose_push[i];
    push_goals += u.push_goal;
    handle_goals += u.handle_goal;
    with_auto = with_auto && u.auto_goal.has_value();
    auto_goals += u.auto_goal.value_or(false);
    per_situation[u.situation].first += u.push_goal;
    per_situation[u.situation].second += u.handle_goal;
  }
  for (const auto& [_, g] : per_situation) oracle += std::max(g.first, g.second);
  const bool better_push = push_goals >= handle_goals;
  PairedTable vs;
  for (std::size_t i = 0; i < set.units.size(); ++i) {
    const TrainingUnit& u = set.units[i];
    vs.add(choose_push[i] ? u.push_goal : u.handle_goal, better_push ? u.push_goal : u.handle_goal);
  }
  const Interval ci = vs.difference_ci95();
  json cv = {{"folds", options.folds},
             {"grouped_by", "situation"},
             {"lambdas", options.lambdas},
             {"plays", cv_plays},
             {"policy", rate_json(policy, n)},
             {"policy_push_chosen", pushes},
             {"forced_push", rate_json(push_goals, n)},
             {"forced_handle", rate_json(handle_goals, n)},
             {"auto", with_auto ? rate_json(auto_goals, n) : json(nullptr)},
             {"oracle", rate_json(oracle, n)},
             {"policy_vs_better_forced",
              {{"better_forced", better_push ? "push" : "handle"},
               {"both", vs.both},
               {"policy_only", vs.a_only},
               {"forced_only", vs.b_only},
               {"neither", vs.neither},
               {"difference", vs.difference()},
               {"difference_ci95", {ci.lo, ci.hi}},
               {"mcnemar_p", vs.mcnemar_p()}}}};

  json plays = json::object();
  for (const PlayData* p : {&push, &handle})
    plays[p->name] =
        play_model_json(fit_play(p->x, p->y, best_lambda[p->name]), best_lambda[p->name]);
  return {{"schema", std::string(kCornerModelSchema)},
          {"features", set.features},
          {"plays", plays},
          {"training",
           {{"results", set.inputs},
            {"units", n},
            {"situations", set.situations},
            {"goals", {{"push", push_goals}, {"handle", handle_goals}}}}},
          {"cv", cv}};
}

std::string corner_model_table(const json& model) {
  const json& cv = model["cv"];
  std::ostringstream out;
  out << std::fixed;
  out << "corner model: " << model["features"].size() << " features, " << model["training"]["units"]
      << " paired units (" << model["training"]["situations"] << " situations x draws) from "
      << model["training"]["results"].size() << " result(s); " << cv["folds"]
      << " folds by situation\n";
  out << "play     lambda   cv log loss  (no features)  cv Brier\n";
  for (const char* play : {"push", "handle"}) {
    const json& p = cv["plays"][play];
    std::ostringstream lambda;
    lambda << p["lambda"].get<double>();  // the grid's spelling: 0.0001, 1e-06
    out << std::left << std::setw(8) << play << std::right << " " << std::setw(7) << lambda.str()
        << "  " << std::setprecision(4) << std::setw(11) << p["log_loss"].get<double>() << "  "
        << std::setw(13) << p["base_log_loss"].get<double>() << "  " << std::setw(8)
        << p["brier"].get<double>() << "\n";
  }
  auto line = [&](const char* name, const json& r) {
    if (r.is_null()) return;
    out << std::left << std::setw(34) << name << std::right << std::setw(6)
        << r["goals"].get<std::int64_t>() << " of " << r["episodes"].get<std::int64_t>() << "  "
        << std::setprecision(1) << std::setw(5) << 100.0 * r["rate"].get<double>() << "%  ["
        << std::setprecision(3) << r["ci95"][0].get<double>() << ", " << r["ci95"][1].get<double>()
        << "]\n";
  };
  line("cv policy (higher predicted play)", cv["policy"]);
  line("forced push", cv["forced_push"]);
  line("forced handle", cv["forced_handle"]);
  line("auto (the thesis' selector)", cv["auto"]);
  line("per-situation oracle (in sample)", cv["oracle"]);
  const json& v = cv["policy_vs_better_forced"];
  out << "cv policy chose push in " << cv["policy_push_chosen"] << " of "
      << cv["policy"]["episodes"] << "; vs the better forced play ("
      << v["better_forced"].get<std::string>() << "): policy only " << v["policy_only"]
      << ", forced only " << v["forced_only"] << ", difference " << std::setprecision(1)
      << 100.0 * v["difference"].get<double>() << "% ["
      << 100.0 * v["difference_ci95"][0].get<double>() << ", "
      << 100.0 * v["difference_ci95"][1].get<double>() << "], exact McNemar p "
      << p_value_phrase(v["mcnemar_p"].get<double>()) << "\n";
  return out.str();
}

}  // namespace mslsim
