/* nutate — libFuzzer harness: the scenario parser, --set overrides and the validation pass.
 *
 * The input is a scenario file's text, then, after each NUL byte, one --set assignment (at
 * most 8), as the command would apply them: parse, the overrides in order, validate. A scenario
 * the validation pass accepts must then build a model and start an integrator (the other verbs
 * agree with `info`, docs/scenario.md "Limits"): anything else aborts, and so is a finding. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/scenario.h"
#include "nutate/sim.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > (1u << 16))
        return 0;
    char *buf = malloc(size + 1);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    buf[size] = 0;
    static nt_scenario sc;
    nt_error err = { 0 };
    nt_scenario_default(&sc);
    nt_result r = nt_scenario_parse(&sc, "fuzz.ini", buf, &err);
    size_t at = strlen(buf) + 1;
    for (int k = 0; r == NT_OK && k < 8 && at < size; k++) {
        r = nt_scenario_set(&sc, buf + at, &err);
        at += strlen(buf + at) + 1;
    }
    if (r == NT_OK)
        r = nt_scenario_validate(&sc, &err);
    if (r == NT_OK && sc.pane_count == 0) {
        nt_model *model = NULL;
        r = nt_model_create(&sc.physics, &model, &err);
        if (r != NT_OK) {
            fprintf(stderr, "validated scenario rejected by nt_model_create: %s\n", err.message);
            abort();
        }
        nt_sim *sim = NULL;
        r = nt_sim_create(model, &sim, &err);
        if (r != NT_OK) {
            fprintf(stderr, "validated scenario rejected by nt_sim_create: %s\n", err.message);
            abort();
        }
        nt_sim_destroy(sim);
        nt_model_destroy(model);
    }
    free(buf);
    return 0;
}
