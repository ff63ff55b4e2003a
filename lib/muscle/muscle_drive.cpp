#include "lib/muscle/muscle_drive.h"

#include <algorithm>

#include "lib/muscle/activation_source.h"
#include "lib/muscle/force_scaling.h"

namespace sinew {

MuscleDrive::MuscleDrive(const Rig& rig, const MuscleDriveSettings& settings)
    : force_(static_cast<Eigen::Index>(rig.muscles.size())),
      curves_(rig.muscles.size()),
      disabled_(rig.muscles.size(), false),
      noise_(settings.noise),
      seed_(settings.seed),
      random_(settings.seed) {
  if (settings.force && !(*settings.force > 0))
    throw Error("the muscle force magnitude F must be positive");
  if (!(noise_ >= 0)) throw Error("the activation noise must not be negative");
  for (const std::string& name : settings.disabled)
    disabled_[muscle_index(rig, name, settings.disabled_source)] = true;
  for (std::size_t m = 0; m < rig.muscles.size(); ++m)
    force_[m] = settings.force.value_or(rig.muscles[m].max_force);
  for (const auto& [name, force] : settings.forces) {
    if (!(force > 0))
      throw Error(settings.forces_source,
                  "muscle " + name + ": the force magnitude F must be positive");
    force_[muscle_index(rig, name, settings.forces_source)] = force;
  }
  for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
    if (!disabled_[m] && !(force_[m] > 0)) {
      throw Error("muscle " + rig.muscles[m].name +
                  " has no force magnitude F: give it in the rig or as an option");
    }
  }
  if (!(settings.force_scale >= 0)) throw Error("a force scale must not be negative");
  force_ *= settings.force_scale;
  for (const auto& [name, scale] : settings.force_scales) {
    if (!(scale >= 0))
      throw Error(settings.force_scales_source,
                  "muscle " + name + ": a force scale must not be negative");
    force_[muscle_index(rig, name, settings.force_scales_source)] *= scale;
  }
  for (const auto& [name, curve] : settings.force_scale_curves) {
    for (double value : curve.values()) {
      if (!(value >= 0)) {
        throw Error(settings.force_scale_curves_source,
                    "muscle " + name + ": a force scale curve must not be negative");
      }
    }
    curves_[muscle_index(rig, name, settings.force_scale_curves_source)] = curve;
  }
}

void MuscleDrive::shape(Eigen::VectorXd& a) {
  for (Eigen::Index m = 0; m < a.size(); ++m) {
    if (noise_ > 0) a[m] = std::clamp(a[m] + noise_ * random_.normal(), 0.0, 1.0);
    if (disabled_[m]) a[m] = 0;
  }
}

void MuscleDrive::tensions(const Eigen::VectorXd& a, double time, Eigen::VectorXd& tension) const {
  tension.resize(a.size());
  for (Eigen::Index m = 0; m < a.size(); ++m) {
    const double scale = curves_[m] ? curves_[m]->at(time) : 1.0;
    tension[m] = muscle_tension(a[m], scale * force_[m]);
  }
}

bool MuscleDrive::varies_in_time() const {
  return std::any_of(curves_.begin(), curves_.end(),
                     [](const auto& curve) { return curve.has_value(); });
}

void MuscleDrive::restart_noise() { random_ = Random(seed_); }

}  // namespace sinew
