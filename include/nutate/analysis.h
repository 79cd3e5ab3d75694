/* nutate — a scenario's analysis: what `nutate info` reports. The whole system's mass
 * properties, the torque-free spin analysis (direct or retrograde, nutation, the precession
 * rates), the elliptic period of a rigid torque-free body, the gravity-gradient stability of the
 * body as flown in LVLH, the imbalance jitter estimate, and (on request) the events of a run.
 * The formulas: src/sim/analytic*.c and docs/physics.md. Owner: the study module.
 *
 *   nt_analysis a; nt_analysis_compute(&sc, true, &a, &err);
 *   nt_json j = nt_json_def_default(stdout);
 *   nt_json_open(&j, NULL, '{'); nt_analysis_write_json(&j, &a); nt_json_close(&j, '}');
 *   nt_analysis_destroy(&a);
 * Threads: any thread, one at a time per nt_analysis; different ones in parallel. */
#ifndef NUTATE_ANALYSIS_H
#define NUTATE_ANALYSIS_H

#include <stdbool.h>
#include <stdio.h>

#include "nutate/analytic.h"
#include "nutate/events.h"
#include "nutate/export.h"
#include "nutate/json.h"
#include "nutate/massprops.h"
#include "nutate/result.h"
#include "nutate/scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct nt_analysis {
    const nt_scenario *sc; /* the scenario analysed (borrowed: it must outlive the analysis) */
    nt_mass_props mp;      /* the whole system, about its CM, body frame */
    nt_mat3 hull_inertia;  /* kg m^2, about the hull CM, body frame */
    nt_vec3 omega;         /* rad/s, inertial rate at t = 0, body frame */
    nt_vec3 h_wheels;      /* N m s, the wheels' momentum relative to the hull, body frame */
    nt_spin_analysis spin;
    bool rigid_torque_free; /* no wheel momentum, damper, control or gravity gradient */
    bool has_elliptic;      /* rigid torque-free: elliptic is set */
    nt_elliptic_motion elliptic;
    bool has_gg;          /* an orbit: body_to_lvlh and gg are set */
    nt_quat body_to_lvlh; /* the attitude as flown at t = 0 */
    nt_gg_analysis gg;
    nt_jitter_estimate jitter;    /* the closed form: .present when a wheel has an imbalance and the
                                * craft is free or held inertially */
    nt_jitter_estimate jitter_lr; /* the linear response: .present when a wheel has an imbalance */
    bool controlled;              /* a controller acts: the torque-free closed forms do not apply */
    nt_event_list events;         /* found in a simulated run when asked for (else empty) */
} nt_analysis;

/* Analyses sc (validated). With an orbit, omega relative to LVLH and the attitude relative to
 * LVLH at t = 0 are the model's initial state (one source for the orbit conventions).
 * with_events simulates the run to find its events (seconds for long runs). dest is replaced;
 * free it with nt_analysis_destroy. */
NT_API nt_result nt_analysis_compute(const nt_scenario *sc, bool with_events, nt_analysis *dest, nt_error *err);
NT_API void nt_analysis_destroy(nt_analysis *a);

/* The state as flown at t = 0: the inertial rate (rad/s, body frame) and, with an orbit, the
 * attitude relative to LVLH (body to LVLH), both from the model's initial state so that the
 * orbit's conventions have one source (src/sim/model.c); without an orbit omega is
 * sc->initial.omega and the attitude the identity (there is no LVLH). */
NT_API nt_result nt_analysis_flown_state(const nt_scenario *sc, nt_vec3 *omega, nt_quat *body_to_lvlh, nt_error *err);

/* Which principal axis the spin is about: "major", "minor", "intermediate" (a rigid body's spin
 * is stable about the major and the minor axis only) or "spherical" (all moments equal, to 1e-9
 * of the largest). */
NT_API const char *nt_analysis_axis_kind(const nt_analysis *a);

/* Writes the analysis as members of the JSON object open in j (docs/interface.md, `info --json`:
 * SI units, radians except the *_deg members, null where a value does not exist). */
NT_API void nt_analysis_write_json(nt_json *j, const nt_analysis *a);

/* Writes the imbalance jitter as `info` prints it (both estimates where both exist, each wheel,
 * the phasor total beside the bound, the step) to out; nothing without an imbalance. */
NT_API void nt_analysis_write_jitter_text(FILE *out, const nt_analysis *a);

/* Frames per second of the video `info --json` describes when none is asked for: render's MP4
 * default. */
#define NT_ANALYSIS_DEFAULT_FPS 30

/* `nutate info`'s report of the analyses of one scenario argument, in order (count > 1: a
 * composite's panes, under its title; title may be NULL) to out: the readable text, or one JSON
 * object (docs/interface.md, `info --json`) ending in a newline. The JSON also carries the video
 * a render at fps frames per second (<= 0: NT_ANALYSIS_DEFAULT_FPS) would make of the panes on
 * their one clock, as `render --plan` gives it: "frames", "fps", "video_duration" (s of video),
 * and for a composite "duration" (s simulated, the longest pane's). NT_ERR_INPUT for a NULL out
 * or an, count < 1, or an analysis not computed. */
NT_API nt_result nt_analysis_write_report(FILE *out, const nt_analysis *an, int count, const char *title, int fps,
                                          bool as_json, nt_error *err);

#ifdef __cplusplus
}
#endif

#endif
