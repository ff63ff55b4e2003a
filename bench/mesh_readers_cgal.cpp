// hull-gen's OBJ, OFF, PLY and STL readers (formats/obj.h ...) against CGAL's (CGAL::IO::read_OBJ
// ...), which the project links already: which of the mesh fixtures (tests/data/meshes) and of
// their broken variants each accepts, and how fast each reads a large mesh (median of several
// runs, both on the same bytes in the same run). The reason the hand-written readers stay
// (formats/meshes.md) is this table.

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include "bench/ratio.h"
#include "formats/obj.h"
#include "formats/off.h"
#include "formats/ply.h"
#include "formats/stl.h"
#include "lib/core/error.h"

namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;
using Clock = std::chrono::steady_clock;

enum class Format { Obj, Off, Ply, Stl };

// The points the reader found, or -1 where it refused the bytes.
long sinew_points(Format format, const std::string& bytes) {
  try {
    switch (format) {
      case Format::Obj:
        return static_cast<long>(sinew::parse_obj_points("m", bytes).size());
      case Format::Off:
        return static_cast<long>(sinew::parse_off_points("m", bytes).size());
      case Format::Ply:
        return static_cast<long>(sinew::parse_ply_points("m", bytes).size());
      case Format::Stl:
        return static_cast<long>(sinew::parse_stl_points("m", bytes).size());
    }
  } catch (const sinew::Error&) {
  }
  return -1;
}

long cgal_points(Format format, const std::string& bytes) {
  std::istringstream in(bytes, std::ios::binary);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::array<std::size_t, 3>> triangles;
  bool ok = false;
  switch (format) {
    case Format::Obj:
      ok = CGAL::IO::read_OBJ(in, points, polygons);
      break;
    case Format::Off:
      ok = CGAL::IO::read_OFF(in, points, polygons);
      break;
    case Format::Ply:
      ok = CGAL::IO::read_PLY(in, points, polygons);
      break;
    case Format::Stl:
      ok = CGAL::IO::read_STL(in, points, triangles);
      break;
  }
  return ok ? static_cast<long>(points.size()) : -1;
}

// cgal_points in a child process: CGAL's OFF reader crashes on some broken files. Returns −2
// where the child died of a signal, its number in `signal_out`.
long cgal_points_isolated(Format format, const std::string& bytes, int& signal_out) {
  int channel[2];
  if (pipe(channel) != 0) return cgal_points(format, bytes);
  const pid_t child = fork();
  if (child == 0) {
    close(channel[0]);
    const long points = cgal_points(format, bytes);
    const ssize_t written = write(channel[1], &points, sizeof points);
    _exit(written == sizeof points ? 0 : 1);
  }
  close(channel[1]);
  long points = -1;
  const ssize_t got = read(channel[0], &points, sizeof points);
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFSIGNALED(status)) {
    signal_out = WTERMSIG(status);
    return -2;
  }
  return got == sizeof points ? points : -1;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// The line number (0-based) of the first vertex line and of the first face line of a text
// mesh, −1 where it has none.
std::pair<int, int> data_lines(Format format, const std::vector<std::string>& lines) {
  int vertex = -1, face = -1;
  const auto starts = [&](int i, const char* word) {
    return lines[static_cast<std::size_t>(i)].rfind(word, 0) == 0;
  };
  const int n = static_cast<int>(lines.size());
  if (format == Format::Obj) {
    for (int i = 0; i < n; ++i) {
      if (vertex < 0 && starts(i, "v ")) vertex = i;
      if (face < 0 && starts(i, "f ")) face = i;
    }
  } else if (format == Format::Stl) {
    for (int i = 0; i < n && vertex < 0; ++i) {
      if (lines[static_cast<std::size_t>(i)].find("vertex") != std::string::npos) vertex = i;
    }
  } else if (format == Format::Off) {
    int counts = -1;
    for (int i = 1; i < n && counts < 0; ++i) {
      if (!lines[static_cast<std::size_t>(i)].empty() && !starts(i, "#")) counts = i;
    }
    vertex = counts + 1;
    face = vertex + std::stoi(lines[static_cast<std::size_t>(counts)]);
  } else {
    for (int i = 0; i < n; ++i) {
      if (starts(i, "end_header")) vertex = i + 1;
    }
    for (int i = 0; i < n; ++i) {
      if (starts(i, "element vertex"))
        face = vertex + std::stoi(lines[static_cast<std::size_t>(i)].substr(15));
    }
  }
  return {vertex, face};
}

// The line with its first number (after `skip` words) replaced by `word`.
std::string replace_word(const std::string& line, int skip, const std::string& word) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  words.at(static_cast<std::size_t>(skip)) = word;
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

struct Variant {
  std::string name, bytes;
};

