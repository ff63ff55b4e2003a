#pragma once
// The controller: one network per finger (the thesis's choice, §6.4, table 6.2) or one for
// the whole rig, each reading its chains through an input model and driving its muscles;
// and the activation source that runs it over a clip (§5.3 steps (i)–(iii)).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/control/input_model.h"
#include "lib/control/inverse_kinematics.h"
#include "lib/control/network.h"
#include "lib/control/rig_chain.h"
#include "lib/control/static_optimization.h"
#include "lib/motion/vector_chain.h"
#include "lib/muscle/activation_source.h"
#include "lib/rig/rig.h"

namespace sinew {

// What a network's outputs are.
//   activations     its muscles' activations, one per output (the thesis's)
//   accelerations   the desired accelerations of its joint coordinates, one per output, each
//                   output s ∈ (0, 1) giving A·(2s − 1) rad/s²; the activations of its
//                   muscles are the least effort that gives the torques those need
//                   (static_optimization.h, as the tracker turns its own into activations).
//                   sinew's: the tracker's activations jump where the least-effort solution
//                   moves from one muscle to another, and no network reading the capture and
//                   the simulated pose learns them (docs/decisions/teacher-pose-vectors.md); its
//                   accelerations are smooth in those inputs, and the same step turns them into
//                   activations.
enum class ControllerOutput { Activations, Accelerations };

// "activations" / "accelerations" and back (false for other text).
std::string controller_output_name(ControllerOutput output);
bool parse_controller_output(const std::string& text, ControllerOutput& output);

// One network and what it is wired to.
struct ControllerPart {
  std::vector<int> chains;  // the chains it reads (indices into the motion's and the rig's chains)
  // The muscles it drives: one per output, in output order, for activation outputs; those the
  // accelerations are shared among for acceleration outputs.
  std::vector<std::string> muscles;
  InputModel input;
  Network network{std::vector<int>{1, 1}};
  ControllerOutput output = ControllerOutput::Activations;
  // With acceleration outputs or joint-coordinate inputs: the joint coordinates (coordinate_name:
  // "JOINT.AXIS") that move its chains, the outputs' (in output order) and the inputs' per frame.
  std::vector<std::string> coordinates;
  double acceleration_range = 0;  // A of acceleration outputs, rad/s²
};

struct Controller {
  std::vector<ControllerPart> parts;
  bool threshold_genes = false;  // whether the thresholds are genes too (network.h)

  // The chromosome: every part's genes, part after part.
  int gene_count() const;
  void set_genes(const std::vector<double>& genes);  // #gene_count, else an Error
  std::vector<double> genes() const;
};

// How train-controller lays a controller out.
struct ControllerDesign {
  // The thesis's time-series predictor, three frames ending at t (27 inputs for the
  // forefinger), the frames 5 apart (t − 10, t − 5, t) where the thesis's were adjacent. The
  // torque a damped finger needs follows its velocity as much as its pose, and one frame
  // moves a unit direction by a few hundredths, lost beside the pose itself; five frames move
  // it about as far as the pose varies over the clip: on the sample, adjacent frames train to
  // a larger pose error, 5 to 10 apart are alike, and a window ending past t gains nothing
  // (bench-train; docs/decisions/training-defaults.md has the figures).
  InputModel input = {InputKind::PoseVectors, 3, 5, 0};
  std::vector<int> hidden = {30};  // neurons per hidden layer (the thesis: one layer of 30)
  bool per_finger = true;          // one network per chain, or one for the whole rig
  bool threshold_genes = false;
  ControllerOutput output = ControllerOutput::Activations;
  // A of acceleration outputs, rad/s²: the tracker's accelerations on the MyoHand clips stay
  // within about ±300 (its gains over errors of a few degrees, and the captured ones).
  double acceleration_range = 400;
};

// The controller `design` gives for `rig`, whose chains have `vectors` vectors each (those of
// the motion it will read; #rig_chains(rig)). Per finger, each chain's network drives
// chain_muscles of it; for the whole rig, one network reads every chain and drives every
// muscle. With acceleration outputs or joint-coordinate inputs, a network's coordinates are the
// joint coordinates that move its chains (coordinates_moving). A chain whose vector count differs
// from the rig's, or a finger without muscles (or without coordinates), is an Error. Weights start
// at 0.
Controller design_controller(const Rig& rig, const std::vector<int>& vectors,
                             const ControllerDesign& design);

// The captured inputs of every part for every frame of a motion, computed once per clip:
// [part][frame] the chain features of the part's chains, chain after chain.
struct ControllerFeatures {
  std::vector<std::vector<Eigen::VectorXd>> captured;
  int frames = 0;
  // The capture fitted onto the rig, where a part reads joint coordinates (empty otherwise):
  // kept so that the teacher's tracker reads the same fit instead of fitting the clip again.
  std::vector<IkFrame> fit;
};
// Joint coordinates are the capture's fitted onto `rig` (fit_rig_to_capture, once per motion),
// its root held at `root_poses` where given: where the replay holds it (replay_base_poses).
// A controller reading a chain the motion lacks, or a motion whose chains' vectors differ
// from what the networks take, is an Error.
ControllerFeatures controller_features(const Controller& controller, const Motion& motion,
                                       const Rig& rig,
                                       const std::vector<Eigen::Isometry3d>& root_poses = {});

// The controller driving a rig over a clip. Each frame, each part's network reads the window
// of captured inputs (less the simulated pose with a relative window), the simulated pose
// (state feedback), its change since the frame before (velocity feedback: 0 at frame 0) and its
// previous outputs (recurrent), and its outputs become its muscles' activations, or, with
// acceleration outputs, accelerations of its coordinates that static optimisation turns into
// its muscles' activations (a coordinate that several parts give: their mean; one that none
// gives: 0); muscles no part drives stay at 0. Frames past the clip's end read its last frame.
class ControllerActivations final : public ActivationSource {
 public:
  // `controller`, `features` (of this controller) and `rig` must outlive the source; `model`
  // is the muscle model the replay drives (what static optimisation maps acceleration outputs
  // through). A muscle or coordinate name the rig lacks, or parts of both output kinds, is an
  // Error.
  ControllerActivations(const Controller& controller, const ControllerFeatures& features,
                        const Rig& rig, MuscleModel model);
  void start(PhysicsWorld& world, const MuscleDrive& drive) override;
  void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                   Eigen::VectorXd& a) override;
  // What each part's network read at the last frame (the teacher's training samples).
  const std::vector<Eigen::VectorXd>& inputs() const { return inputs_; }
  // The rig muscles (Rig::muscles indices) each part drives, in output order.
  const std::vector<std::vector<int>>& part_muscles() const { return muscles_; }
  // The joint coordinates (joint_positions() indices) each part's acceleration outputs give,
  // in output order (none for activation outputs).
  const std::vector<std::vector<int>>& part_coordinates() const { return coordinates_; }

