#pragma once
// Option values that are small texts with structure, shared by rig-import's command line
// and the limits file (formats/limits.md): NAME=NUMBER and JOINT.KEY=VALUE.

#include <string>
#include <string_view>

#include "lib/rig/rig_records.h"

namespace sinew {

struct NamedNumber {
  std::string name;
  double value = 0;
};

// "NAME=NUMBER" (--force GROUP=N, --joint-stiffness JOINT=K). Anything else is an Error at
// `where` (for an option: {"--force", 0}).
NamedNumber parse_named_number(std::string_view text, const SourceLocation& where);

// A joint setting from its key "JOINT.KEY" and value: KEY an axis name with "LO:HI"
// (degrees for rotations, metres for translations) or "free", or `stiffness` / `damping`
// with a non-negative number. The joint is the text before the last '.'.
JointSetting parse_joint_setting(std::string_view key, std::string_view value,
                                 const SourceLocation& where);

// "JOINT=VALUE" as a Stiffness or Damping setting (--joint-stiffness, --joint-damping).
JointSetting parse_joint_spring(JointSetting::Kind kind, std::string_view text,
                                const SourceLocation& where);

// "JOINT.AXIS=LO:HI" or "JOINT.AXIS=free" (--limit).
JointSetting parse_joint_limit(std::string_view text, const SourceLocation& where);

// The text parse_joint_setting reads back: "MCPJnt.flexion=0:90", "PIPJnt.stiffness=0.05".
std::string format_joint_setting(const JointSetting& setting);

}  // namespace sinew
