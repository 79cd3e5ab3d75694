/* nutate — events found in a simulated run, for captions timed by the physics and for
 * `info --json`: the Dzhanibekov flip, the nutation passing 45 degrees, the flat spin. Each is
 * found from the trajectory's samples by bracketing a sign change and bisecting on the cubic
 * through the four samples around it (error O(dt^4)), so events fall between samples.
 *
 * Kinds (docs/scenario.md lists them with their rules):
 *   flip       the spin axis crosses the separatrix: h's component along the intermediate
 *              principal axis (body frame) changes sign, having been at least 0.8 |h| on
 *              one side and reaching 0.8 |h| on the other (bodies with three distinct
 *              moments only; the hysteresis keeps the wobble of a stable spin out)
 *   nutation_45  the nutation rises through 45 deg (re-armed below 40 deg); not for a spin about
 *              the intermediate axis, whose nutation swings 0..180 deg in every flip
 *   flat_spin  the nutation reaches 85 deg and stays within 5 deg of 90 deg to the end of the
 *              run, the end at least 5 % of the run later
 *   wheel_full_speed  a wheel's |speed| rises through its rated top speed ([wheel.N]
 *              max_speed_rpm), once per wheel (re-armed below 95 % of it)
 *   caption    the scenario's own [caption.N] (nt_events_add_captions, scenario.h)
 * Owner: the sim module. Threads: any thread, one at a time per nt_event_list. */
#ifndef NUTATE_EVENTS_H
#define NUTATE_EVENTS_H

#include "nutate/export.h"
#include "nutate/result.h"
#include "nutate/physics.h"
#include "nutate/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum nt_event_kind {
    NT_EVENT_FLIP,
    NT_EVENT_NUTATION_45,
    NT_EVENT_FLAT_SPIN,
    NT_EVENT_CAPTION,
    NT_EVENT_WHEEL_FULL_SPEED
} nt_event_kind;

NT_API const char *
nt_event_kind_name(nt_event_kind k); /* "flip", "nutation_45", "flat_spin", "caption", "wheel_full_speed" */

#define NT_EVENT_TEXT_MAX 256 /* bytes of an event's text, its terminator included (a caption's) */

typedef struct nt_event {
    double t; /* s of simulated time */
    nt_event_kind kind;
    char text[NT_EVENT_TEXT_MAX]; /* UTF-8, what a caption says */
    double duration;              /* s of simulated time a [caption.N] holds; 0: the default hold */
    int position;                 /* where its caption sits: nt_caption_position (bottom for events) */
} nt_event;

typedef struct nt_event_list {
    int count;
    nt_event *events; /* malloc'd, in time order */
} nt_event_list;

/* The physics events of a run of `model` sampled in `traj`, in time order. dest is replaced.
 * NT_ERR_NOMEM. */
NT_API nt_result nt_events_find(const nt_model *model, const nt_trajectory *traj, nt_event_list *dest, nt_error *err);
/* Appends one event (text cut to NT_EVENT_TEXT_MAX bytes); the list is out of time order until
 * nt_event_list_sort. NT_ERR_NOMEM. */
NT_API nt_result nt_event_list_add(nt_event_list *list, double t, nt_event_kind kind, const char *text, nt_error *err);
/* Sorts the list in time order (at one time, by kind: a caption after the physics' events). */
NT_API void nt_event_list_sort(nt_event_list *list);
/* Simulates p itself (24 samples a period of the initial rate, 2001..200001 samples) and
 * finds its events: for `info`. */
NT_API nt_result nt_events_compute(const nt_physics_def *p, nt_event_list *dest, nt_error *err);
NT_API void nt_event_list_destroy(nt_event_list *list);

#ifdef __cplusplus
}
#endif
#endif
