#include "formats/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string_view>

#include "formats/line_ends.h"
#include "formats/numbers.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"
#include "formats/text_words.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

struct Token {
  std::string_view text;
  int line = 0;
};

// One channel of a joint: a translation along, or a rotation (degrees) about, axis 0..2.
struct Channel {
  bool rotation = false;
  int axis = 0;
};

struct BvhJoint {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<Channel> channels;
};

// Splits the text into whitespace-separated tokens with their line numbers; braces are
// tokens of their own even when written against a name ("Hips{").
std::vector<Token> tokenize(std::string_view text, int* last_line) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (is_blank(c)) {
      ++i;
    } else if (c == '{' || c == '}') {
      tokens.push_back({text.substr(i, 1), line});
      ++i;
    } else {
      std::size_t start = i;
      while (i < text.size() && !is_blank(text[i]) && text[i] != '\n' && text[i] != '{' &&
             text[i] != '}')
        ++i;
      tokens.push_back({text.substr(start, i - start), line});
    }
  }
  *last_line = (!text.empty() && text.back() == '\n') ? line - 1 : line;
  return tokens;
}

class BvhParser {
 public:
  BvhParser(const std::string& file_name, std::string_view text) : file_(file_name) {
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    tokens_ = tokenize(text, &last_line_);
  }

  SkeletonClip parse() {
    if (tokens_.empty()) throw Error({file_, 1}, "empty file");
    clip_.source = file_;
    expect_keyword("HIERARCHY");
    while (peek_is("ROOT")) {
      next();
      parse_joint(-1);
    }
    if (clip_.joints.empty()) fail_here("expected ROOT, found " + found());
    expect_keyword("MOTION");
    expect_keyword("Frames:");
    const Token& count_token = next_on_line(-1, "the frame count");
    std::optional<long long> count = parse_integer(count_token.text);
    if (!count || *count < 0)
      fail(count_token, "Frames: '" + std::string(count_token.text) + "' is not a frame count");
    expect_keyword("Frame");
    expect_keyword("Time:");
    const Token& time_token = next_on_line(-1, "the frame time");
    double frame_time = number(time_token, "Frame Time");
    if (!(frame_time > 0))
      fail(time_token, "Frame Time must be positive, found " + std::string(time_token.text));
    clip_.frame_time = frame_time;
    // The rest pose: every channel 0, each joint at its OFFSET, unturned.
    for (const BvhJoint& joint : joints_)
      clip_.rest.push_back({joint.offset, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Ones()});
    parse_frames(*count, count_token);
    return std::move(clip_);
  }

 private:
  [[noreturn]] void fail(const Token& token, const std::string& message) const {
    throw Error({file_, token.line}, message);
  }
  [[noreturn]] void fail_here(const std::string& message) const {
    if (at_end()) throw Error({file_, last_line_}, message);
    fail(tokens_[position_], message);
  }
  bool at_end() const { return position_ >= tokens_.size(); }
  std::string found() const {
    return at_end() ? "end of file" : "'" + std::string(tokens_[position_].text) + "'";
  }
  bool peek_is(std::string_view keyword) const {
    return !at_end() && same_name(tokens_[position_].text, keyword);
  }
  const Token& next() {
    if (at_end()) fail_here("unexpected end of file");
    return tokens_[position_++];
  }
  void expect_keyword(std::string_view keyword) {
    if (!peek_is(keyword)) fail_here("expected " + std::string(keyword) + ", found " + found());
    next();
  }
  // The next token, which must be on `line` (−1: the line of the token before it).
  const Token& next_on_line(int line, const std::string& what) {
    if (line < 0) line = position_ > 0 ? tokens_[position_ - 1].line : 0;
    if (at_end() || tokens_[position_].line != line) throw Error({file_, line}, "missing " + what);
    return next();
  }
  double number(const Token& token, const std::string& what) const {
    std::optional<double> value = parse_double(token.text);
    if (!value) fail(token, what + ": '" + std::string(token.text) + "' is not a finite number");
    return *value;
  }

  Eigen::Vector3d parse_offset() {
    const Token& keyword = next();
    Eigen::Vector3d offset;
    for (int k = 0; k < 3; ++k)
      offset[k] = number(next_on_line(keyword.line, "a coordinate of OFFSET"), "OFFSET");
    if (!at_end() && tokens_[position_].line == keyword.line && tokens_[position_].text != "}") {
      fail(tokens_[position_], "OFFSET has more than three numbers");
    }
    return offset;
  }

