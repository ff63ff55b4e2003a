#include "lib/muscle/activation_source.h"

#include <algorithm>
#include <sstream>

namespace sinew {
namespace {

bool is_activation(double a) { return a >= 0 && a <= 1; }

std::string outside_range(double a) {
  std::ostringstream text;
  text << "activation " << a << " is outside [0, 1]";
  return text.str();
}

}  // namespace

int muscle_index(const Rig& rig, const std::string& name, const SourceLocation& where) {
  for (std::size_t i = 0; i < rig.muscles.size(); ++i) {
    if (rig.muscles[i].name == name) return static_cast<int>(i);
  }
  throw Error(where,
              "unknown muscle '" + name + "' (the rig's muscles: " + muscle_names(rig) + ")");
}

std::string muscle_names(const Rig& rig) {
  std::string names;
  for (const Muscle& muscle : rig.muscles) names += (names.empty() ? "" : ", ") + muscle.name;
  return names.empty() ? "none" : names;
}

ConstantActivations::ConstantActivations(Eigen::VectorXd a) : a_(std::move(a)) {
  for (Eigen::Index i = 0; i < a_.size(); ++i) {
    if (!is_activation(a_[i])) throw Error(outside_range(a_[i]));
  }
}

ConstantActivations::ConstantActivations(const Rig& rig,
                                         const std::vector<std::pair<std::string, double>>& named,
                                         const SourceLocation& where)
    : a_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rig.muscles.size()))) {
  for (const auto& [name, value] : named) {
    const int m = muscle_index(rig, name, where);
    if (!is_activation(value)) throw Error(where, "muscle " + name + ": " + outside_range(value));
    a_[m] = value;
  }
}

void ConstantActivations::activations(int, double, const std::vector<Eigen::Isometry3d>&,
                                      Eigen::VectorXd& a) {
  a = a_;
}

TableActivations::TableActivations(int muscle_count, std::vector<std::pair<int, TimeCurve>> columns)
    : muscle_count_(muscle_count), columns_(std::move(columns)) {
  if (columns_.empty()) throw Error("an activation table needs a column for at least one muscle");
  for (const auto& [muscle, curve] : columns_) {
    if (muscle < 0 || muscle >= muscle_count_)
      throw Error("activation table column for a muscle the rig lacks");
    for (double value : curve.values()) {
      if (!is_activation(value)) throw Error(outside_range(value));
    }
  }
}

void TableActivations::activations(int, double time, const std::vector<Eigen::Isometry3d>&,
                                   Eigen::VectorXd& a) {
  a.setZero(muscle_count_);
  for (const auto& [muscle, curve] : columns_) a[muscle] = curve.at(time);
}

double TableActivations::end_time() const {
  double end = columns_.front().second.end_time();
  for (const auto& column : columns_) end = std::max(end, column.second.end_time());
  return end;
}

}  // namespace sinew
