#include "formats/vec.h"

#include <cmath>
#include <optional>

#include "formats/length_unit.h"
#include "formats/line_ends.h"
#include "formats/numbers.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"
#include "formats/text_words.h"
#include "lib/core/error.h"
#include "lib/geometry/maya_matrix.h"
#include "lib/motion/pose_differential.h"

namespace sinew {
namespace {

// The lines of a motion file, walked in place. Motion files are large (a million frames of
// one chain is about a gigabyte) and fixed in shape, so this reader matches the lines it
// expects as it goes instead of building TaggedReader's table of every line; the lexical
// rules are the same (formats/tagged_text.h): blank lines skipped, CRLF accepted, tag names
// compared without regard to case.
class LineCursor {
 public:
  LineCursor(std::string file, std::string_view text) : file_(std::move(file)), text_(text) {
    if (text_.size() >= 3 && text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
    advance();
  }

  bool at_end() const { return at_end_; }
  std::string_view line() const { return line_; }
  int number() const { return number_; }
  const std::string& file() const { return file_; }

  void advance() {
    while (next_ < text_.size() || (next_ == text_.size() && !consumed_end_)) {
      std::size_t end = text_.find('\n', next_);
      if (end == std::string_view::npos) {
        end = text_.size();
        consumed_end_ = true;
      }
      std::string_view text = trim_blanks(text_.substr(next_, end - next_));
      next_ = end + 1;
      ++counted_;
      if (!text.empty()) {
        line_ = text;
        number_ = counted_;
        return;
      }
    }
    at_end_ = true;
    line_ = {};
    number_ = counted_ - (!text_.empty() && text_.back() == '\n' ? 1 : 0);
    if (number_ < 0) number_ = 0;
  }

  std::string found() const { return at_end_ ? "end of file" : "'" + std::string(line_) + "'"; }
  [[noreturn]] void fail(const std::string& message) const {
    throw Error({file_, number_}, message);
  }
  [[noreturn]] void fail_at(int line, const std::string& message) const {
    throw Error({file_, line}, message);
  }

  // What is inside the brackets of a tag line, trimmed, or nullopt for another line.
  std::optional<std::string_view> inside() const {
    if (at_end_ || line_.size() < 2 || line_.front() != '<' || line_.back() != '>')
      return std::nullopt;
    return trim_blanks(line_.substr(1, line_.size() - 2));
  }
  bool is_tag(std::string_view name) const {
    std::optional<std::string_view> in = inside();
    return in && same_name(*in, name);
  }
  bool is_end_tag(std::string_view name) const {
    std::optional<std::string_view> in = inside();
    return in && !in->empty() && in->front() == '/' && same_name(trim_blanks(in->substr(1)), name);
  }
  // The value of <name=value>, or nullopt for another line.
  std::optional<std::string_view> tag_value(std::string_view name) const {
    std::optional<std::string_view> in = inside();
    if (!in) return std::nullopt;
    std::size_t equals = in->find('=');
    if (equals == std::string_view::npos || !same_name(trim_blanks(in->substr(0, equals)), name))
      return std::nullopt;
    return trim_blanks(in->substr(equals + 1));
  }

  void expect_tag(std::string_view name) {
    if (!is_tag(name)) fail("expected <" + std::string(name) + ">, found " + found());
    advance();
  }
  void expect_end_tag(std::string_view name) {
    if (!is_end_tag(name)) fail("expected </" + std::string(name) + ">, found " + found());
    advance();
  }
  // A line of three numbers.
  Eigen::Vector3d expect_triple(std::string_view what) {
    if (at_end_ || inside())
      fail("expected the three numbers of " + std::string(what) + ", found " + found());
    Eigen::Vector3d v;
    std::string_view rest = line_;
    int count = 0;
    while (true) {
      while (!rest.empty() && is_blank(rest.front())) rest.remove_prefix(1);
      if (rest.empty()) break;
      std::size_t length = 0;
      while (length < rest.size() && !is_blank(rest[length])) ++length;
      std::string_view word = rest.substr(0, length);
      rest.remove_prefix(length);
      if (count == 3) fail(std::string(what) + ": more than three numbers");
      std::optional<double> value = parse_double(word);
      if (!value) fail(std::string(what) + ": '" + std::string(word) + "' is not a finite number");
      v[count++] = *value;
    }
    if (count != 3)
      fail(std::string(what) + ": expected three numbers, found " + std::to_string(count));
    advance();
    return v;
  }
  // <name> triple </name>
  Eigen::Vector3d expect_block(std::string_view name) {
    expect_tag(name);
    Eigen::Vector3d v = expect_triple(name);
    expect_end_tag(name);
    return v;
  }

 private:
  std::string file_;
  std::string_view text_;
  std::size_t next_ = 0;
  bool consumed_end_ = false;
  bool at_end_ = false;
  std::string_view line_;
  int number_ = 0;
  int counted_ = 0;
};

// A vector as written, before its fields are reconciled.
struct RawVector {
  int line = 0;  // of <vector>
  Eigen::Vector3d coords, dcosines, pos;
};

// How far apart fields may be and still agree: the file's numbers are rounded (appendix C
// writes six significant digits), so the tolerances scale with the positions' size.
constexpr double kRelativeTolerance = 1e-4;
constexpr double kAngleTolerance = 1e-3;  // rad

bool vectors_agree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double scale) {
  return (a - b).norm() <= kRelativeTolerance * scale + 1e-300;
}

bool angles_agree(const Eigen::Vector3d& dcosines, const Eigen::Vector3d& v) {
  return v.squaredNorm() > 0 &&
         (direction_angles(v) - dcosines).cwiseAbs().maxCoeff() <= kAngleTolerance;
}

// The disagreements the reader resolved, reported once per kind with a count.
struct Disagreement {
  int first_line = 0;
  int count = 0;
  void note(int line) {
    if (count++ == 0) first_line = line;
  }
};

class VecParser {
 public:
  VecParser(const std::string& file_name, std::string_view text, double unitless_units_per_metre)
      : in_(file_name, text), units_per_metre_(unitless_units_per_metre) {}

