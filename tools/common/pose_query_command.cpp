#include "tools/common/pose_query_command.h"

#include "tools/common/options.h"

namespace sinew::pose_query_command {
namespace {

// The two commands' shared options, one meaning each.
const char* const kThreshold =
    "δ, rad: two poses are the same when their RMS differential is at most this (compare: the "
    "verdict; find: the "
    "frames reported)";

// --pose-space and its old spelling --local (--pose-space auto).
void add_pose_options(CLI::App& app, std::optional<PoseSpace>& space) {
  add_old_flag(app, "--local", add_pose_space(app, space), "auto");
}

}  // namespace

void Configure(CLI::App& app, Args& args) {
  app.require_subcommand(1);
  // Every subcommand's options at once: what its manual page lists (help2man reads it).
  app.set_help_all_flag("--help-all", "Print the help of every subcommand and exit");
  CLI::App* compare = app.add_subcommand(
      "compare", "RMS differential between a frame of A and a frame of B, and the verdict");
  compare->add_option("a", args.compare.a, "vector file A (.vec/.trn)")->required();
  compare->add_option("b", args.compare.b, "vector file B")->required();
  compare
      ->add_option("--frame-a", args.compare.frame_a,
                   "frame number in A, from 1 (default: its first)")
      ->check(whole_within(1));
  compare
      ->add_option("--frame-b", args.compare.frame_b,
                   "frame number in B, from 1 (default: its first)")
      ->check(whole_within(1));
  compare->add_option("--threshold", args.compare.threshold, kThreshold)->check(non_negative());
  add_pose_options(*compare, args.compare.space);
  compare->callback([&args] { args.command = "compare"; });

  CLI::App* find = app.add_subcommand("find", "frames of DB within δ of a query pose, best first");
  find->add_option("db", args.find.db, "vector file to search (.vec/.trn)")->required();
  CLI::Option_group* pose = find->add_option_group("query pose", "exactly one of");
  CLI::Option* query =
      pose->add_option("--query", args.find.query, "vector file holding the query pose");
  pose->add_option("--frame", args.find.frame, "query with this frame of DB itself, from 1")
      ->check(whole_within(1));
  pose->require_option(1);
  find->add_option("--query-frame", args.find.query_frame,
                   "frame number of the query in --query, from 1 (default: its first)")
      ->needs(query)
      ->check(whole_within(1));
  find->add_option("--threshold", args.find.threshold, kThreshold)->check(non_negative());
  find->add_option("--top", args.find.top, "report at most this many frames (0: all)")
      ->check(whole_within(0));
  add_pose_options(*find, args.find.space);
  find->add_flag("--csv", args.find.csv, "write CSV (frame,rms_differential)");
  find->callback([&args] { args.command = "find"; });
}

}  // namespace sinew::pose_query_command
