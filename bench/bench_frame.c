/* nutate — render-only speed: ms per frame for the default animation (direct versus
 * retrograde, two panes) at 1280 x 720 with 4x MSAA, overlay included, no encoding.
 *
 *   bench_frame [FRAMES] [WIDTH HEIGHT] [PANES]    (defaults: 150 frames, 1280 720, 2 panes)
 *
 * Prints the median and mean ms/frame over the frames (after 3 warm-up frames), and the
 * time from the start of the program to the first frame read back (the `still` budget). */
#include <stdio.h>
#include <stdlib.h>

#include "nutate/frame.h"
#include "nutate/render.h"
#include "bench_util.h"

static int load(const char *name, double seconds, nt_scenario *sc, nt_model **model, nt_trajectory *traj)
{
    nt_error err = { 0 };
    if (nt_scenario_load(sc, name, &err) != NT_OK || nt_scenario_validate(sc, &err) != NT_OK ||
        nt_model_create(&sc->physics, model, &err) != NT_OK ||
        nt_trajectory_compute(*model, 1.0 / 30.0, (int)(seconds * 30.0) + 1, traj, &err) != NT_OK) {
        fprintf(stderr, "bench_frame: %s: %s\n", name, err.message);
        return 0;
    }
    return 1;
}

int main(int argc, char **argv)
{
    double t_start = nt_bench_now();
    int frames = argc > 1 ? atoi(argv[1]) : 150;
    int width = argc > 3 ? atoi(argv[2]) : 1280, height = argc > 3 ? atoi(argv[3]) : 720;
    int panes_n = argc > 4 ? atoi(argv[4]) : 2;
    if (frames < 1 || panes_n < 1 || panes_n > 2)
        return 2;
    static nt_scenario sc[2];
    nt_model *model[2] = { NULL, NULL };
    nt_trajectory traj[2];
    double seconds = frames / 30.0 + 1.0;
    if (!load("direct", seconds, &sc[0], &model[0], &traj[0]) ||
        !load("retrograde", seconds, &sc[1], &model[1], &traj[1]))
        return 3;
    nt_pane panes[2] = { { &sc[0], model[0], &traj[0] }, { &sc[1], model[1], &traj[1] } };
    nt_frame_def def = { .width = width, .height = height, .msaa_samples = 4 };
    nt_frame_renderer *fr = NULL;
    nt_error err = { 0 };
    if (nt_frame_renderer_create(&def, &fr, &err) != NT_OK) {
        fprintf(stderr, "bench_frame: %s\n", err.message);
        return 3;
    }
    nt_image img = { 0 };
    double t0 = nt_bench_now();
    if (nt_frame_render(fr, panes, panes_n, 0.0, &img, &err) != NT_OK) {
        fprintf(stderr, "bench_frame: %s\n", err.message);
        return 3;
    }
    double first = nt_bench_now();
    for (int i = 1; i < 3; i++)
        nt_frame_render(fr, panes, panes_n, i / 30.0, &img, &err);
    double *ms = malloc((size_t)frames * sizeof *ms);
    double total = 0.0;
    for (int i = 0; i < frames; i++) {
        double a = nt_bench_now();
        if (nt_frame_render(fr, panes, panes_n, (i + 3) / 30.0, &img, &err) != NT_OK) {
            fprintf(stderr, "bench_frame: %s\n", err.message);
            return 3;
        }
        ms[i] = 1e3 * (nt_bench_now() - a);
        total += ms[i];
    }
    qsort(ms, (size_t)frames, sizeof *ms, nt_bench_cmp_double);
    printf("renderer: %s\n", nt_frame_renderer_info(fr));
    printf("frame %dx%d, %d pane(s), %d frames: median %.2f ms, mean %.2f ms (%.1f fps)\n", width, height, panes_n,
           frames, ms[frames / 2], total / frames, 1e3 * frames / total);
    printf("process start to first frame: %.3f s (context + shaders + meshes: %.3f s, first frame %.3f s)\n",
           first - t_start, t0 - t_start, first - t0);
    free(ms);
    nt_image_destroy(&img);
    nt_frame_renderer_destroy(fr);
    for (int i = 0; i < 2; i++) {
        nt_trajectory_destroy(&traj[i]);
        nt_model_destroy(model[i]);
    }
    return 0;
}
