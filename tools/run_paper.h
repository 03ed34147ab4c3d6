/*
 * The report of `aefin run`: its section "Against the reference paper",
 * one row per finding of Shin, Lee, Shin & Bae (J. Aircraft 44(2), 2007)
 * with the paper's statement or number, this run's, and whether it holds
 * ("yes", "partly", "no", or "-" when the run has no data for it). Each
 * row's rule, and where its tolerance comes from, is in run_paper.c and
 * printed under the table. It reads the stages' files only: modes/
 * table2.csv, flutter/ (flutter.csv, vg.csv, flutter_mode.csv,
 * root_sweep.csv), actuator/dynamic_stiffness.csv and lco/lco.csv.
 */
#ifndef AEFIN_TOOLS_RUN_PAPER_H
#define AEFIN_TOOLS_RUN_PAPER_H

#include "run_summary.h"
#include "run_text.h"

/* Appends the section to o for the run described by in (in->dir, its
 * root stiffness). */
void aef_run_paper(aef_out_t *o, const aef_run_summary_in_t *in);

#endif /* AEFIN_TOOLS_RUN_PAPER_H */