  VecFile parse() {
    if (in_.at_end()) in_.fail_at(1, "empty file");
    in_.expect_tag("motion");
    parse_header();
    while (!in_.is_end_tag("motion")) {
      if (in_.at_end()) in_.fail("unexpected end of file: expected <frame=N> or </motion>");
      parse_frame();
    }
    in_.advance();
    if (!in_.at_end()) in_.fail("text after </motion>: " + in_.found());
    report(coords_wrong_,
           "coords disagree with pos and dcosines (appendix C's sample repeats y in place of z); "
           "used the pos differences");
    report(dcosines_wrong_, "dcosines disagree with coords and pos; recomputed them from coords");
    report(
        pos_wrong_,
        "pos disagree with coords and dcosines; rebuilt the points from the first pos and coords");
    return std::move(result_);
  }

 private:
  void parse_header() {
    bool have_unit = false, have_time = false;
    while (true) {
      if (std::optional<std::string_view> unit = in_.tag_value("unit")) {
        if (have_unit) in_.fail("a second <unit=...>");
        std::optional<double> metres = metres_per_unit(*unit);
        if (!metres)
          in_.fail("unit: '" + std::string(*unit) + "' is not one of " +
                   std::string(kLengthUnitNames));
        units_per_metre_ = 1 / *metres;
        have_unit = true;
      } else if (std::optional<std::string_view> time = in_.tag_value("frametime")) {
        if (have_time) in_.fail("a second <frametime=...>");
        std::optional<double> seconds = parse_double(*time);
        if (!seconds || *seconds <= 0)
          in_.fail("frametime: '" + std::string(*time) + "' is not a positive number");
        result_.motion.frame_time = *seconds;
        have_time = true;
      } else {
        return;
      }
      in_.advance();
    }
  }

