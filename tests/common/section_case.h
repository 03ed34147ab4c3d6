/* The Lee, Price & Wong typical section used across the tests: build it
 * (default parameters, pitch half-gap `freeplay` rad, < 0 for none) into
 * *sec, failing the current test if the build fails. */
#ifndef AEF_SECTION_CASE_H
#define AEF_SECTION_CASE_H

#include "aefin/aero/typical_section.h"

void aef_test_section(aef_section_t *sec, double freeplay);

#endif /* AEF_SECTION_CASE_H */
