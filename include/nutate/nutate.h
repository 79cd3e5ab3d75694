/* nutate — the whole public C API in one include.
 *
 *   physics.h    the physics of a satellite (hull, wheels, damper, control, orbit), validated
 *   scenario.h   parse, override, validate scenario files; built-in presets
 *   view.h       how a scenario is shown: the view, themes, cameras, the panel kinds
 *   pane.h       a scenario with its run, and the one clock of panes shown together
 *   sim.h        models, integration with dense output, trajectories
 *   study.h      scenarios side by side (composites expanded), their runs and one frame clock
 *   study_export.h  a study as glTF 2.0 or an HTML page (what `export` writes)
 *   analysis.h   what `info` reports, computed into a struct, and its JSON
 *   json.h       JSON out (always valid UTF-8)
 *   analytic.h   closed forms: axisymmetric and elliptic torque-free motion, gravity gradient
 *   massprops.h  shapes, parallel axis, principal axes, the whole system's mass properties
 *   orbit.h      the LVLH frame and its rate, the initial state, mean motion and period
 *   attitude.h   quaternions, rotation matrices, the 12 Euler sequences
 *   scene.h      what a pane shows at time t: layout, camera, bodies, vectors, traces
 *   mesh.h       the unit meshes the scene's parts scale, as triangles
 *   render.h     the off-screen GL renderer (OSMesa, loaded at run time)
 *   overlay.h    the Cairo text and legend over a rendered pane
 *   frame.h      a whole rendered frame (scene + GL + overlay) for one or more panes
 *   png.h, video.h, video_reader.h   files in and out; atomic_file.h: all-or-nothing outputs
 *   csv.h        the trajectory as CSV (simulate's rows and columns)
 *   framemd5.h   per-frame MD5 files in FFmpeg's framemd5 format
 *   gltf.h       glTF 2.0 documents (.glb, .gltf) and the self-contained HTML viewer
 *   format.h     doubles as the shortest text that reads back exactly (the CSV's numbers)
 *   compare.h    image metrics and diff images
 *   figure.h     what `plot` draws: runs sampled for their fastest motion, panels, the map
 *   plot.h       time-series figures and the stability map
 *   plot_panels.h  the panel kinds of a run (omega, nutation, ...) and their series
 *   plot_video.h the "view + plots" layout and the captions inside the animation
 *   events.h     events found in a run (the Dzhanibekov flip, nutation 45 deg, flat spin)
 * The library never prints and never exits: every call that can fail returns an nt_result and
 * fills an nt_error (result.h). Every declaration is marked NT_API (export.h): what the shared
 * library exports. */
#ifndef NUTATE_NUTATE_H
#define NUTATE_NUTATE_H

#include "nutate/analysis.h"
#include "nutate/analytic.h"
#include "nutate/atomic_file.h"
#include "nutate/attitude.h"
#include "nutate/compare.h"
#include "nutate/csv.h"
#include "nutate/export.h"
#include "nutate/figure.h"
#include "nutate/format.h"
#include "nutate/framemd5.h"
#include "nutate/gltf.h"
#include "nutate/events.h"
#include "nutate/frame.h"
#include "nutate/image.h"
#include "nutate/json.h"
#include "nutate/limits.h"
#include "nutate/massprops.h"
#include "nutate/mesh.h"
#include "nutate/orbit.h"
#include "nutate/pane.h"
#include "nutate/physics.h"
#include "nutate/overlay.h"
#include "nutate/plot.h"
#include "nutate/plot_panels.h"
#include "nutate/plot_video.h"
#include "nutate/png.h"
#include "nutate/render.h"
#include "nutate/result.h"
#include "nutate/scenario.h"
#include "nutate/scene.h"
#include "nutate/sim.h"
#include "nutate/study.h"
#include "nutate/study_export.h"
#include "nutate/sweep.h"
#include "nutate/vecmath.h"
#include "nutate/video.h"
#include "nutate/video_reader.h"
#include "nutate/view.h"

#endif
