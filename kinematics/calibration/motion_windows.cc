#include "motion_windows.h"

#include <algorithm>

namespace serl::calibration {
double GapThreshold(const MotionLog& log) {
  std::vector<double> steps;
  for (std::size_t k = 1; k < log.samples.size(); ++k)
    steps.push_back(log.samples[k].t_s - log.samples[k - 1].t_s);
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return 5.0 * steps[steps.size() / 2];
}

double MotionWindow::CentreTime() const {
  return 0.5 * (log->samples[begin].t_s + log->samples[end].t_s);
}

bool MotionWindow::AllDriven() const {
  for (std::size_t i = 0; i < kNumWheels; ++i)
    if (coasting[i] || partly_coasting[i]) return false;
  return true;
}

std::vector<MotionWindow> CutWindows(const std::vector<MotionLog>& logs, double window_s) {
  std::vector<MotionWindow> windows;
  for (const MotionLog& log : logs) {
    const std::vector<MotionSample>& s = log.samples;
    const double gap_s = GapThreshold(log);
    std::size_t begin = 0;
    for (std::size_t k = 1; k < s.size(); ++k) {
      if (s[k].t_s - s[k - 1].t_s > gap_s) {
        begin = k;  // the window in progress is dropped: it would span the gap
        continue;
      }
      if (s[k].t_s - s[begin].t_s >= window_s) {
        MotionWindow window{&log, begin, k, Between(s[begin].pose, s[k].pose)};
        // Row j's commands hold over the period that ends at row j + 1.
        for (std::size_t i = 0; i < kNumWheels; ++i) {
          std::size_t periods = 0;
          for (std::size_t j = begin; j < k; ++j) periods += s[j].commanded[i].coasting ? 1 : 0;
          window.coasting[i] = periods == k - begin;
          window.partly_coasting[i] = periods > 0 && periods < k - begin;
        }
        windows.push_back(window);
        begin = k;
      }
    }
  }
  return windows;
}

}  // namespace serl::calibration
