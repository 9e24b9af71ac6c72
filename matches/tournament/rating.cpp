#include "matches/tournament/rating.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include "matches/statistics.h"

namespace mslsim {

namespace {

constexpr double kZ95 = 1.959963984540054;  // standard normal 97.5% quantile
constexpr int kMaxNewtonSteps = 200;
constexpr int kMaxHalvings = 60;
// Converged when every score equation sum_j (W_ij - N_ij p_ij) = 0 holds to this, relative to
// the games played (a score is a count of games).
constexpr double kScoreTolerance = 1e-11;
// Near the maximum a Newton step changes the log-likelihood by less than its rounding (a sum of
// games' terms): a change within this relative margin is not a descent.
constexpr double kLikelihoodRounding = 1e-13;

double log_sigmoid(double x) {
  return x >= 0 ? -std::log1p(std::exp(-x)) : x - std::log1p(std::exp(x));
}

// Scores W (W(i, j): i's wins + half draws against j) and games N (symmetric), virtual draws in.
struct Tallies {
  Eigen::MatrixXd wins, games;
};

Tallies tallies(int n, const std::vector<PairRecord>& records, double prior_draws) {
  if (!(prior_draws >= 0.0) || !std::isfinite(prior_draws))
    throw std::invalid_argument("Bradley-Terry: prior_draws must be finite and >= 0");
  Tallies t{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  for (const auto& r : records) {
    if (r.a < 0 || r.b < 0 || r.a >= n || r.b >= n || r.a == r.b)
      throw std::invalid_argument("Bradley-Terry: a record names teams " + std::to_string(r.a) +
                                  " and " + std::to_string(r.b) + " of " + std::to_string(n));
    if (!(r.games >= 0.0) || !(r.a_score >= 0.0) || r.a_score > r.games || !std::isfinite(r.games))
      throw std::invalid_argument("Bradley-Terry: a record's score must lie in [0, games]");
    t.wins(r.a, r.b) += r.a_score;
    t.wins(r.b, r.a) += r.games - r.a_score;
    t.games(r.a, r.b) += r.games;
    t.games(r.b, r.a) += r.games;
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) {
        t.wins(i, j) += 0.5 * prior_draws;
        t.games(i, j) += prior_draws;
      }
  return t;
}

// Ford (1957): a finite maximum exists iff for every split of the teams in two, each side
// scored against the other, i.e. the graph i -> j when W(i, j) > 0 is strongly connected.
bool strongly_connected(const Eigen::MatrixXd& wins) {
  const auto n = wins.rows();
  for (bool reversed : {false, true}) {
    std::vector<bool> seen(static_cast<std::size_t>(n), false);
    std::vector<Eigen::Index> stack{0};
    seen[0] = true;
    while (!stack.empty()) {
      const Eigen::Index i = stack.back();
      stack.pop_back();
      for (Eigen::Index j = 0; j < n; ++j) {
        const double w = reversed ? wins(j, i) : wins(i, j);
        if (w > 0.0 && !seen[static_cast<std::size_t>(j)]) {
          seen[static_cast<std::size_t>(j)] = true;
          stack.push_back(j);
        }
      }
    }
    for (bool s : seen)
      if (!s) return false;
  }
  return true;
}

double log_likelihood(const Tallies& t, const Eigen::VectorXd& theta) {
  double l = 0.0;
  for (Eigen::Index i = 0; i < theta.size(); ++i)
    for (Eigen::Index j = 0; j < theta.size(); ++j)
      if (i != j && t.wins(i, j) > 0.0) l += t.wins(i, j) * log_sigmoid(theta(i) - theta(j));
  return l;
}

// Gradient g_i = sum_j W_ij - N_ij p_ij and the information L (the negative Hessian):
// L_ij = -N_ij p_ij p_ji, L_ii = sum_j N_ij p_ij p_ji.
void score_and_information(const Tallies& t, const Eigen::VectorXd& theta, Eigen::VectorXd& g,
                           Eigen::MatrixXd& info) {
  const Eigen::Index n = theta.size();
  g.setZero(n);
  info.setZero(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      if (i == j || t.games(i, j) == 0.0) continue;
      const double p = sigmoid(theta(i) - theta(j));
      g(i) += t.wins(i, j) - t.games(i, j) * p;
      const double w = t.games(i, j) * p * (1.0 - p);
      info(i, j) -= w;
      info(i, i) += w;
    }
}

}  // namespace

double BradleyTerryFit::lo(int i) const {
  return theta(i) - kZ95 * std::sqrt(std::max(0.0, covariance(i, i)));
}
double BradleyTerryFit::hi(int i) const {
  return theta(i) + kZ95 * std::sqrt(std::max(0.0, covariance(i, i)));
}

double bradley_terry_probability(const BradleyTerryFit& fit, int i, int j) {
  return sigmoid(fit.theta(i) - fit.theta(j));
}

BradleyTerryFit fit_bradley_terry(int n, const std::vector<PairRecord>& records,
                                  double prior_draws) {
  if (n < 1) throw std::invalid_argument("Bradley-Terry: no teams");
  BradleyTerryFit fit{Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n), 0};
  if (n == 1) return fit;
  const Tallies t = tallies(n, records, prior_draws);
  if (!strongly_connected(t.wins))
    throw std::domain_error(
        "Bradley-Terry: no finite maximum (a group of teams never scored against the rest); use "
        "prior draws > 0");
  const double total = t.games.sum() / 2.0;
  const Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(n, n);
  Eigen::VectorXd g;
  Eigen::MatrixXd info;
  double l = log_likelihood(t, fit.theta);
  for (;;) {
    score_and_information(t, fit.theta, g, info);
    if (g.cwiseAbs().maxCoeff() <= kScoreTolerance * std::max(1.0, total)) break;
    if (fit.iterations == kMaxNewtonSteps)
      throw std::domain_error("Bradley-Terry: Newton's method did not converge in " +
                              std::to_string(kMaxNewtonSteps) + " steps");
    // (L + 1 1^T) step = g: L's null space is the common shift, and g sums to 0, so the step
    // keeps sum(theta) = 0 (the anchor) and is Newton's step in the other directions.
    const Eigen::VectorXd step = (info + ones).ldlt().solve(g);
    // Damped: never downhill, as far as the log-likelihood's rounding can tell.
    const double slack = kLikelihoodRounding * std::abs(l);
    double scale = 1.0;
    Eigen::VectorXd next = fit.theta + step;
    double l_next = log_likelihood(t, next);
    for (int h = 0; h < kMaxHalvings && !(l_next >= l - slack); ++h) {
      scale *= 0.5;
      next = fit.theta + scale * step;
      l_next = log_likelihood(t, next);
    }
    if (!(l_next >= l - slack)) break;  // no ascent left at double precision: the maximum
    fit.theta = next;
    fit.theta.array() -= fit.theta.mean();  // rounding drift off the anchor
    l = l_next;
    ++fit.iterations;
  }
  // The constrained covariance: the pseudo-inverse of L, (L + 1 1^T)^-1 - 1 1^T / n^2.
  fit.covariance = (info + ones).ldlt().solve(Eigen::MatrixXd::Identity(n, n)) -
                   ones / (static_cast<double>(n) * static_cast<double>(n));
  return fit;
}

}  // namespace mslsim