  std::vector<Channel> parse_channels(const std::string& joint) {
    const Token& keyword = next();
    const Token& count_token = next_on_line(keyword.line, "the channel count of CHANNELS");
    std::optional<long long> count = parse_integer(count_token.text);
    if (!count || *count < 0 || *count > 6) {
      fail(count_token, "CHANNELS of '" + joint + "': '" + std::string(count_token.text) +
                            "' is not a channel count (0 to 6)");
    }
    std::vector<Channel> channels;
    bool seen[2][3] = {};
    for (long long i = 0; i < *count; ++i) {
      if (at_end() || tokens_[position_].line != keyword.line) {
        throw Error({file_, keyword.line}, "CHANNELS of '" + joint + "' says " +
                                               std::to_string(*count) + " channels but lists " +
                                               std::to_string(i));
      }
      const Token& name = next();
      Channel channel;
      std::string_view kind = name.text.size() > 1 ? name.text.substr(1) : std::string_view();
      char axis = static_cast<char>(
          std::tolower(static_cast<unsigned char>(name.text.empty() ? ' ' : name.text[0])));
      if (axis < 'x' || axis > 'z' ||
          !(same_name(kind, "position") || same_name(kind, "rotation"))) {
        fail(name, "unknown channel '" + std::string(name.text) + "' of '" + joint +
                       "' (channels are Xposition, Yposition, Zposition, Xrotation, Yrotation, "
                       "Zrotation)");
      }
      channel.axis = axis - 'x';
      channel.rotation = same_name(kind, "rotation");
      if (seen[channel.rotation][channel.axis])
        fail(name, "channel '" + std::string(name.text) + "' of '" + joint + "' given twice");
      seen[channel.rotation][channel.axis] = true;
      channels.push_back(channel);
    }
    if (!at_end() && tokens_[position_].line == keyword.line && tokens_[position_].text != "}") {
      fail(tokens_[position_],
           "CHANNELS of '" + joint + "' lists more than " + std::to_string(*count) + " channels");
    }
    return channels;
  }

  // After ROOT or JOINT: name { OFFSET CHANNELS (JOINT ... | End Site {...})* }
  void parse_joint(int parent) {
    const Token& start = tokens_[position_ - 1];
    if (at_end() || tokens_[position_].text == "{")
      fail_here("missing the joint's name after " + std::string(start.text));
    std::string name(next().text);
    if (clip_.find_joint(name) >= 0) fail(start, "a second joint named '" + name + "'");
    if (++depth_ > kMaxDepth)
      fail(start, "joints nested more than " + std::to_string(kMaxDepth) + " deep");
    int index = static_cast<int>(clip_.joints.size());
    clip_.joints.push_back({name, parent, false});
    joints_.emplace_back();
    expect_keyword("{");
    bool have_offset = false, have_channels = false;
    while (true) {
      if (at_end()) fail_here("unexpected end of file in joint '" + name + "'");
      if (peek_is("}")) {
        next();
        break;
      }
      if (peek_is("OFFSET")) {
        if (have_offset) fail_here("a second OFFSET in joint '" + name + "'");
        joints_[index].offset = parse_offset();
        have_offset = true;
      } else if (peek_is("CHANNELS")) {
        if (have_channels) fail_here("a second CHANNELS in joint '" + name + "'");
        joints_[index].channels = parse_channels(name);
        have_channels = true;
      } else if (peek_is("JOINT")) {
        next();
        parse_joint(index);
      } else if (peek_is("End")) {
        next();
        expect_keyword("Site");
        parse_end_site(index);
      } else {
        fail_here("expected OFFSET, CHANNELS, JOINT, End Site or } in joint '" + name +
                  "', found " + found());
      }
    }
    --depth_;
    if (!have_offset) throw Error({file_, start.line}, "joint '" + name + "' has no OFFSET");
    if (!have_channels) throw Error({file_, start.line}, "joint '" + name + "' has no CHANNELS");
  }

  void parse_end_site(int parent) {
    const std::string& parent_name = clip_.joints[parent].name;
    expect_keyword("{");
    if (!peek_is("OFFSET"))
      fail_here("expected OFFSET in the End Site of '" + parent_name + "', found " + found());
    Eigen::Vector3d offset = parse_offset();
    expect_keyword("}");
    clip_.joints.push_back({parent_name + " End Site", parent, true});
    joints_.push_back({offset, {}});
  }

