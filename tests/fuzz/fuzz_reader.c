/*
 * libFuzzer harness of aefin's readers (make fuzz): one source, built once
 * per reader with -DAEF_FUZZ_TARGET=N (the list below). Each input is
 * given to the reader as a hostile user would: a blob in memory, or a file
 * (the checked files, the case files) written to a temporary path. A
 * reader must return a status, never crash, leak, read out of bounds or
 * hit undefined behaviour (the harness is built with ASan and UBSan); when
 * it accepts, what it returns is used (freed, checked again), so that a
 * wrong acceptance that left bad state shows up too.
 */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/case_actuator.h"
#include "aefin/case_fin.h"
#include "aefin/case_flutter.h"
#include "aefin/case_rfa.h"
#include "aefin/case_run.h"
#include "aefin/case_struct.h"
#include "aefin/case_wing.h"
#include "aefin/fem.h"
#include "aefin/gaf_file.h"
#include "aefin/modes_file.h"
#include "aefin/rfa_file.h"
#include "aefin/rt/schedule.h"

#ifndef AEF_FUZZ_TARGET
#error "build with -DAEF_FUZZ_TARGET=N"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#if AEF_FUZZ_TARGET >= 2
static char path[64];

/* The input file goes when the fuzzer exits. */
static void remove_input(void)
{
    (void)remove(path);
}

/* The input as a file: its path (static, reused). */
static const char *as_file(const uint8_t *data, size_t size)
{
    FILE *fp;
    if (path[0] == '\0') {
        snprintf(path, sizeof path, "/tmp/aef_fuzz_%ld", (long)getpid());
        if (atexit(remove_input) != 0) {
            abort();
        }
    }
    fp = fopen(path, "wb");
    if (fp == NULL) {
        abort();
    }
    if (size > 0 && fwrite(data, 1, size, fp) != size) {
        abort();
    }
    fclose(fp);
    return path;
}
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[512], why[160];
#if AEF_FUZZ_TARGET == 0 || AEF_FUZZ_TARGET == 1
    /* 0: a model blob; 1: a schedule blob (8-byte aligned copies) */
    uint64_t *buf = malloc(size / 8 * 8 + 8);
    if (buf == NULL) {
        return 0;
    }
    memcpy(buf, data, size);
#if AEF_FUZZ_TARGET == 0
    {
        aef_model_t m;
        if (aef_model_from_blob(buf, size, &m) == AEF_OK && aef_model_check(&m) != AEF_OK) {
            abort(); /* a view that passed must stay valid */
        }
    }
#else
    {
        static aef_schedule_t s;
        static aef_model_mach_t mm;
        if (aef_schedule_from_blob(&s, buf, size) == AEF_OK) {
            const double m0 = s.model[0].mach, m1 = s.model[s.n - 1].mach;
            if (aef_schedule_interp(&s, 0.5 * (m0 + m1), &mm) != AEF_OK) {
                abort();
            }
        }
    }
#endif
    free(buf);
#elif AEF_FUZZ_TARGET == 2
    aef_gaf_file_t g;
    if (aef_gaf_read(as_file(data, size), &g, why, sizeof why) == AEF_OK) {
        aef_gaf_file_free(&g);
    }
#elif AEF_FUZZ_TARGET == 3
    aef_rfa_t r;
    aef_rfa_meta_t m;
    if (aef_rfa_read(as_file(data, size), &r, &m, why, sizeof why) == AEF_OK) {
        aef_rfa_free(&r);
    }
#elif AEF_FUZZ_TARGET == 4
    aef_modes_file_t mf;
    if (aef_modes_read(as_file(data, size), &mf, why, sizeof why) == AEF_OK) {
        aef_modes_file_free(&mf);
    }
#elif AEF_FUZZ_TARGET == 5
    aef_case_fin_t c;
    (void)aef_case_fin_load(as_file(data, size), &c, err, sizeof err);
#elif AEF_FUZZ_TARGET == 6
    aef_case_struct_t c;
    aef_fem_t f;
    if (aef_case_struct_load(as_file(data, size), &c, &f, 1073741824.0, err, sizeof err) == AEF_OK) {
        aef_fem_free(&f);
    }
#elif AEF_FUZZ_TARGET == 7
    aef_case_wing_t w;
    (void)aef_case_wing_load(as_file(data, size), &w, err, sizeof err);
#elif AEF_FUZZ_TARGET == 8
    aef_case_actuator_t a;
    (void)aef_case_actuator_load(as_file(data, size), &a, err, sizeof err);
#elif AEF_FUZZ_TARGET == 9
    aef_case_flutter_t f;
    (void)aef_case_flutter_load(as_file(data, size), &f, err, sizeof err);
#elif AEF_FUZZ_TARGET == 10
    aef_case_rfa_t r;
    (void)aef_case_rfa_load(as_file(data, size), &r, err, sizeof err);
#elif AEF_FUZZ_TARGET == 11
    aef_case_run_t r;
    (void)aef_case_run_load(as_file(data, size), &r, err, sizeof err);
#else
#error "unknown AEF_FUZZ_TARGET"
#endif
    (void)err;
    (void)why;
    return 0;
}
