// The Bradley-Terry rating (matches/tournament/rating.h) against closed forms worked by hand, a
// second method (the MM algorithm of Hunter 2004), and the round robin's order theorem.
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "matches/tournament/rating.h"

namespace mslsim {
namespace {

constexpr double kZ = 1.959963984540054;

// Two teams: the maximum is p = score / games with theta_a - theta_b = logit(p), theta_a = -theta_b
// (mean 0); the difference has variance 1 / (n p (1 - p)) (the logit's delta method), each
// rating a quarter of it.
void expect_two_team_closed_form(double a_score, double games, double prior) {
  const BradleyTerryFit fit = fit_bradley_terry(2, {{0, 1, a_score, games}}, prior);
  const double n = games + prior;
  const double p = (a_score + 0.5 * prior) / n;
  EXPECT_NEAR(fit.theta(0), 0.5 * std::log(p / (1 - p)), 1e-10);
  EXPECT_NEAR(fit.theta(1), -0.5 * std::log(p / (1 - p)), 1e-10);
  const double sd = std::sqrt(1.0 / (4.0 * n * p * (1 - p)));
  EXPECT_NEAR(fit.lo(0), fit.theta(0) - kZ * sd, 1e-9);
  EXPECT_NEAR(fit.hi(0), fit.theta(0) + kZ * sd, 1e-9);
  EXPECT_NEAR(fit.covariance(0, 1), -sd * sd, 1e-10);  // the two move together: theta_b = -theta_a
  EXPECT_NEAR(bradley_terry_probability(fit, 0, 1), p, 1e-10);
}

TEST(BradleyTerry, TwoTeamsIsTheWinShareClosedForm) {
  expect_two_team_closed_form(7, 10, 0);  // 7 wins, 3 losses: p = 0.7
  expect_two_team_closed_form(3, 10, 0);
  expect_two_team_closed_form(50, 100, 0);  // even: both 0
}

TEST(BradleyTerry, ADrawIsHalfAWinToEach) {
  // 5 wins, 4 draws, 1 loss = a score of 7 in 10: the same fit as 7 wins and 3 losses.
  const BradleyTerryFit draws = fit_bradley_terry(2, {{0, 1, 5 + 0.5 * 4, 10}}, 0);
  const BradleyTerryFit wins = fit_bradley_terry(2, {{0, 1, 7, 10}}, 0);
  EXPECT_NEAR(draws.theta(0), wins.theta(0), 1e-12);
  EXPECT_NEAR(draws.theta(0), 0.5 * std::log(7.0 / 3.0), 1e-10);
}

TEST(BradleyTerry, PriorDrawsAreVirtualDrawnGames) {
  // Ten wins of ten: no finite maximum without the prior; with one virtual draw p = 10.5 / 11.
  expect_two_team_closed_form(10, 10, 1.0);
  expect_two_team_closed_form(0, 10, 2.5);
  expect_two_team_closed_form(6, 10, 1.0);
  EXPECT_THROW(fit_bradley_terry(2, {{0, 1, 10, 10}}, 0.0), std::domain_error);
}

TEST(BradleyTerry, ThreeTeamCycleIsLevelWithTheHandWorkedCovariance) {
  // A beats B 2-1, B beats C 2-1, C beats A 2-1: by symmetry all ratings 0, every p = 1/2.
  // Information L = 3/4 (3 I - J); on sum(theta) = 0 its inverse is 4/9 (I - J/3): variance 8/27,
  // covariance -4/27.
  const BradleyTerryFit fit = fit_bradley_terry(3, {{0, 1, 2, 3}, {1, 2, 2, 3}, {2, 0, 2, 3}}, 0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(fit.theta(i), 0.0, 1e-12);
    EXPECT_NEAR(fit.covariance(i, i), 8.0 / 27.0, 1e-12);
    for (int j = 0; j < 3; ++j)
      if (j != i) {
        EXPECT_NEAR(fit.covariance(i, j), -4.0 / 27.0, 1e-12);
      }
  }
}

TEST(BradleyTerry, ThreeTeamsHandWorked) {
  // A-B 3:1, A-C 3:1, B-C 2:2 (4 games each). By the B/C symmetry theta_B = theta_C = -theta_A / 2;
  // A's score equation 6 = 8 sigma(1.5 theta_A) gives sigma = 3/4, theta_A = (2/3) ln 3.
  const BradleyTerryFit fit = fit_bradley_terry(3, {{0, 1, 3, 4}, {0, 2, 3, 4}, {1, 2, 2, 4}}, 0);
  EXPECT_NEAR(fit.theta(0), 2.0 / 3.0 * std::log(3.0), 1e-10);
  EXPECT_NEAR(fit.theta(1), -1.0 / 3.0 * std::log(3.0), 1e-10);
  EXPECT_NEAR(fit.theta(2), -1.0 / 3.0 * std::log(3.0), 1e-10);
}

// Hunter (2004) MM: pi_i <- W_i / sum_j N_ij / (pi_i + pi_j), renormalised; a second method.
Eigen::VectorXd mm_fit(int n, const std::vector<PairRecord>& records, double prior) {
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n), g = Eigen::MatrixXd::Zero(n, n);
  for (const auto& r : records) {
    w(r.a, r.b) += r.a_score;
    w(r.b, r.a) += r.games - r.a_score;
    g(r.a, r.b) += r.games;
    g(r.b, r.a) += r.games;
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) {
        w(i, j) += prior / 2;
        g(i, j) += prior;
      }
  Eigen::VectorXd pi = Eigen::VectorXd::Ones(n);
  for (int it = 0; it < 100000; ++it) {
    Eigen::VectorXd next(n);
    for (int i = 0; i < n; ++i) {
      double denom = 0.0;
      for (int j = 0; j < n; ++j)
        if (j != i) denom += g(i, j) / (pi(i) + pi(j));
      next(i) = w.row(i).sum() / denom;
    }
    next /= std::exp(next.array().log().mean());
    const double change = (next - pi).cwiseAbs().maxCoeff();
    pi = next;
    if (change < 1e-14) break;
  }
  return pi.array().log();
}

TEST(BradleyTerry, NewtonAgreesWithTheMmAlgorithm) {
  std::mt19937_64 rng(2004);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 3 + trial % 5;
    std::vector<PairRecord> records;
    std::uniform_int_distribution<int> games(0, 8);
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        const int g = games(rng);
        std::uniform_int_distribution<int> wins(0, g);
        const int w = wins(rng);
        std::uniform_int_distribution<int> draws(0, g - w);
        records.push_back({a, b, w + 0.5 * draws(rng), static_cast<double>(g)});
      }
    const double prior = trial % 3 == 0 ? 0.5 : 1.0;
    const BradleyTerryFit fit = fit_bradley_terry(n, records, prior);
    const Eigen::VectorXd mm = mm_fit(n, records, prior);
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(fit.theta(i), mm(i), 1e-8) << "trial " << trial << " team " << i;
    EXPECT_NEAR(fit.theta.sum(), 0.0, 1e-12);
  }
}