  void parse_frames(long long count, const Token& count_token) {
    std::size_t channel_count = 0;
    for (const BvhJoint& joint : joints_) channel_count += joint.channels.size();
    std::vector<double> values;
    while (!at_end()) {
      int line = tokens_[position_].line;
      values.clear();
      while (!at_end() && tokens_[position_].line == line)
        values.push_back(number(next(), "channel value"));
      long long frame = static_cast<long long>(clip_.frames.size()) + 1;
      if (values.size() != channel_count) {
        throw Error({file_, line}, "frame " + std::to_string(frame) + " has " +
                                       std::to_string(values.size()) +
                                       " values; the hierarchy has " +
                                       std::to_string(channel_count) + " channels");
      }
      clip_.frames.push_back(frame_poses(values));
    }
    // As other BVH readers do (assimp, bvhio, bvh-python), the frame lines are what counts:
    // an exporter's Frames: is often one off. A line cut short is still an error above.
    if (static_cast<long long>(clip_.frames.size()) != count) {
      clip_.warnings.push_back(
          Error({file_, count_token.line},
                "warning: Frames: " + std::to_string(count) + " but the file has " +
                    std::to_string(clip_.frames.size()) + " frame lines: all of them are read")
              .describe());
    }
    if (clip_.frames.empty()) {  // a skeleton without motion: its rest pose, as one frame
      clip_.frames.push_back(clip_.rest);
      clip_.warnings.push_back(Error({file_, count_token.line},
                                     "warning: no frame lines: the rest pose is read as "
                                     "the one frame")
                                   .describe());
    }
  }

  // Each joint's pose in its parent: X_PJ = T(OFFSET + position channels) · R_1 · R_2 · ...,
  // the rotations in the order the channels are written.
  std::vector<JointPose> frame_poses(const std::vector<double>& values) const {
    const double radians_per_degree = std::acos(-1.0) / 180;
    std::vector<JointPose> poses(joints_.size());
    std::size_t next_value = 0;
    for (std::size_t j = 0; j < joints_.size(); ++j) {
      poses[j].translation = joints_[j].offset;
      for (const Channel& channel : joints_[j].channels) {
        double value = values[next_value++];
        if (channel.rotation) {
          poses[j].rotation =
              poses[j].rotation *
              Eigen::AngleAxisd(value * radians_per_degree, Eigen::Vector3d::Unit(channel.axis));
        } else {
          poses[j].translation[channel.axis] += value;
        }
      }
      poses[j].rotation.normalize();
    }
    return poses;
  }

  static constexpr int kMaxDepth = 1000;  // deeper is no skeleton, and would exhaust the stack

  std::string file_;
  int depth_ = 0;
  std::vector<Token> tokens_;
  std::size_t position_ = 0;
  int last_line_ = 0;
  SkeletonClip clip_;
  std::vector<BvhJoint> joints_;  // parallel to clip_.joints
};

}  // namespace

SkeletonClip parse_bvh(const std::string& file_name, const std::string& text) {
  check_line_ends(file_name, text);
  return BvhParser(file_name, text).parse();
}

SkeletonClip read_bvh_file(const std::string& path) {
  return parse_bvh(path, read_text_file(path));
}

