/*
 * A deliberately bad "runtime" object for test_symbols: it calls what
 * the runtime must never call, so the checker is seen to catch it.
 * Never linked into anything.
 */
#include <stdio.h>
#include <stdlib.h>

void aef_bad_example(int n);

void aef_bad_example(int n)
{
    char *p = malloc((size_t)n);
    if (p == NULL) {
        abort();
    }
    printf("%p\n", (void *)p);
    free(p);
    exit(n);
}
