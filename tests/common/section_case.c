/* The typical-section test case (see section_case.h). */
#include "section_case.h"

#include "aef_test.h"

void aef_test_section(aef_section_t *sec, double freeplay)
{
    aef_section_params_t p;
    aef_section_params_default(&p);
    p.freeplay = freeplay;
    assert_int_equal(aef_section_build(&p, sec), AEF_OK);
}