 private:
  // The activations for the acceleration outputs of every part at this frame.
  void solve_accelerations(double time, const std::vector<Eigen::Isometry3d>& X_WB,
                           Eigen::VectorXd& a);

  const Controller& controller_;
  const ControllerFeatures& features_;
  std::vector<RigChain> chains_;
  std::vector<std::vector<int>> muscles_;      // [part] Rig::muscles indices
  std::vector<std::vector<int>> coordinates_;  // [part] joint_positions() indices
  std::size_t coordinate_count_;               // the rig's joint coordinates
  bool accelerations_ = false;                 // whether the parts' outputs are accelerations
  std::optional<StaticOptimization> muscle_solver_;
  const PhysicsWorld* world_ = nullptr;  // the replay's (start): joint coordinates read from it
  std::vector<bool> pulls_;              // [muscle] whether a part drives it
  std::vector<Eigen::VectorXd> inputs_, outputs_;
  // [part] the simulated pose's features at this frame and the one before (velocity feedback)
  std::vector<Eigen::VectorXd> simulated_, simulated_before_;
  std::vector<std::vector<Eigen::VectorXd>> work_;
};

// A controller with the features of the clip it replays, owned together: the activation
// source simulate --network drives a rig with.
class ControllerSource final : public ActivationSource {
 public:
  // Errors as for controller_features (`root_poses` its) and ControllerActivations.
  ControllerSource(Controller controller, const Motion& motion, const Rig& rig, MuscleModel model,
                   const std::vector<Eigen::Isometry3d>& root_poses);
  void start(PhysicsWorld& world, const MuscleDrive& drive) override {
    source_.start(world, drive);
  }
  void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                   Eigen::VectorXd& a) override {
    source_.activations(frame, time, X_WB, a);
  }

 private:
  Controller controller_;
  ControllerFeatures features_;
  ControllerActivations source_;
};

// Wires a controller read from a file that did not say what its networks read and drive
// (the thesis's .net): network p reads chain p with the default input model and drives that
// chain's muscles (chain_muscles), or, for a single network, every muscle of the rig.
void wire_controller(Controller& controller, const Rig& rig);

// Several controllers as one, driving one motion (simulate's repeated --network): each one's
// chain indices offset by the chains those before it read (their highest index + 1), so that
// networks trained each on a one-finger motion drive the chains of a whole-hand motion in the
// order given; muscles stay as they are named. `sources` (one per controller) name them in
// messages: a muscle two of them drive is an Error naming it and both.
Controller merge_controllers(const std::vector<Controller>& controllers,
                             const std::vector<SourceLocation>& sources);

}  // namespace sinew
