#include "matches/experiments/experiment_cor.h"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/engine.h"
#include "matches/config/engine_params.h"

namespace mslsim {

namespace {

using engine::kHousingFaces;
using engine::kHousingOutline;

// The thesis' setup: the ball starts 2 m from the push surface (§3.3.2.3).
constexpr double kShotDistance = 2.0;
// Trajectory samples fitted on each side of the impact: the thesis smoothed over 20 frames.
constexpr int kWindow = 20;

struct V2 {
  double x = 0.0, y = 0.0;
};
V2 rot(V2 a, double t) {
  return {std::cos(t) * a.x - std::sin(t) * a.y, std::sin(t) * a.x + std::cos(t) * a.y};
}
double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }

// Least-squares x(t) = a + b (t - t0) + c (t - t0)^2 over the samples; returns b = x'(t0).
// The free ball decelerates at a constant rate, so its position is exactly quadratic in time.
double fitted_velocity(const std::vector<double>& t, const std::vector<double>& x, double t0) {
  std::array<double, 5> s{};  // sums of tau^k
  std::array<double, 3> r{};  // sums of x tau^k
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double tau = t[i] - t0;
    double p = 1.0;
    for (int k = 0; k < 5; ++k) {
      if (k < 3) r[k] += x[i] * p;
      s[k] += p;
      p *= tau;
    }
  }
  // Normal equations [s0 s1 s2; s1 s2 s3; s2 s3 s4] [a b c] = r, Cramer's rule for b.
  auto det3 = [](double a11, double a12, double a13, double a21, double a22, double a23, double a31,
                 double a32, double a33) {
    return a11 * (a22 * a33 - a23 * a32) - a12 * (a21 * a33 - a23 * a31) +
           a13 * (a21 * a32 - a22 * a31);
  };
  const double d = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  const double db = det3(s[0], r[0], s[2], s[1], r[1], s[3], s[2], r[2], s[4]);
  return db / d;
}

}  // namespace

