/*
 * A command's output folder made whole or not at all: `aefin CMD ... -o
 * DIR` runs the command into DIR.partial, and only when it succeeds moves
 * what it wrote into DIR (file by file, each rename atomic; other files in
 * DIR are left alone); when it fails, DIR.partial is removed and DIR is as
 * it was. `aefin run` has its own, per stage (run_stage.h).
 */
#ifndef AEFIN_TOOLS_OUT_DIR_H
#define AEFIN_TOOLS_OUT_DIR_H

/*
 * aef_out_dir_run: run(argc, argv) with its output folder (the value of
 * its last -o, else default_dir) replaced by DIR.partial, then the move
 * or the removal above. --help and -h run the command as given. Returns
 * the command's exit status, or 1 when the folder cannot be made or the
 * move fails (with a message naming it).
 */
int aef_out_dir_run(const char *cmd, const char *default_dir, int (*run)(int, char **),
                    int argc, char **argv);

#endif /* AEFIN_TOOLS_OUT_DIR_H */
