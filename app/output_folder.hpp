#pragma once
// Whole output sets (docs/reliability.md, "Output folders and exit codes"): a command writes
// its outputs into a stage folder beside --out, `<out>.partial-<pid>`, and only a run that
// finished moves them into place, so a failed, interrupted or killed run never leaves a
// mixed set of old and new files:
//   - --out missing: the stage is renamed to it;
//   - --out a run folder of the same command: the two are swapped atomically
//     (renameat2 RENAME_EXCHANGE) and the old set is removed, stale files with it;
//   - --out any other existing folder (holding the run's inputs, the current folder, a
//     folder of other files): the staged entries are moved into it one by one, run.json last.
// SIGINT, SIGTERM and SIGHUP remove the stage (async-signal-safe) and end the process by the
// signal; a SIGKILLed run's stage is removed by the next run with the same --out.
// A command whose --out is a file (ar: ar.mp4) stages in `<dir>/.<name>.partial-<pid>/` and
// its files (the video, <stem>_sheet.png, run.json) are moved into <dir>, run.json last.
#include <filesystem>
#include <functional>
#include <string>

#include "activemap/slam/status.hpp"

namespace activemap::app {

enum class OutputKind {
  folder,  // --out DIR
  file,    // --out FILE (its folder receives the files; an existing folder is the folder)
};

// One staged output of this process.
struct OutputStage {
  std::filesystem::path
      final_path;  // the folder (kind folder) or the file (kind file) the user asked for
  std::filesystem::path final_dir;  // the folder that receives the outputs
  std::filesystem::path
      stage_dir;  // <final_dir>.partial-<pid> or <final_dir>/.<name>.partial-<pid>
  std::filesystem::path staged_out;  // what the command writes to instead of final_path
  OutputKind kind = OutputKind::folder;
  bool swap = false;  // commit swaps the whole folder (else moves the entries)
};

// Checks --out (option names the flag in messages), removes stale stages of dead processes,
// creates the stage. Bad input: an --out that is a file (kind folder), an uncreatable or
// unwritable folder. `inputs` are the paths the command reads: an existing --out that holds
// one of them is never swapped away.
Result<OutputStage> begin_output(const std::filesystem::path& out, OutputKind kind,
                                 const std::string& command,
                                 const std::vector<std::filesystem::path>& inputs,
                                 const std::string& option = "--out");
// Moves the staged outputs into place (signals blocked meanwhile) and forgets the stage.
Status commit_output(const OutputStage& stage);
// Removes the stage and forgets it.
void abandon_output(const OutputStage& stage);

// The command with its outputs staged: *out is pointed at the stage while run() runs and
// restored after. The outputs are committed when run() returns 0, or 1 with a run.json in
// the stage (a finished run whose result is a failure: place, session); otherwise, and when
// run() throws, the stage is removed. A bad --out prints `activemap <command>: ...` and
// returns 2 without running.
int run_with_output(const std::string& command, std::filesystem::path* out, OutputKind kind,
                    const std::function<int()>& run);

// p as the user will find it: a path inside the active stage with the stage replaced by
// the final folder (for the messages and run.json lines that name outputs).
std::filesystem::path shown_path(const std::filesystem::path& p);

// The paths named on the command line (app/run_info.hpp) that exist, but --out's: a
// command's inputs.
std::vector<std::filesystem::path> existing_paths_on_command_line();

}  // namespace activemap::app
