/* nutate — the defaults of a scenario: what the parser starts from, and what a C user starts
 * from with designated initialisers (include/nutate/scenario.h; the physics' parts:
 * src/sim/physics.c, the view's: view.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "nutate/scenario.h"

nt_camera_key_def nt_camera_key_def_default(void)
{
    return (nt_camera_key_def){ .t = 0.0, .azimuth = NAN, .elevation = NAN, .distance = NAN, .target = -1 };
}

nt_annotation_def nt_annotation_def_default(void)
{
    return (nt_annotation_def){ .t = 0.0, .duration = 0.0, .text = "", .at = "h" };
}

nt_caption_def nt_caption_def_default(void)
{
    return (nt_caption_def){ .t = 0.0, .duration = 0.0, .position = NT_CAPTION_BOTTOM, .text = "" };
}

void nt_scenario_default(nt_scenario *sc)
{
    memset(sc, 0, sizeof *sc);
    snprintf(sc->name, sizeof sc->name, "scenario");
    snprintf(sc->record.file, sizeof sc->record.file, "(defaults)");
    sc->physics = nt_physics_def_default();
    sc->view = nt_view_def_default();
}
