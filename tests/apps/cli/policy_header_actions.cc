// Compiled by tests/apps/cli/export_test.cc against a header from `serl export --format cpp`
// (-include it): reads observation rows (CSV with a header) on stdin, writes the actions of
// serl_policy::Act as CSV rows on stdout.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

int main() {
  std::string line;
  std::getline(std::cin, line);  // header
  double observation[serl_policy::kObservationSize];
  double action[serl_policy::kActionSize];
  while (std::getline(std::cin, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (int k = 0; k < serl_policy::kObservationSize && std::getline(cells, cell, ','); ++k)
      observation[k] = std::stod(cell);
    serl_policy::Act(observation, action);
    for (int k = 0; k < serl_policy::kActionSize; ++k)
      std::printf("%.17g%c", action[k], k + 1 < serl_policy::kActionSize ? ',' : '\n');
  }
  return 0;
}
