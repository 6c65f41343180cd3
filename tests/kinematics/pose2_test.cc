#include "serl/kinematics/pose2.h"

#include <catch2/catch.hpp>
#include <random>

namespace serl {
namespace {

TEST_CASE("WrapAngle maps every angle into the half-open interval from -pi to pi", "[kinematics]") {
  CHECK(WrapAngle(0.0) == 0.0);
  CHECK(WrapAngle(kPi) == Approx(-kPi));
  CHECK(WrapAngle(-kPi) == Approx(-kPi));
  CHECK(WrapAngle(3 * kPi / 2) == Approx(-kPi / 2));
  CHECK(WrapAngle(-7.0) == Approx(-7.0 + 2 * kPi));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> any(-100.0, 100.0);
  for (int k = 0; k < 1000; ++k) {
    const double a = any(rng);
    const double w = WrapAngle(a);
    REQUIRE(w >= -kPi);
    REQUIRE(w < kPi);
    REQUIRE(std::remainder(a - w, 2 * kPi) == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("Between undoes Compose", "[kinematics]") {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 1000; ++k) {
    const Pose2 X_AB{u(rng), u(rng), WrapAngle(u(rng))};
    const Pose2 X_BC{u(rng), u(rng), WrapAngle(u(rng))};
    const Pose2 X_BC_again = Between(X_AB, Compose(X_AB, X_BC));
    REQUIRE(X_BC_again.x_m == Approx(X_BC.x_m).margin(1e-12));
    REQUIRE(X_BC_again.y_m == Approx(X_BC.y_m).margin(1e-12));
    REQUIRE(WrapAngle(X_BC_again.theta_rad - X_BC.theta_rad) == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("Integrate follows a circle exactly for a constant twist", "[kinematics]") {
  // Forward at v with yaw rate w draws a circle of radius v/w centred at (0, v/w).
  const double v = 0.7, w = 0.9, t = 2.3;
  const Pose2 p = Integrate(Pose2{}, Twist2{v, 0.0, w}, t);
  const double R = v / w;
  CHECK(p.x_m == Approx(R * std::sin(w * t)).margin(1e-12));
  CHECK(p.y_m == Approx(R * (1 - std::cos(w * t))).margin(1e-12));
  CHECK(p.theta_rad == Approx(WrapAngle(w * t)).margin(1e-12));

  // Many small steps land where one big step does (the exponential composes).
  Pose2 q;
  for (int k = 0; k < 230; ++k) q = Integrate(q, Twist2{v, 0.2, w}, t / 230);
  const Pose2 one = Integrate(Pose2{}, Twist2{v, 0.2, w}, t);
  CHECK(q.x_m == Approx(one.x_m).margin(1e-12));
  CHECK(q.y_m == Approx(one.y_m).margin(1e-12));

  // Pure translation and the small-angle branch agree with the straight line.
  const Pose2 line = Integrate(Pose2{1.0, 2.0, kPi / 2}, Twist2{0.5, -0.1, 1e-9}, 2.0);
  CHECK(line.x_m == Approx(1.0 + 0.2).margin(1e-8));
  CHECK(line.y_m == Approx(2.0 + 1.0).margin(1e-8));
}

}  // namespace
}  // namespace serl
