/* nutate tests — loading a preset as a study does (src/study/study.c), for the study tests. */
#ifndef NT_TEST_STUDY_H
#define NT_TEST_STUDY_H

#include "nt_test.h"
#include "nutate/study.h"

/* The preset `name` loaded and validated; one of four static slots in turn (30 KB each). */
static nt_scenario *load(const char *name)
{
    static nt_scenario sc[4];
    static int next;
    nt_scenario *s = &sc[next++ % 4];
    nt_study_def def = nt_study_def_default();
    nt_error err = { 0 };
    ENSURE_OK(nt_study_load_scenario(&def, name, s, &err), &err);
    return s;
}

#endif
