/* nutate — the scenario's own captions ([caption.N]) merged into a run's events
 * (nt_events_add_captions, include/nutate/scenario.h). */
#include "nutate/events.h"
#include "nutate/scenario.h"

_Static_assert(NT_EVENT_TEXT_MAX == NT_TEXT_MAX, "an event holds a caption's whole text");

nt_result nt_events_add_captions(const nt_scenario *sc, nt_event_list *l, nt_error *err)
{
    if (!sc || !l)
        return nt_error_set(err, NT_ERR_INPUT, "captions: %s is NULL", sc ? "the event list" : "the scenario");
    for (int i = 0; i < sc->caption_count && i < NT_MAX_CAPTIONS; i++) {
        if (!sc->captions[i].text[0])
            continue; /* not given (validation refuses gaps in a file) */
        nt_result r = nt_event_list_add(l, sc->captions[i].t, NT_EVENT_CAPTION, sc->captions[i].text, err);
        if (r != NT_OK)
            return r;
        l->events[l->count - 1].duration = sc->captions[i].duration;
        l->events[l->count - 1].position = sc->captions[i].position;
    }
    nt_event_list_sort(l);
    return NT_OK;
}
