/* nutate — the validation passes' shared parts (private to the scenario module): the physical
 * ranges and the one rule for naming the key at fault. */
#ifndef NT_SCENARIO_VALIDATE_H
#define NT_SCENARIO_VALIDATE_H

#include <math.h>
#include <stdbool.h>

#include "nutate/scenario.h"

/* The physical ranges (NT_MAX_MASS, ...) are the physics' (nutate/physics.h). */
static inline bool positive(double v)
{
    return isfinite(v) && v > 0.0;
}
static inline bool nonnegative(double v)
{
    return isfinite(v) && v >= 0.0;
}

/* NT_ERR_INPUT with "file:line: key: why" where rec says the key was set in a file,
 * "--set: key: why" for an override, "file: key: why" for a key left at its default, and
 * "key: why" without a record (a scenario built in C). */
nt_result nt_validate_fail(const nt_scenario_record *rec, nt_error *err, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* The index of key in rec's list (in the order the keys were first set), -1 when not set or
 * without a record. */
int nt_record_key_index(const nt_scenario_record *rec, const char *key);

/* Whether any of the first n flags is set (sections seen: wheels, captions). */
static inline bool nt_record_any(const bool *seen, int n)
{
    for (int i = 0; i < n; i++)
        if (seen[i])
            return true;
    return false;
}

/* The camera keyframes and the annotations (validate_moves.c). */
nt_result nt_validate_moves(const nt_scenario *sc, nt_error *err);

#endif
