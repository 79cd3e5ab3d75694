/* nutate — built-in presets: the files of examples/, embedded at build time (cmake/embed.cmake),
 * so the examples users read are exactly what `nutate render PRESET` runs. */
#include <pthread.h>
#include <string.h>

#include "embedded.h"
#include "nutate/scenario.h"

static nt_preset presets[64];
static char descriptions[64][NT_TEXT_MAX];
static int preset_total;
static pthread_once_t presets_once = PTHREAD_ONCE_INIT;

/* The description is the [scenario] description key; read it with the real parser so there is
 * one definition of the syntax. Filled once, on first use, by whichever thread comes first; the
 * others wait in pthread_once (tests/test_library_promises.c races eight of them). */
static void fill_presets(void)
{
    for (int i = 0; i < nt_embedded_presets_count && preset_total < 64; i++) {
        const nt_embedded_file *f = &nt_embedded_presets[i];
        static nt_scenario sc; /* large: keep it off the stack */
        nt_scenario_default(&sc);
        descriptions[preset_total][0] = 0;
        if (nt_scenario_parse(&sc, f->name, f->text, NULL) == NT_OK)
            memcpy(descriptions[preset_total], sc.description, sizeof sc.description);
        presets[preset_total] = (nt_preset){ f->stem, descriptions[preset_total], f->text };
        preset_total++;
    }
}

static void load_presets(void)
{
    pthread_once(&presets_once, fill_presets);
}

int nt_preset_count(void)
{
    load_presets();
    return preset_total;
}

const nt_preset *nt_preset_get(int index)
{
    load_presets();
    return index >= 0 && index < preset_total ? &presets[index] : NULL;
}

const nt_preset *nt_preset_find(const char *name)
{
    if (!name)
        return NULL;
    load_presets();
    for (int i = 0; i < preset_total; i++)
        if (strcmp(presets[i].name, name) == 0)
            return &presets[i];
    return NULL;
}