// The broken variants of a valid file that make sense for its format and encoding.
std::vector<Variant> broken_variants(Format format, const std::string& file,
                                     const std::string& bytes) {
  std::vector<Variant> variants{{"empty", ""}, {"cut in half", bytes.substr(0, bytes.size() / 2)}};
  const bool binary = file.find("binary") != std::string::npos ||
                      file.find("_le") != std::string::npos ||
                      file.find("_be") != std::string::npos;
  if (format == Format::Stl && binary) {
    std::string more = bytes;
    std::uint32_t count;
    std::memcpy(&count, more.data() + 80, 4);
    ++count;
    std::memcpy(more.data() + 80, &count, 4);
    variants.push_back({"triangle count + 1", more});
  }
  if (format == Format::Ply) {
    std::string more = bytes;
    const std::size_t at = more.find("element vertex ");
    const std::size_t end = more.find('\n', at);
    more.replace(at, end - at,
                 "element vertex " + std::to_string(std::stoi(more.substr(at + 15)) + 1));
    variants.push_back({"vertex count + 1", more});
  }
  if (binary) return variants;
  const std::vector<std::string> lines = lines_of(bytes);
  const auto [vertex, face] = data_lines(format, lines);
  const int skip = format == Format::Obj ? 1 : format == Format::Stl ? 1 : 0;
  for (const char* word : {"abc", "nan", "1e999"}) {
    std::vector<std::string> changed = lines;
    changed[static_cast<std::size_t>(vertex)] =
        replace_word(changed[static_cast<std::size_t>(vertex)], skip, word);
    variants.push_back({std::string("coordinate '") + word + "'", joined(changed)});
  }
  if (format == Format::Off) {
    std::vector<std::string> changed = lines;
    changed[static_cast<std::size_t>(vertex - 1)] =
        replace_word(changed[static_cast<std::size_t>(vertex - 1)], 0,
                     std::to_string(std::stoi(lines[static_cast<std::size_t>(vertex - 1)]) + 1));
    variants.push_back({"vertex count + 1", joined(changed)});
  }
  if (face >= 0 && face < static_cast<int>(lines.size())) {
    std::vector<std::string> changed = lines;
    changed[static_cast<std::size_t>(face)] =
        replace_word(changed[static_cast<std::size_t>(face)], 1, "99");
    variants.push_back({"face index 99", joined(changed)});
    changed = lines;
    changed[static_cast<std::size_t>(face)] =
        replace_word(changed[static_cast<std::size_t>(face)], 1, "x");
    variants.push_back({"face index 'x'", joined(changed)});
  }
  return variants;
}

std::string verdict(long points, int signal = 0) {
  if (points == -2) return "crashed (signal " + std::to_string(signal) + ")";
  return points < 0 ? "refused" : "read, " + std::to_string(points) + " points";
}

double median_seconds(int runs, const std::function<void()>& work) {
  std::vector<double> times;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    work();
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// A large OBJ: a grid of `n` × `n` vertices and its triangles.
std::string large_obj(int n) {
  std::string text;
  char line[96];
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", i * 0.001, j * 0.001,
                    0.0001 * ((i * j) % 7));
      text += line;
    }
  }
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j + 1;
      std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", a, a + n, a + 1, a + 1, a + n,
                    a + n + 1);
      text += line;
    }
  }
  return text;
}

}  // namespace

int main() {
  const std::string dir = std::string(SINEW_SOURCE_DIR) + "/tests/data/meshes/";
  const std::vector<std::pair<std::string, Format>> files{
      {"box.obj", Format::Obj},       {"pebble.obj", Format::Obj},    {"box.off", Format::Off},
      {"box_ascii.ply", Format::Ply}, {"box_le.ply", Format::Ply},    {"box_be.ply", Format::Ply},
      {"box_ascii.stl", Format::Stl}, {"box_binary.stl", Format::Stl}};
  int sinew_refused = 0, cgal_refused = 0, cgal_crashed = 0, broken = 0;
  std::printf("mesh readers on tests/data/meshes and broken variants of each\n");
  std::printf("%-16s %-22s %-22s %s\n", "file", "variant", "sinew", "CGAL 5.5");
  for (const auto& [file, format] : files) {
    const std::string bytes = read_file(dir + file);
    int signal = 0;
    const long theirs = cgal_points_isolated(format, bytes, signal);
    std::printf("%-16s %-22s %-22s %s\n", file.c_str(), "as written",
                verdict(sinew_points(format, bytes)).c_str(), verdict(theirs, signal).c_str());
    for (const Variant& variant : broken_variants(format, file, bytes)) {
      const long ours = sinew_points(format, variant.bytes);
      const long broken_theirs = cgal_points_isolated(format, variant.bytes, signal);
      ++broken;
      sinew_refused += ours < 0;
      cgal_refused += broken_theirs == -1;
      cgal_crashed += broken_theirs == -2;
      std::printf("%-16s %-22s %-22s %s\n", "", variant.name.c_str(), verdict(ours).c_str(),
                  verdict(broken_theirs, signal).c_str());
    }
  }
  std::printf("broken variants refused: sinew %d of %d; CGAL %d, and %d crashed\n", sinew_refused,
              broken, cgal_refused, cgal_crashed);

  const std::string big = large_obj(700);
  const double mb = static_cast<double>(big.size()) / 1e6;
  const double ours = median_seconds(5, [&] { sinew_points(Format::Obj, big); });
  const double theirs = median_seconds(5, [&] { cgal_points(Format::Obj, big); });
  std::printf(
      "OBJ of %.1f MB (490,000 vertices), median of 5: sinew %.0f MB/s, CGAL %.0f MB/s (sinew "
      "%.2fx CGAL's speed)\n",
      mb, mb / ours, mb / theirs, theirs / ours);
  sinew::bench::print_ratio("OBJ read speed, hull-gen's reader / CGAL's", theirs / ours, "×",
                            "CGAL 5.5's read_OBJ on the same bytes");
  return 0;
}
