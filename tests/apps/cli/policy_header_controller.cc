// Compiled by tests/apps/cli/controller_differential_test.cc against a header from `serl export
// --format cpp` (-include it): reads lines "R gx gy gtheta" (Reset) and "M t x y theta steer[4]
// spin[4]" (Update) on stdin; for each M writes "driving,steer0,spin0,...,steer3,spin3".
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

int main() {
  serl_policy::Controller controller;
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    char kind = 0;
    in >> kind;
    if (kind == 'R') {
      double x, y, theta;
      in >> x >> y >> theta;
      controller.Reset(x, y, theta);
      continue;
    }
    serl_policy::Measurement m{};
    in >> m.time_s >> m.x_m >> m.y_m >> m.theta_rad;
    for (double& s : m.steer_rad) in >> s;
    for (double& w : m.spin_radps) in >> w;
    serl_policy::WheelCommand commands[4];
    const bool driving = controller.Update(m, commands);
    std::printf("%d", driving ? 1 : 0);
    for (const serl_policy::WheelCommand& c : commands)
      std::printf(",%.17g,%.17g", c.steer_rad, c.spin_radps);
    std::printf("\n");
  }
  return 0;
}