namespace {

constexpr double kDegreesPerRadian = 180 / 3.14159265358979323846;

// The angles (a, b, c) of R = R_i(a)·R_j(b)·R_k(c) for the axes `order` = (i, j, k), a
// permutation of (0, 1, 2), in degrees with b in [−90, 90]: the values of the channels
// written in that order (for ZXY, Zrotation Xrotation Yrotation).
Eigen::Vector3d euler_degrees(const Eigen::Quaterniond& rotation, const std::array<int, 3>& order) {
  const Eigen::Matrix3d R = rotation.normalized().toRotationMatrix();
  const auto [i, j, k] = order;
  const double s = (j - i + 3) % 3 == 1 ? 1.0 : -1.0;  // +1 for the cyclic orders XYZ, YZX, ZXY
  const double b = std::asin(std::clamp(s * R(i, k), -1.0, 1.0));
  double a = std::atan2(-s * R(j, k), R(k, k));
  double c = std::atan2(-s * R(i, j), R(i, i));
  if (std::abs(R(i, k)) > 1 - 1e-12) {  // gimbal lock: c folds into a
    c = 0;
    a = std::atan2(s * R(k, j), R(j, j));
  }
  return Eigen::Vector3d(a, b, c) * kDegreesPerRadian;
}

std::string triple(const Eigen::Vector3d& v) {
  return format_double(v.x()) + " " + format_double(v.y()) + " " + format_double(v.z());
}

void check_rigid(const SkeletonClip& clip, std::size_t joint) {
  const SkeletonJoint& j = clip.joints[joint];
  for (const std::vector<JointPose>& frame : clip.frames) {
    const JointPose& pose = frame[joint];
    if (!pose.scale.isApprox(Eigen::Vector3d::Ones(), 1e-12))
      throw Error("BVH: joint '" + j.name + "' is scaled");
    if (j.parent >= 0 && !pose.translation.isApprox(clip.frames.front()[joint].translation, 1e-9)) {
      throw Error("BVH: joint '" + j.name +
                  "' moves in its parent other than by turning; BVH offsets are fixed");
    }
  }
}

void write_joint(std::string& text, const SkeletonClip& clip, std::size_t joint,
                 const std::string& channels, const std::string& indent) {
  const SkeletonJoint& j = clip.joints[joint];
  const Eigen::Vector3d offset = j.parent < 0 || clip.frames.empty()
                                     ? Eigen::Vector3d::Zero()
                                     : clip.frames.front()[joint].translation;
  if (j.end_site) {
    text += indent + "End Site\n" + indent + "{\n" + indent + "\tOFFSET " + triple(offset) + "\n" +
            indent + "}\n";
    return;
  }
  text += indent + (j.parent < 0 ? "ROOT " : "JOINT ") + j.name + "\n" + indent + "{\n";
  text += indent + "\tOFFSET " + triple(offset) + "\n";
  text += indent + (j.parent < 0 ? "\tCHANNELS 6 Xposition Yposition Zposition " + channels + "\n"
                                 : "\tCHANNELS 3 " + channels + "\n");
  for (std::size_t child = joint + 1; child < clip.joints.size(); ++child) {
    if (clip.joints[child].parent == static_cast<int>(joint))
      write_joint(text, clip, child, channels, indent + "\t");
  }
  text += indent + "}\n";
}

}  // namespace

std::string format_bvh(const SkeletonClip& clip, const std::string& rotation_order) {
  std::array<int, 3> order{};
  std::string channels;
  for (std::size_t n = 0; n < 3 && rotation_order.size() == 3; ++n) {
    order[n] = rotation_order[n] - 'X';
    channels += (n ? " " : "") + std::string(1, rotation_order[n]) + "rotation";
  }
  if (rotation_order.size() != 3 ||
      std::is_permutation(order.begin(), order.end(), std::array<int, 3>{0, 1, 2}.begin()) ==
          false) {
    throw Error("BVH: rotation order '" + rotation_order + "' is not X, Y and Z in some order");
  }
  for (std::size_t j = 0; j < clip.joints.size(); ++j) check_rigid(clip, j);
  std::string text = "HIERARCHY\n";
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    if (clip.joints[j].parent < 0) write_joint(text, clip, j, channels, "");
  }
  text += "MOTION\nFrames: " + std::to_string(clip.frames.size()) +
          "\nFrame Time: " + format_double(clip.frame_time) + "\n";
  for (const std::vector<JointPose>& frame : clip.frames) {
    std::string line;
    // Channel values in the order the hierarchy declares them: depth first, as written.
    std::function<void(std::size_t)> values = [&](std::size_t joint) {
      if (clip.joints[joint].end_site) return;
      if (clip.joints[joint].parent < 0)
        line += (line.empty() ? "" : " ") + triple(frame[joint].translation);
      line += (line.empty() ? "" : " ") + triple(euler_degrees(frame[joint].rotation, order));
      for (std::size_t child = joint + 1; child < clip.joints.size(); ++child) {
        if (clip.joints[child].parent == static_cast<int>(joint)) values(child);
      }
    };
    for (std::size_t j = 0; j < clip.joints.size(); ++j) {
      if (clip.joints[j].parent < 0) values(j);
    }
    text += line + "\n";
  }
  return text;
}

}  // namespace sinew