nlohmann::json experiment_cor(const Config& config, const CorExperimentOptions& options) {
  if (options.speeds.empty()) throw InputError("--speeds: expected at least one speed in m/s");
  for (double s : options.speeds)
    if (!(s > 0.0) || !std::isfinite(s) || s > 20.0)
      throw InputError("--speeds: expected speeds in (0, 20] m/s, got " + std::to_string(s));
  if (!std::isfinite(options.angle_deg) || std::abs(options.angle_deg) > 75.0)
    throw InputError("--angle: expected degrees from the normal in [-75, 75], got " +
                     std::to_string(options.angle_deg));
  if (options.face < 0 || options.face >= kHousingFaces)
    throw InputError("--face: expected a housing face 0.." + std::to_string(kHousingFaces - 1));

  engine::EngineParams p = engine_params(config);
  const double r = p.ball.radius;
  const double angle = options.angle_deg * std::numbers::pi / 180.0;
  // The face and its outward normal in the robot frame.
  const Vec2 fa = kHousingOutline[options.face];
  const Vec2 fb = kHousingOutline[(options.face + 1) % kHousingFaces];
  const V2 edge{fb.x - fa.x, fb.y - fa.y};
  const double len = std::hypot(edge.x, edge.y);
  const V2 n_local{edge.y / len, -edge.x / len};
  const V2 mid{0.5 * (fa.x + fb.x), 0.5 * (fa.y + fb.y)};
  // Robot at the origin turned so that the face looks along -y (towards the shooter).
  const double theta = std::atan2(-1.0, 0.0) - std::atan2(n_local.y, n_local.x);
  const V2 n = rot(n_local, theta);
  const V2 t_dir{-n.y, n.x};
  const V2 contact = rot(mid, theta);
  const V2 centre_at_impact{contact.x + r * n.x, contact.y + r * n.y};
  const V2 in_dir = rot({-n.x, -n.y}, angle);  // the ball's direction of travel

  nlohmann::json rows = nlohmann::json::array();
  double sum_en = 0.0, sum_et = 0.0;
  std::uint64_t episode = 0;
  for (double speed : options.speeds) {
    engine::World w(p, options.seed, episode++);
    for (Team team : {Team::Home, Team::Away})
      for (int id = 1; id <= kRobotsPerTeam; ++id)
        w.set_robot_active(team, id, id == 1 && team == Team::Home);
    w.place_robot(Team::Home, 1, {0.0, 0.0, theta});
    DriveCommand stand;
    stand.handler_on = false;  // a push surface, not the ball handler
    w.command(Team::Home, 1, stand);
    // Launch so that the ball arrives with `speed` after rolling 2 m: (3.5)-(3.6) solved for
    // v0 (the measured speed_in is what counts; this only aims the experiment).
    const double v0 = std::sqrt(speed * speed - 2.0 * p.ball.bdf * kShotDistance);
    const V2 start{centre_at_impact.x - kShotDistance * in_dir.x,
                   centre_at_impact.y - kShotDistance * in_dir.y};
    w.place_ball(start.x, start.y, 0.0, v0 * in_dir.x, v0 * in_dir.y);

    // The trajectory, as a camera above the robot would record it.
    std::vector<double> ts{w.time()}, along{}, across{};
    auto record = [&] {
      const V2 b{w.state().ball.x - centre_at_impact.x, w.state().ball.y - centre_at_impact.y};
      along.push_back(dot(b, n));
      across.push_back(dot(b, t_dir));
    };
    record();
    const double max_time = 2.0 * kShotDistance / speed + 2.0;
    int closest = 0;
    while (w.time() < max_time) {
      w.step();
      ts.push_back(w.time());
      record();
      const int k = static_cast<int>(along.size()) - 1;
      if (along[k] < along[closest]) closest = k;
      if (k - closest > kWindow + 1) break;
    }
    const int K = closest;  // the step of the impact: nearest the surface
    if (K < kWindow + 1 || static_cast<int>(along.size()) < K + kWindow + 1)
      throw std::runtime_error("experiment cor: the ball did not reach the surface at " +
                               std::to_string(speed) + " m/s");
    // Contact moment inside step K: where the incoming ball reached one radius from the face.
    std::vector<double> tb(ts.begin() + K - kWindow, ts.begin() + K),
        nb(along.begin() + K - kWindow, along.begin() + K),
        xb(across.begin() + K - kWindow, across.begin() + K);
    std::vector<double> ta(ts.begin() + K, ts.begin() + K + kWindow),
        na(along.begin() + K, along.begin() + K + kWindow),
        xa(across.begin() + K, across.begin() + K + kWindow);
    const double vn_guess = (along[K - 1] - along[K - 2]) / (ts[K - 1] - ts[K - 2]);
    const double t_contact = ts[K - 1] + (vn_guess < 0.0 ? along[K - 1] / -vn_guess : 0.0);
    const V2 v_in{fitted_velocity(tb, nb, t_contact), fitted_velocity(tb, xb, t_contact)};
    const V2 v_out{fitted_velocity(ta, na, t_contact), fitted_velocity(ta, xa, t_contact)};
    nlohmann::json row;
    row["speed_in"] = std::hypot(v_in.x, v_in.y);
    row["speed_out"] = std::hypot(v_out.x, v_out.y);
    const double e_n = -v_out.x / v_in.x;
    row["e_n"] = e_n;
    sum_en += e_n;
    if (angle != 0.0) {
      const double e_t = v_out.y / v_in.y;
      row["e_t"] = e_t;
      sum_et += e_t;
    } else {
      row["e_t"] = nullptr;
    }
    rows.push_back(row);
  }
  const double count = static_cast<double>(options.speeds.size());
  nlohmann::json result = {
      {"schema", "mslsim.experiment.cor/1"},
      {"seed", options.seed},
      {"episodes", options.speeds.size()},
      {"config_hash", config.hash()},
      {"angle_deg", options.angle_deg},
      {"face", options.face},
      {"configured", {{"e_n", p.impact.e_n}, {"e_t", p.impact.e_t}, {"noise", p.impact.noise}}},
      {"rows", rows},
      {"mean_e_n", sum_en / count},
  };
  result["mean_e_t"] = angle != 0.0 ? nlohmann::json(sum_et / count) : nlohmann::json(nullptr);
  return result;
}

}  // namespace mslsim
