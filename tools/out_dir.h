/*
 * A command's output folder: `aefin CMD ... -o DIR` runs the command into
 * DIR.partial, and only when it succeeds moves what it wrote into DIR
 * (file by file, each rename atomic, so no file is ever half written;
 * other files in DIR are left alone); when the command fails, DIR.partial
 * is removed and DIR is as it was. A move that fails part way (or a kill
 * during it, a short window after the whole analysis) leaves the files
 * moved so far new and the rest old, and says so. `aefin run` swaps each
 * stage's folder whole instead (run_stage.h).
 */
#ifndef AEFIN_TOOLS_OUT_DIR_H
#define AEFIN_TOOLS_OUT_DIR_H

/*
 * aef_out_dir_run: run(argc, argv) with its output folder (the value of
 * its last -o, else default_dir) replaced by DIR.partial, then the move
 * or the removal above. --help, -h and a last -o without its folder run
 * the command as given (it prints its usage or the missing value). Returns
 * the command's exit status, or 1 when the folder cannot be made or the
 * move fails (with a message naming it).
 */
int aef_out_dir_run(const char *cmd, const char *default_dir, int (*run)(int, char **),
                    int argc, char **argv);

#endif /* AEFIN_TOOLS_OUT_DIR_H */
