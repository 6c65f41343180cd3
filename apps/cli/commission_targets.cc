#include "serl/cli/commission_targets.h"

#include <algorithm>

namespace serl {

double ShortfallInModel(const InModelFigures& figures) {
  return std::max(figures.reversals_per_episode / kModelReversalTarget,
                  figures.time_ratio / kModelTimeRatioTarget);
}

bool MissesTargetsInModel(const InModelFigures& figures) {
  return figures.success_rate < kModelSuccessTarget || ShortfallInModel(figures) > 1.0;
}

bool BetterInModel(const InModelFigures& a, const InModelFigures& b) {
  if (a.success_rate != b.success_rate) return a.success_rate > b.success_rate;
  return ShortfallInModel(a) < ShortfallInModel(b);
}

}  // namespace serl
