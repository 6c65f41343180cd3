#pragma once

#include <Eigen/Core>

#include "serl/agents/random.h"

namespace serl::testing {

// The small task of the learning tests: a 2-D double integrator, position p and velocity v,
// action = bounded acceleration, reward −‖p‖, 40 steps (a time limit: truncated, not
// terminated). Reaching the origin and staying there needs braking ahead of time, which only
// a learner that values the future does; a greedy policy overshoots, random actions drift.
struct DoubleIntegrator {
  static constexpr double kDt = 0.1;
  static constexpr int kHorizon = 40;
  Eigen::Vector2d p, v;
  int t = 0;
  Eigen::Vector4d Observe() const { return {p.x(), p.y(), v.x(), v.y()}; }
  void Reset(Rng& rng) {
    p = {2 * Uniform01(rng) - 1, 2 * Uniform01(rng) - 1};
    v.setZero();
    t = 0;
  }
  double Step(const Eigen::Vector2d& a) {
    v += kDt * 2.0 * a.cwiseMax(-1).cwiseMin(1);
    p += kDt * v;
    ++t;
    return -p.norm();
  }
};

// Mean distance to the origin over the last 10 steps of 20 fixed test episodes.
template <typename Policy>
double Evaluate(Policy policy) {
  Rng rng(1234);
  DoubleIntegrator env;
  double total = 0.0;
  for (int e = 0; e < 20; ++e) {
    env.Reset(rng);
    for (int t = 0; t < DoubleIntegrator::kHorizon; ++t) {
      env.Step(policy(env.Observe(), rng));
      if (t >= DoubleIntegrator::kHorizon - 10) total += env.p.norm();
    }
  }
  return total / 200.0;
}

// A uniformly random policy's score on Evaluate.
inline double RandomPolicyDistance() {
  return Evaluate([](const Eigen::Vector4d&, Rng& r) -> Eigen::Vector2d {
    return {2 * Uniform01(r) - 1, 2 * Uniform01(r) - 1};
  });
}

}  // namespace serl::testing