  void parse_frame() {
    std::optional<std::string_view> value = in_.tag_value("frame");
    if (!value) in_.fail("expected <frame=N> or </motion>, found " + in_.found());
    std::optional<long long> number = parse_integer(*value);
    if (!number) in_.fail("frame: '" + std::string(*value) + "' is not a frame number");
    const std::vector<MotionFrame>& frames = result_.motion.frames;
    if (!frames.empty() && *number <= frames.back().number) {
      in_.fail("frame " + std::to_string(*number) + " after frame " +
               std::to_string(frames.back().number) + ": frame numbers must increase");
    }
    int frame_line = in_.number();
    in_.advance();
    MotionFrame frame;
    frame.number = *number;
    while (!in_.is_end_tag("frame")) {
      if (!in_.is_tag("vectorchain"))
        in_.fail("expected <vectorchain> or </frame>, found " + in_.found());
      frame.chains.push_back(parse_chain(static_cast<int>(frame.chains.size())));
    }
    if (frame.chains.empty())
      in_.fail_at(frame_line, "frame " + std::to_string(*number) + " has no vector chain");
    in_.advance();
    check_same_chains(frame, frame_line);
    result_.motion.frames.push_back(std::move(frame));
  }

  VectorChain parse_chain(int index) {
    in_.advance();  // <vectorchain>
    VectorChain chain;
    chain.id = index;
    if (std::optional<std::string_view> id = in_.tag_value("id")) {
      std::optional<long long> value = parse_integer(*id);
      if (!value || *value < 0 || *value > 1000000)
        in_.fail("id: '" + std::string(*id) + "' is not a chain id");
      chain.id = static_cast<int>(*value);
      in_.advance();
    }
    if (in_.is_tag("rootframe")) chain.R_WR = parse_root_frame();
    std::vector<RawVector> raw;
    while (in_.is_tag("vector")) {
      RawVector vector;
      vector.line = in_.number();
      in_.advance();
      vector.coords = in_.expect_block("coords");
      vector.dcosines = in_.expect_block("dcosines");
      vector.pos = in_.expect_block("pos");
      in_.expect_end_tag("vector");
      raw.push_back(vector);
    }
    if (raw.empty()) in_.fail("expected <vector>, found " + in_.found());
    chain.endnode = in_.expect_block("endnode");
    in_.expect_end_tag("vectorchain");
    reconcile(raw, chain);
    return chain;
  }

  // <rootframe>, the root frame's x, y and z axes in W (one per line), </rootframe>.
  Eigen::Matrix3d parse_root_frame() {
    int line = in_.number();
    in_.advance();
    MayaMatrix rows{};  // the axes as a Maya matrix's rows
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d v = in_.expect_triple("rootframe");
      for (int k = 0; k < 3; ++k) rows[4 * axis + k] = v[k];
    }
    in_.expect_end_tag("rootframe");
    Eigen::Matrix3d R;
    for (int axis = 0; axis < 3; ++axis) R.col(axis) = maya_axis(rows, axis);
    // Taken as written, so that files round-trip; rounding to six digits is within 1e-5.
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-5 ||
        R.determinant() < 0) {
      in_.fail_at(line, "rootframe: the three axes are not an orthonormal right-handed frame");
    }
    return R;
  }

