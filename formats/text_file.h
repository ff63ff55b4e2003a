#pragma once
// Reading whole input files and writing outputs so that a failed run leaves nothing behind.

#include <cstdint>
#include <string>
#include <vector>

namespace sinew {

// The most bytes one input may hold (every tool's --max-input-size): 2 GiB by default, so that
// a runaway input (`hull-gen - < /dev/zero`) is refused before it takes the machine's memory.
constexpr std::uint64_t kDefaultInputSizeLimit = std::uint64_t{2} << 30;
void set_input_size_limit(std::uint64_t bytes);

// The contents of the file at `path`; "-" reads standard input. An unreadable file, or one of
// more bytes than set_input_size_limit() allows, is a sinew::Error naming it.
std::string read_text_file(const std::string& path);

// Writes `contents` to `path` through a temporary file in the same folder ("NAME.tmpPID"),
// synced to the disk and renamed over `path` only once everything is written, the folder then
// synced: a reader never sees a half-written file, and a failure (or a power loss) leaves
// none. A file replaced keeps its mode; a symbolic link is followed, its target rewritten and
// the link kept. Temporaries that a killed run left beside `path` are removed (those of live
// processes are left alone). "-" writes to standard output.
void write_file_atomically(const std::string& path, const std::string& contents);

// Whether two paths name one file: the same file where both exist (one inode, whatever the
// spelling, links included), the same path once made absolute and its links and ".." resolved
// where neither does. "-" (standard input or output) is no file.
bool same_file(const std::string& a, const std::string& b);

// One output of a run: where it goes ("-": standard output) and what it holds.
struct OutputFile {
  std::string path;
  std::string contents;
};

// Every file of `files` as write_file_atomically writes one, all or none: each is written to
// its temporary first, and only once all are written are they renamed into place (those to
// standard output last). A failure before the renames leaves no file of the run behind.
void write_files_atomically(const std::vector<OutputFile>& files);

// The checkpoints a run writes as it goes (train-controller's --log and --population-file),
// taken note of before it starts: those that did not exist yet are removed when the guard goes
// out of scope before keep() (the run failed: its outputs are all or none), those that did are
// left as the run last wrote them (a checkpoint to resume from).
class CreatedCheckpoints {
 public:
  explicit CreatedCheckpoints(const std::vector<std::string>& paths);
  ~CreatedCheckpoints();
  CreatedCheckpoints(const CreatedCheckpoints&) = delete;
  CreatedCheckpoints& operator=(const CreatedCheckpoints&) = delete;
  void keep() { created_.clear(); }

 private:
  std::vector<std::string> created_;  // the paths that did not exist before the run
};

}  // namespace sinew
