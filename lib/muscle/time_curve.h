#pragma once
// A quantity given at increasing times: activations from a table, a force scale animated
// over a clip (§6.4.1.2).

#include <vector>

namespace sinew {

class TimeCurve {
 public:
  // `times` (s) strictly increasing, one value per time; anything else is an Error.
  TimeCurve(std::vector<double> times, std::vector<double> values);

  // The value at `time`: linear interpolation between the two neighbouring samples, the
  // first value before the first time, the last value after the last.
  double at(double time) const;

  double end_time() const { return times_.back(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> times_, values_;
};

}  // namespace sinew