  // Picks, for each vector, the fields that agree (see parse_vec), and fills `chain`.
  void reconcile(const std::vector<RawVector>& raw, VectorChain& chain) {
    bool rebuild_points = false;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const Eigen::Vector3d& next_point = i + 1 < raw.size() ? raw[i + 1].pos : chain.endnode;
      Eigen::Vector3d from_pos = next_point - raw[i].pos;
      const Eigen::Vector3d& coords = raw[i].coords;
      if (coords.squaredNorm() == 0 && from_pos.squaredNorm() == 0)
        in_.fail_at(raw[i].line, "a zero-length vector");
      bool coords_pos =
          vectors_agree(coords, from_pos, raw[i].pos.norm() + next_point.norm() + coords.norm());
      bool coords_dcosines = angles_agree(raw[i].dcosines, coords);
      PoseVector vector;
      vector.pos = raw[i].pos / units_per_metre_;
      vector.coords = coords;
      if (coords_pos && !coords_dcosines) {
        dcosines_wrong_.note(raw[i].line);
      } else if (!coords_pos && angles_agree(raw[i].dcosines, from_pos)) {
        coords_wrong_.note(raw[i].line);
        vector.coords = from_pos;
      } else if (!coords_pos && coords_dcosines) {
        pos_wrong_.note(raw[i].line);
        rebuild_points = true;
      } else if (!coords_pos) {
        in_.fail_at(raw[i].line,
                    "this vector's coords, pos and dcosines disagree with one another");
      }
      if (vector.coords.squaredNorm() == 0) in_.fail_at(raw[i].line, "a zero-length vector");
      vector.coords /= units_per_metre_;
      vector.angles = direction_angles(vector.coords);
      chain.vectors.push_back(vector);
    }
    chain.endnode /= units_per_metre_;
    if (rebuild_points) {
      for (std::size_t i = 1; i < chain.vectors.size(); ++i) {
        chain.vectors[i].pos = chain.vectors[i - 1].pos + chain.vectors[i - 1].coords;
      }
      chain.endnode = chain.vectors.back().pos + chain.vectors.back().coords;
    }
  }

  void check_same_chains(const MotionFrame& frame, int line) const {
    if (result_.motion.frames.empty()) return;
    const MotionFrame& first = result_.motion.frames.front();
    auto describe = [](const MotionFrame& f) {
      std::string text;
      for (const VectorChain& chain : f.chains) {
        text += (text.empty() ? "" : ", ") + std::string("chain ") + std::to_string(chain.id) +
                " of " + std::to_string(chain.vectors.size()) + " vectors";
      }
      return text;
    };
    bool same = frame.chains.size() == first.chains.size();
    for (std::size_t c = 0; same && c < frame.chains.size(); ++c) {
      same = frame.chains[c].id == first.chains[c].id &&
             frame.chains[c].vectors.size() == first.chains[c].vectors.size();
    }
    if (!same) {
      in_.fail_at(line, "frame " + std::to_string(frame.number) + " has " + describe(frame) +
                            "; frame " + std::to_string(first.number) + " has " + describe(first) +
                            " (every frame must hold the same chains)");
    }
  }

  void report(const Disagreement& d, const std::string& message) {
    if (d.count == 0) return;
    std::string count = d.count == 1 ? "1 vector" : std::to_string(d.count) + " vectors";
    result_.warnings.push_back(
        Error({in_.file(), d.first_line}, "warning: in " + count + " (the first here), " + message)
            .describe());
  }

  LineCursor in_;
  double units_per_metre_;
  VecFile result_;
  Disagreement coords_wrong_, dcosines_wrong_, pos_wrong_;
};

}  // namespace

VecFile parse_vec(const std::string& file_name, std::string_view text,
                  double unitless_units_per_metre) {
  check_line_ends(file_name, text);
  return VecParser(file_name, text, unitless_units_per_metre).parse();
}

VecFile read_vec_file(const std::string& path, double unitless_units_per_metre) {
  std::string text = read_text_file(path);
  return parse_vec(path, text, unitless_units_per_metre);
}

std::string format_vec(const Motion& motion, const std::string& unit) {
  std::optional<double> metres = metres_per_unit(unit);
  if (!metres) throw Error("unknown length unit '" + unit + "'");
  const double scale = 1 / *metres;
  auto scaled = [scale](const Eigen::Vector3d& v) -> Eigen::Vector3d { return v * scale; };
  TaggedWriter out;
  out.tag("motion");
  out.tag("unit", unit);
  if (motion.frame_time) out.tag("frametime", format_double(*motion.frame_time));
  for (const MotionFrame& frame : motion.frames) {
    out.tag("frame", std::to_string(frame.number));
    for (const VectorChain& chain : frame.chains) {
      out.tag("vectorchain");
      out.tag("id", std::to_string(chain.id));
      if (chain.R_WR) {
        out.tag("rootframe");
        for (int axis = 0; axis < 3; ++axis)
          out.numbers(Eigen::Vector3d(chain.R_WR->col(axis)).data(), 3);
        out.end_tag("rootframe");
      }
      for (const PoseVector& vector : chain.vectors) {
        out.tag("vector");
        out.tag("coords");
        out.numbers(scaled(vector.coords).data(), 3);
        out.end_tag("coords");
        out.tag("dcosines");
        out.numbers(vector.angles.data(), 3);
        out.end_tag("dcosines");
        out.tag("pos");
        out.numbers(scaled(vector.pos).data(), 3);
        out.end_tag("pos");
        out.end_tag("vector");
      }
      out.tag("endnode");
      out.numbers(scaled(chain.endnode).data(), 3);
      out.end_tag("endnode");
      out.end_tag("vectorchain");
    }
    out.end_tag("frame");
  }
  out.end_tag("motion");
  return out.text();
}

}  // namespace sinew
