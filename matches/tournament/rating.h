// Bradley-Terry ratings of a tournament (docs/design.md §5b): team i beats team j with probability
// 1 / (1 + exp(theta_j - theta_i)); a draw counts half a win to each (Bradley & Terry 1952; the
// draw rule as in the FIDE / chess rating tradition). The log-strengths theta are fitted by
// maximum likelihood (Newton's method on the concave log-likelihood) and anchored at a mean of 0.
//
// A team that won (or lost) every game has no finite maximum. Every pairing therefore gets
// `prior_draws` virtual drawn games (tournament.rating_prior_draws): a conjugate-style prior
// that keeps every rating finite and pulls ratings towards each other by about
// prior_draws / (games + prior_draws) of the way. With prior_draws = 0 the fit is the plain
// maximum and needs Ford's condition (the "scored against" graph strongly connected).
//
// The 95% interval is the Wald interval theta_i +- 1.96 sd_i, sd from the observed
// information at the maximum under the constraint sum(theta) = 0: the covariance is the
// pseudo-inverse of the information matrix (the Hessian of the negative log-likelihood,
// virtual games included).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace mslsim {

// The games between two teams a != b (0-based indices), both orders together.
struct PairRecord {
  int a = 0;
  int b = 0;
  double a_score = 0.0;  // a's wins + half its draws against b
  double games = 0.0;    // games played between a and b
};

struct BradleyTerryFit {
  Eigen::VectorXd theta;       // log-strengths, mean 0
  Eigen::MatrixXd covariance;  // of theta under sum(theta) = 0
  int iterations = 0;          // Newton steps taken
  // theta_i -+ 1.96 sqrt(covariance_ii)
  double lo(int i) const;
  double hi(int i) const;
};

// InputError-free: throws std::invalid_argument for bad records (indices, negative counts, a
// score above the games) and std::domain_error when prior_draws = 0 and no finite maximum
// exists (Ford's condition fails).
BradleyTerryFit fit_bradley_terry(int teams, const std::vector<PairRecord>& records,
                                  double prior_draws);

// The probability that team i beats team j under a fit (a draw counted half).
double bradley_terry_probability(const BradleyTerryFit& fit, int i, int j);

}  // namespace mslsim
