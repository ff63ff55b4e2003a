#pragma once
// The thesis's rig files as read (appendix C: .jnt, .mus, .end) and rig-import's joint
// settings: plain records, in the unit and world space of the file they came from, each
// with the place it was read from so that the builder (lib/rig/rig_builder.h) can point
// at the line that is wrong. The readers live in formats/ (jnt.h, mus.h, end.h,
// limits_file.h); the records live here so that lib/ can build a rig from them.

#include <optional>
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/geometry/maya_matrix.h"
#include "lib/rig/rig.h"

namespace sinew {

// One <jnt> of a .jnt file.
struct JointRecord {
  std::string name;
  JointType type = JointType::Revolute;
  std::string actor1, actor2;  // the two bodies, in no particular order (appendix C mixes them)
  MayaMatrix matrix{};         // X_WJ as Maya writes it; translation in the file's unit
  SourceLocation source;       // the <jnt> line
  SourceLocation actor1_source, actor2_source;
};

// What a muscle locator is (table 4.3's "Locator Type").
enum class LocatorKind { Origin, Intermediate, Insertion };

// One <origin>, <intermediate> or <insertion> of a .mus file.
struct LocatorRecord {
  LocatorKind kind = LocatorKind::Intermediate;
  int order = 0;                  // place along the strand, 0 = origin
  std::string segment;            // the body it lies on
  std::optional<double> height;   // sinew's extension (table 4.3's Height), the file's unit
  MayaMatrix matrix{};            // the locator's frame; its translation is the foot F_p
  SourceLocation source;          // the opening tag
  SourceLocation segment_source;  // the segment= line
};

// One <muscle> of a <musclegroup>: a strand, locators sorted by order.
struct MuscleStrandRecord {
  std::vector<LocatorRecord> locators;
  SourceLocation source;
};

// One <musclegroup id=...>.
struct MuscleGroupRecord {
  std::string id;
  std::vector<MuscleStrandRecord> strands;
  SourceLocation source;
};

// The <endeffectorpoint> of an .end file.
struct EndEffectorRecord {
  std::string name;
  std::string link_joint;  // linkID: the joint the chain starts from
  std::string end_body;    // endlink: the body the point lies on
  MayaMatrix matrix{};     // the point's frame; translation in the file's unit
  SourceLocation source, link_source, end_source;
};

// One override of a joint's defaults, from --limit, --joint-stiffness, --joint-damping or
// a limits file (formats/limits.md). Angles in degrees and lengths in metres as written;
// the builder converts.
struct JointSetting {
  enum class Kind { Range, Free, Stiffness, Damping };
  Kind kind = Kind::Range;
  std::string joint;
  std::string axis;             // Range, Free: the axis ("flexion", "x", ...)
  double lower = 0, upper = 0;  // Range: degrees (rotation) or metres (translation)
  double value = 0;             // Stiffness: N·m/rad; Damping: N·m·s/rad
  SourceLocation source;
};

}  // namespace sinew
