#pragma once
// What drives the muscles frame by frame (§5.6.1, table 5.1): an activation a ∈ [0, 1] per
// muscle, held for the frame's physics steps. Sources: constants, a table over time, and
// (with the trainer) a controller network.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "lib/muscle/time_curve.h"
#include "lib/rig/rig.h"

namespace sinew {

class MuscleDrive;
class PhysicsWorld;

class ActivationSource {
 public:
  virtual ~ActivationSource() = default;
  // Called once before the first frame with the world the replay runs in and the drive that
  // turns activations into tensions: a source that reads the world's state (the tracker)
  // keeps them; the others need neither.
  virtual void start(PhysicsWorld& /*world*/, const MuscleDrive& /*drive*/) {}
  // The activation of every muscle (Rig::muscles order, each in [0, 1]) for motion frame
  // `frame` (0-based) at `time` (s), the bodies being at X_WB (Rig::bodies order: the
  // simulated pose, for controllers with state feedback). `a` comes sized.
  virtual void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                           Eigen::VectorXd& a) = 0;
};

// The index of the muscle named `name` in `rig`, or an Error at `where` listing the rig's
// muscles.
int muscle_index(const Rig& rig, const std::string& name, const SourceLocation& where = {});
// The rig's muscle names, comma-separated ("none" when it has none), for messages.
std::string muscle_names(const Rig& rig);

// The same activations at every frame.
class ConstantActivations final : public ActivationSource {
 public:
  // `a`: one per muscle of the rig, each in [0, 1] (else an Error).
  explicit ConstantActivations(Eigen::VectorXd a);
  // NAME=a pairs for some of the rig's muscles; the others are 0. An unknown name, or a
  // value outside [0, 1], is an Error at `where` (the option or file that gave them).
  ConstantActivations(const Rig& rig, const std::vector<std::pair<std::string, double>>& named,
                      const SourceLocation& where = {});
  void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                   Eigen::VectorXd& a) override;

 private:
  Eigen::VectorXd a_;
};

// A table of activations over time: per muscle a TimeCurve (linear between rows, held
// before the first row and after the last); muscles the table lacks stay at 0.
class TableActivations final : public ActivationSource {
 public:
  // `columns`: (muscle index, its curve), values in [0, 1] (else an Error); at least one.
  TableActivations(int muscle_count, std::vector<std::pair<int, TimeCurve>> columns);
  void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                   Eigen::VectorXd& a) override;
  double end_time() const;  // s, of the latest row

 private:
  int muscle_count_;
  std::vector<std::pair<int, TimeCurve>> columns_;
};

}  // namespace sinew
