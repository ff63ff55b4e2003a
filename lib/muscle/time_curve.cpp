#include "lib/muscle/time_curve.h"

#include <algorithm>

#include "lib/core/error.h"

namespace sinew {

TimeCurve::TimeCurve(std::vector<double> times, std::vector<double> values)
    : times_(std::move(times)), values_(std::move(values)) {
  if (times_.empty()) throw Error("a time curve needs at least one sample");
  if (times_.size() != values_.size()) throw Error("a time curve needs one value per time");
  for (std::size_t i = 1; i < times_.size(); ++i) {
    if (!(times_[i] > times_[i - 1])) throw Error("the times of a time curve must increase");
  }
}

double TimeCurve::at(double time) const {
  if (time <= times_.front()) return values_.front();
  if (time >= times_.back()) return values_.back();
  const std::size_t upper = static_cast<std::size_t>(
      std::upper_bound(times_.begin(), times_.end(), time) - times_.begin());
  const std::size_t lower = upper - 1;
  const double s = (time - times_[lower]) / (times_[upper] - times_[lower]);
  return values_[lower] + s * (values_[upper] - values_[lower]);
}

}  // namespace sinew
