// The COR experiment measures back the configured coefficients from the ball's trajectory,
// for more than one configured value (how it will be checked).
#include <gtest/gtest.h>

#include "matches/experiments/experiment_cor.h"

namespace mslsim {
namespace {

TEST(ExperimentCor, MeasuresBackTheConfiguredNormalCoefficient) {
  for (double e_n : {0.71, 0.5}) {
    Config c = Config::defaults();
    c.set("impact.e_n=" + std::to_string(e_n));
    const auto r = experiment_cor(c, {{1.0, 2.0, 3.0, 5.0}, 0.0, 2, 1});
    EXPECT_EQ(r.at("schema"), "mslsim.experiment.cor/1");
    ASSERT_EQ(r.at("rows").size(), 4u);
    const double speeds[] = {1.0, 2.0, 3.0, 5.0};
    for (std::size_t i = 0; i < 4; ++i) {
      const auto& row = r.at("rows")[i];
      EXPECT_NEAR(row.at("e_n").get<double>(), e_n, 0.005) << e_n << " row " << i;
      EXPECT_TRUE(row.at("e_t").is_null());
      EXPECT_NEAR(row.at("speed_in").get<double>(), speeds[i], 0.01);
      EXPECT_NEAR(row.at("speed_out").get<double>(), e_n * speeds[i], 0.01);
    }
  }
}

TEST(ExperimentCor, MeasuresBackBothCoefficientsOfAnObliqueShot) {
  for (auto [e_n, e_t] : {std::pair{0.71, 0.8}, std::pair{0.55, 0.6}}) {
    for (int face : {2, 5}) {
      Config c = Config::defaults();
      c.set("impact.e_n=" + std::to_string(e_n));
      c.set("impact.e_t=" + std::to_string(e_t));
      const auto r = experiment_cor(c, {{2.0, 4.0}, 35.0, face, 1});
      for (const auto& row : r.at("rows")) {
        EXPECT_NEAR(row.at("e_n").get<double>(), e_n, 0.005) << face;
        EXPECT_NEAR(row.at("e_t").get<double>(), e_t, 0.005) << face;
      }
    }
  }
}

TEST(ExperimentCor, BadOptionsNameTheFlag) {
  const Config c = Config::defaults();
  try {
    experiment_cor(c, {{}, 0.0, 2, 1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--speeds"), std::string::npos);
  }
  EXPECT_THROW(experiment_cor(c, {{-1.0}, 0.0, 2, 1}), InputError);
  EXPECT_THROW(experiment_cor(c, {{1.0}, 89.0, 2, 1}), InputError);
  EXPECT_THROW(experiment_cor(c, {{1.0}, 0.0, 12, 1}), InputError);
}

}  // namespace
}  // namespace mslsim