TEST(BradleyTerry, BalancedRoundRobinOrdersByScore) {
  // Every pair played the same games: the score equations sum_j n sigma(theta_i - theta_j) = s_i
  // are increasing in theta_i, so ratings order exactly as scores (wins + half the draws).
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 3 + trial % 6, games = 2 + trial % 4;
    std::vector<PairRecord> records;
    std::vector<double> score(static_cast<std::size_t>(n), 0.0);
    std::uniform_int_distribution<int> outcome(0, 2);
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        double s = 0.0;
        for (int k = 0; k < games; ++k) s += 0.5 * outcome(rng);
        records.push_back({a, b, s, static_cast<double>(games)});
        score[static_cast<std::size_t>(a)] += s;
        score[static_cast<std::size_t>(b)] += games - s;
      }
    const BradleyTerryFit fit = fit_bradley_terry(n, records, 1.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double si = score[static_cast<std::size_t>(i)],
                     sj = score[static_cast<std::size_t>(j)];
        if (si > sj) {
          EXPECT_GT(fit.theta(i), fit.theta(j));
        }
        if (si == sj) {
          EXPECT_NEAR(fit.theta(i), fit.theta(j), 1e-10);
        }
      }
  }
}

TEST(BradleyTerry, ATeamThatWonEverythingStaysFiniteAndOnTop) {
  // Team 0 won all its games: finite with the prior, highest, its interval finite and above the
  // others' centres.
  const std::vector<PairRecord> r = {{0, 1, 6, 6}, {0, 2, 6, 6}, {1, 2, 3, 6}};
  EXPECT_THROW(fit_bradley_terry(3, r, 0.0), std::domain_error);
  const BradleyTerryFit fit = fit_bradley_terry(3, r, 1.0);
  EXPECT_TRUE(std::isfinite(fit.theta(0)) && std::isfinite(fit.hi(0)));
  EXPECT_GT(fit.theta(0), fit.theta(1));
  EXPECT_NEAR(fit.theta(1), fit.theta(2), 1e-12);
  EXPECT_GT(fit.lo(0), fit.theta(1));
}

TEST(BradleyTerry, TeamsWithoutGamesSitAtZeroWithThePriorsWidth) {
  // Four teams, only 0 and 1 played: 2 and 3 are held by their virtual draws only.
  const BradleyTerryFit fit = fit_bradley_terry(4, {{0, 1, 4, 5}}, 1.0);
  EXPECT_GT(fit.theta(0), 0.0);
  EXPECT_LT(fit.theta(1), 0.0);
  EXPECT_NEAR(fit.theta(2), fit.theta(3), 1e-12);
  EXPECT_GT(fit.hi(2) - fit.lo(2), fit.hi(0) - fit.lo(0));  // fewer games: a wider interval
}

TEST(BradleyTerry, BadRecordsAreRefused) {
  EXPECT_THROW(fit_bradley_terry(2, {{0, 2, 1, 1}}, 1.0), std::invalid_argument);
  EXPECT_THROW(fit_bradley_terry(2, {{0, 0, 1, 1}}, 1.0), std::invalid_argument);
  EXPECT_THROW(fit_bradley_terry(2, {{0, 1, 3, 2}}, 1.0), std::invalid_argument);
  EXPECT_THROW(fit_bradley_terry(2, {{0, 1, 1, 2}}, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace mslsim
