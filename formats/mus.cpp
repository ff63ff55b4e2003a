#include "formats/mus.h"

#include <algorithm>
#include <set>

#include "formats/tagged_fields.h"
#include "formats/text_file.h"

namespace sinew {
namespace {

const char* kind_tag(LocatorKind kind) {
  switch (kind) {
    case LocatorKind::Origin:
      return "origin";
    case LocatorKind::Intermediate:
      return "intermediate";
    case LocatorKind::Insertion:
      break;
  }
  return "insertion";
}

bool peek_locator(const TaggedReader& reader, LocatorKind* kind) {
  for (LocatorKind k : {LocatorKind::Origin, LocatorKind::Intermediate, LocatorKind::Insertion}) {
    if (reader.peek_is_tag(kind_tag(k))) {
      *kind = k;
      return true;
    }
  }
  return false;
}

LocatorRecord parse_locator(TaggedReader& reader, LocatorKind kind) {
  TaggedRecord record =
      read_tagged_record(reader, kind_tag(kind), {"order", "segment", "height"}, true);
  LocatorRecord locator;
  locator.kind = kind;
  locator.source = reader.where(*record.open);
  const TaggedLine& order = required_field(reader, record, "order");
  long long value = reader.integer(order, order.value, "order");
  if (value < 0 || value > 1000000)
    reader.fail(order, "order: " + order.value + " is not a locator's place");
  locator.order = static_cast<int>(value);
  locator.segment = required_name(reader, record, "segment");
  locator.segment_source = reader.where(*record.find("segment"));
  if (const TaggedLine* height = record.find("height")) {
    locator.height = reader.number(*height, height->value, "height");
    if (*locator.height < 0) reader.fail(*height, "height: must not be negative");
  }
  locator.matrix = required_matrix(reader, record);
  return locator;
}

// Sorts by order and checks the path: orders 0..n-1 each once, the origin first, the
// insertion last.
void check_strand(const TaggedReader& reader, const TaggedLine& open,
                  std::vector<LocatorRecord>& locators) {
  if (locators.size() < 2) reader.fail(open, "a <muscle> needs an <origin> and an <insertion>");
  int count = static_cast<int>(locators.size());
  std::vector<bool> seen(locators.size(), false);
  for (const LocatorRecord& locator : locators) {
    std::string order = "order=" + std::to_string(locator.order) + ": ";
    if (locator.order >= count) {
      throw Error(locator.source, order + "the " + std::to_string(count) +
                                      " locators of this <muscle> have orders 0 to " +
                                      std::to_string(count - 1));
    }
    if (seen[locator.order])
      throw Error(locator.source, order + "a second locator of this <muscle> with this order");
    seen[locator.order] = true;
  }
  std::sort(locators.begin(), locators.end(),
            [](const LocatorRecord& a, const LocatorRecord& b) { return a.order < b.order; });
  for (const LocatorRecord& locator : locators) {
    bool first = locator.order == 0, last = locator.order == count - 1;
    if ((locator.kind == LocatorKind::Origin) != first) {
      throw Error(locator.source,
                  first ? "order=0 must be the <origin>" : "the <origin> must have order=0");
    }
    if ((locator.kind == LocatorKind::Insertion) != last) {
      throw Error(locator.source, last ? "the last order must be the <insertion>"
                                       : "the <insertion> must have the last order");
    }
  }
}

MuscleStrandRecord parse_strand(TaggedReader& reader) {
  const TaggedLine& open = reader.expect_tag("muscle");
  MuscleStrandRecord strand;
  strand.source = reader.where(open);
  LocatorKind kind{};
  while (peek_locator(reader, &kind)) strand.locators.push_back(parse_locator(reader, kind));
  if (!reader.peek_is_end_tag("muscle")) {
    reader.fail_here(
        "expected <origin>, <intermediate>, <insertion> or </muscle> (for the <muscle> of line " +
        std::to_string(open.line) + "), found " + reader.found());
  }
  reader.next();
  check_strand(reader, open, strand.locators);
  return strand;
}

MuscleGroupRecord parse_group(TaggedReader& reader) {
  const TaggedLine& open = reader.expect_tag("musclegroup");
  MuscleGroupRecord group;
  group.source = reader.where(open);
  for (const auto& [key, value] : open.attributes) {
    if (!same_name(key, "id")) reader.fail(open, "<musclegroup>: unknown attribute '" + key + "'");
    group.id = value;
  }
  if (group.id.empty()) reader.fail(open, "<musclegroup> without an id=");
  while (reader.peek_is_tag("muscle")) group.strands.push_back(parse_strand(reader));
  if (!reader.peek_is_end_tag("musclegroup")) {
    reader.fail_here("expected <muscle> or </musclegroup> (for the <musclegroup> of line " +
                     std::to_string(open.line) + "), found " + reader.found());
  }
  if (group.strands.empty()) reader.fail(open, "muscle group '" + group.id + "' has no <muscle>");
  reader.next();
  return group;
}

}  // namespace

std::vector<MuscleGroupRecord> parse_mus(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error({file_name, 1}, "empty file");
  reader.expect_tag("muscleset");
  std::vector<MuscleGroupRecord> groups;
  std::set<std::string> ids;
  while (reader.peek_is_tag("musclegroup")) {
    const TaggedLine& start = reader.peek();
    MuscleGroupRecord group = parse_group(reader);
    if (!ids.insert(group.id).second)
      reader.fail(start, "a second muscle group '" + group.id + "'");
    groups.push_back(std::move(group));
  }
  // Appendix C's sample closes the set with </muscleaset>.
  if (!reader.peek_is_end_tag("muscleset") && !reader.peek_is_end_tag("muscleaset")) {
    reader.fail_here("expected <musclegroup> or </muscleset>, found " + reader.found());
  }
  reader.next();
  if (!reader.at_end()) reader.fail_here("text after </muscleset>");
  return groups;
}

std::vector<MuscleGroupRecord> read_mus_file(const std::string& path) {
  return parse_mus(path, read_text_file(path));
}

std::string format_mus(const std::vector<MuscleGroupRecord>& groups) {
  TaggedWriter out;
  out.tag("muscleset");
  for (const MuscleGroupRecord& group : groups) {
    out.tag("musclegroup", {{"id", group.id}});
    for (const MuscleStrandRecord& strand : group.strands) {
      out.tag("muscle");
      for (const LocatorRecord& locator : strand.locators) {
        out.tag(kind_tag(locator.kind));
        out.field("order", std::to_string(locator.order));
        out.field("segment", locator.segment);
        if (locator.height) out.field("height", *locator.height);
        out.matrix(locator.matrix);
        out.end_tag(kind_tag(locator.kind));
      }
      out.end_tag("muscle");
    }
    out.end_tag("musclegroup");
  }
  out.end_tag("muscleset");
  return out.text();
}

}  // namespace sinew
