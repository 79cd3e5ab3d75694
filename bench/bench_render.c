/* nutate — the rendering benchmark of docs/design.md, on the default scene (direct-vs-retrograde)
 * at 1280x720, 30 fps, 4x MSAA:
 *   - render-only ms/frame (scene + GL + overlay + readback),
 *   - encode-only ms/frame (the same frames, pre-rendered, through the H.264 writer),
 *   - end-to-end frames/s of `nutate render` as a process, and its ratio to render + encode,
 *   - `nutate still` latency from process start,
 *   - optionally Matplotlib + FFMpegWriter making the same animation (bench/matplotlib_precession.py),
 *     two panes and one, and Matplotlib's still of the same frame (its --still),
 *   - optionally VTK making `nutate render retrograde`'s content (bench/vtk_precession.py, under an
 *     Xvfb this program starts once, before the runs, and stops after them), and VTK's still
 *     against `nutate still retrograde -t 1`,
 *   - the CPU time (user + system, all threads) of each, which a shared machine disturbs less.
 * Each figure is the median of several runs; ratios come from one run's numbers. The GL backend
 * is NUTATE_GL's (auto, osmesa, egl; docs/rendering.md), for the frames rendered here and for
 * the `nutate` processes, which inherit it; the report names the one used and its renderer.
 *
 *   bench_render [--frames N] [--runs N] [--no-matplotlib] [--no-vtk]
 */
#include <limits.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "nutate/frame.h"
#include "nutate/render.h"
#include "nutate/scenario.h"
#include "nutate/sim.h"
#include "nutate/video.h"
#include "bench_util.h"

extern char **environ;

/* CPU seconds of the whole process, llvmpipe's rasteriser threads included: the work a frame
 * costs, less disturbed than wall time by other load on a shared machine. */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU seconds (user + system) of the waited-for children so far. */
static double children_cpu(void)
{
    struct rusage ru;
    getrusage(RUSAGE_CHILDREN, &ru);
    return (double)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-6 * (double)(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

/* CPU seconds (user + system, all its threads) of the last process run_process ran. */
static double last_process_cpu;

/* Runs argv as a process with stdout/stderr to /dev/null; returns wall seconds or -1. */
static double run_process(char *const argv[])
{
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", 1 /* O_WRONLY */, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", 1, 0);
    double cpu0 = children_cpu();
    double t0 = nt_bench_now();
    pid_t pid;
    if (posix_spawn(&pid, argv[0], &fa, NULL, argv, environ) != 0) {
        posix_spawn_file_actions_destroy(&fa);
        return -1.0;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    double t = nt_bench_now() - t0;
    last_process_cpu = children_cpu() - cpu0; /* the waited-for child's, one child at a time */
    posix_spawn_file_actions_destroy(&fa);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? t : -1.0;
}

static void sibling_path(const char *name, char *dest, size_t size)
{
    char self[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    self[n > 0 ? n : 0] = 0;
    char *slash = strrchr(self, '/');
    if (slash)
        *slash = 0;
    size_t ls = strlen(self), ln = strlen(name);
    if (ls + ln + 2 > size) {
        dest[0] = 0;
        return;
    }
    memcpy(dest, self, ls);
    dest[ls] = '/';
    memcpy(dest + ls + 1, name, ln + 1);
}

typedef struct panes_set {
    nt_scenario sc[2];
    nt_model *model[2];
    nt_trajectory traj[2];
    nt_pane pane[2];
} panes_set;

static int load_default(panes_set *p, int frames, int fps)
{
    const char *names[2] = { "direct", "retrograde" };
    nt_error err = { 0 };
    for (int i = 0; i < 2; i++) {
        if (nt_scenario_load(&p->sc[i], names[i], &err) != NT_OK || nt_scenario_validate(&p->sc[i], &err) != NT_OK ||
            nt_model_create(&p->sc[i].physics, &p->model[i], &err) != NT_OK ||
            nt_trajectory_compute(p->model[i], 1.0 / (2.0 * fps), 2 * frames + 4, &p->traj[i], &err) != NT_OK) {
            fprintf(stderr, "bench_render: %s\n", err.message);
            return 1;
        }
        p->pane[i] = (nt_pane){ &p->sc[i], p->model[i], &p->traj[i] };
    }
    return 0;
}

/* An Xvfb for VTK (Debian's draws through X11), started once so that its start is no part of
 * VTK's figures; DISPLAY is set for the children. Returns its pid, or -1 (no Xvfb: no VTK). */
static pid_t start_xvfb(void)
{
    char display[16], sock[64];
    for (int n = 90 + (int)(getpid() % 100); n < 400; n += 7) {
        snprintf(display, sizeof display, ":%d", n);
        snprintf(sock, sizeof sock, "/tmp/.X11-unix/X%d", n);
        if (access(sock, F_OK) == 0)
            continue;
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", 1, 0);
        posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", 1, 0);
        char *xargv[] = { "/usr/bin/Xvfb", display, "-screen", "0", "1280x720x24", "-nolisten", "tcp", NULL };
        pid_t pid;
        int rc = posix_spawn(&pid, xargv[0], &fa, NULL, xargv, environ);
        posix_spawn_file_actions_destroy(&fa);
        if (rc != 0)
            return -1;
        for (int i = 0; i < 100 && access(sock, F_OK) != 0; i++) { /* up to 10 s */
            struct timespec ts = { 0, 100000000L };
            nanosleep(&ts, NULL);
        }
        if (access(sock, F_OK) != 0) {
            kill(pid, SIGTERM);
            waitpid(pid, NULL, 0);
            return -1;
        }
        setenv("DISPLAY", display, 1);
        return pid;
    }
    return -1;
}

int main(int argc, char **argv)
{
    int frames = 150, runs = 5, fps = 30, width = 1280, height = 720;
    int matplotlib = 1, use_vtk = 1;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            runs = atoi(argv[++i]);
        else if (strcmp(argv[i], "--no-matplotlib") == 0)
            matplotlib = 0;
        else if (strcmp(argv[i], "--no-vtk") == 0)
            use_vtk = 0;
        else {
            fprintf(stderr, "usage: bench_render [--frames N] [--runs N] [--no-matplotlib] [--no-vtk]\n");
            return 2;
        }
    }
    if (frames < 1 || runs < 1 || runs > 50)
        return 2;
    static panes_set p;
    if (load_default(&p, frames, fps))
        return 1;
    printf("nutate bench_render: default scene (direct-vs-retrograde), %dx%d, %d fps, 4x MSAA, %d frames, %d runs\n",
           width, height, fps, frames, runs);

    nt_error err = { 0 };
    nt_frame_renderer *fr = NULL;
    nt_frame_def fdef = { .width = width, .height = height, .msaa_samples = 4 };
    if (nt_gl_backend_from_env(&fdef.gl_backend, &err) != NT_OK ||
        nt_frame_renderer_create(&fdef, &fr, &err) != NT_OK) {
        fprintf(stderr, "bench_render: %s\n", err.message);
        return 1;
    }
    printf("GL backend: %s (NUTATE_GL=%s): %s\n", nt_gl_backend_name(nt_frame_renderer_backend(fr)),
           nt_gl_backend_name(fdef.gl_backend), nt_frame_renderer_info(fr));
    { /* the device: a renderer of the same backend says which (EGL chooses one per process) */
        nt_renderer_def rdef = nt_renderer_def_default();
        rdef.width = rdef.height = 16;
        rdef.msaa_samples = 1;
        rdef.backend = nt_frame_renderer_backend(fr);
        nt_renderer *probe = NULL;
        if (nt_renderer_create(&rdef, &probe, NULL) == NT_OK)
            printf("GL device: %s (NUTATE_GL_DEVICE=%s)\n", nt_renderer_gl_device(probe),
                   getenv("NUTATE_GL_DEVICE") ? getenv("NUTATE_GL_DEVICE") : "auto");
        nt_renderer_destroy(probe);
    }
    nt_image *imgs = calloc((size_t)frames, sizeof *imgs);
    double encode_cpu_ms[50], e2e_cpu[50], still_cpu[50], one_cpu[50], mpl_cpu[50], mpl1_cpu[50], mpl_still_cpu[50];
    double render_ms[50], render_cpu_ms[50], encode_ms[50], e2e_s[50], still_s[50], mpl_s[50], plain_ms[50], one_s[50],
        mpl1_s[50], mpl_still_s[50];
    for (int r = 0; r < runs; r++) {
        double c0 = cpu_now();
        double t0 = nt_bench_now();
        for (int k = 0; k < frames; k++) {
            if (nt_frame_render(fr, p.pane, 2, (double)k / fps, &imgs[k], &err) != NT_OK) {
                fprintf(stderr, "bench_render: %s\n", err.message);
                return 1;
            }
        }
        render_ms[r] = 1e3 * (nt_bench_now() - t0) / frames;
        render_cpu_ms[r] = 1e3 * (cpu_now() - c0) / frames;
    }
    /* The same panes without the cones and the parameter box (copies of the scenarios: the
     * frame renderer keys its layout cache on the scenario's address). */
    static nt_scenario plain_sc[2];
    nt_pane plain[2];
    for (int i = 0; i < 2; i++) {
        plain_sc[i] = p.sc[i];
        plain_sc[i].view.show_cones = plain_sc[i].view.show_params = false;
        plain[i] = (nt_pane){ &plain_sc[i], p.model[i], &p.traj[i] };
    }
    for (int r = 0; r < runs; r++) {
        double t0 = nt_bench_now();
        for (int k = 0; k < frames; k++) {
            if (nt_frame_render(fr, plain, 2, (double)k / fps, &imgs[k], &err) != NT_OK) {
                fprintf(stderr, "bench_render: %s\n", err.message);
                return 1;
            }
        }
        plain_ms[r] = 1e3 * (nt_bench_now() - t0) / frames;
    }
    /* The encode below takes the frames with the cones, as `nutate render` makes them. */
    for (int k = 0; k < frames; k++)
        if (nt_frame_render(fr, p.pane, 2, (double)k / fps, &imgs[k], &err) != NT_OK)
            return 1;
    char tmpdir[] = "/tmp/nutate-bench-XXXXXX";
    if (!mkdtemp(tmpdir))
        return 1;
    char out[PATH_MAX];
    snprintf(out, sizeof out, "%s/encode.mp4", tmpdir);
    for (int r = 0; r < runs; r++) {
        nt_video_def vdef = nt_video_def_default();
        vdef.path = out;
        vdef.width = width;
        vdef.height = height;
        vdef.fps = fps;
        nt_video_writer *vw = NULL;
        double c0 = cpu_now();
        double t0 = nt_bench_now();
        if (nt_video_writer_create(&vdef, &vw, &err) != NT_OK) {
            fprintf(stderr, "bench_render: %s\n", err.message);
            return 1;
        }
        for (int k = 0; k < frames; k++)
            nt_video_writer_add(vw, &imgs[k], &err);
        if (nt_video_writer_finish(vw, &err) != NT_OK) {
            fprintf(stderr, "bench_render: %s\n", err.message);
            return 1;
        }
        nt_video_writer_destroy(vw);
        encode_ms[r] = 1e3 * (nt_bench_now() - t0) / frames;
        encode_cpu_ms[r] = 1e3 * (cpu_now() - c0) / frames;
    }
    for (int k = 0; k < frames; k++)
        nt_image_destroy(&imgs[k]);
    free(imgs);
    nt_frame_renderer_destroy(fr);

    char nutate[PATH_MAX], dur[32], e2e_out[PATH_MAX], still_out[PATH_MAX];
    sibling_path("nutate", nutate, sizeof nutate);
    snprintf(dur, sizeof dur, "%.6f", (double)frames / fps);
    snprintf(e2e_out, sizeof e2e_out, "%s/e2e.mp4", tmpdir);
    snprintf(still_out, sizeof still_out, "%s/still.png", tmpdir);
    char *e2e_argv[] = { nutate, "render", "direct-vs-retrograde", "--duration", dur, "--quiet", "-o", e2e_out, NULL };
    char *still_argv[] = { nutate, "still", "-t", "1", "-o", still_out, "--quiet", NULL };
    char *one_argv[] = { nutate, "render", "retrograde", "--duration", dur, "--quiet", "-o", e2e_out, NULL };
    /* Matplotlib's runs interleaved with nutate's, so that both see the same load on a shared
     * machine (it runs at most 3 times: it is slow). */
    char script[PATH_MAX], mpl_out[PATH_MAX], nframes[32], mpl_png[PATH_MAX];
    snprintf(script, sizeof script, "%s/bench/matplotlib_precession.py", NUTATE_SOURCE_DIR);
    snprintf(mpl_out, sizeof mpl_out, "%s/mpl.mp4", tmpdir);
    snprintf(mpl_png, sizeof mpl_png, "%s/mpl.png", tmpdir);
    snprintf(nframes, sizeof nframes, "%d", frames);
    char *mpl_argv[] = { "/usr/bin/python3", script, "--frames", nframes, "-o", mpl_out, NULL };
    char *mpl1_argv[] = { "/usr/bin/python3", script, "--single", "--frames", nframes, "-o", mpl_out, NULL };
    char *mpls_argv[] = { "/usr/bin/python3", script, "--still", "1", "-o", mpl_png, NULL };
    int mruns = matplotlib ? (runs < 3 ? runs : 3) : 0;
    /* VTK, like Matplotlib, interleaved and at most 3 times; nutate's one-pane still beside it. */
    char vscript[PATH_MAX], vtk_out[PATH_MAX], vtk_png[PATH_MAX], still1_out[PATH_MAX];
    snprintf(vscript, sizeof vscript, "%s/bench/vtk_precession.py", NUTATE_SOURCE_DIR);
    snprintf(vtk_out, sizeof vtk_out, "%s/vtk.mp4", tmpdir);
    snprintf(vtk_png, sizeof vtk_png, "%s/vtk.png", tmpdir);
    snprintf(still1_out, sizeof still1_out, "%s/still1.png", tmpdir);
    char *vtk_argv[] = { "/usr/bin/python3", vscript, "--frames", nframes, "-o", vtk_out, NULL };
    char *vtks_argv[] = { "/usr/bin/python3", vscript, "--still", "1", "-o", vtk_png, NULL };
    char *still1_argv[] = { nutate, "still", "retrograde", "-t", "1", "-o", still1_out, "--quiet", NULL };
    double vtk_s[50], vtk_cpu[50], vtk_still_s[50], vtk_still_cpu[50], still1_s[50], still1_cpu[50];
    pid_t xvfb = use_vtk && access(vscript, R_OK) == 0 ? start_xvfb() : -1;
    int vruns = xvfb > 0 ? (runs < 3 ? runs : 3) : 0;
    for (int r = 0; r < runs; r++) {
        e2e_s[r] = run_process(e2e_argv);
        e2e_cpu[r] = last_process_cpu;
        still_s[r] = run_process(still_argv);
        still_cpu[r] = last_process_cpu;
        one_s[r] = run_process(one_argv);
        one_cpu[r] = last_process_cpu;
        if (e2e_s[r] < 0 || still_s[r] < 0 || one_s[r] < 0) {
            fprintf(stderr, "bench_render: running %s failed\n", nutate);
            return 1;
        }
        still1_s[r] = run_process(still1_argv);
        still1_cpu[r] = last_process_cpu;
        if (r < vruns) {
            vtk_s[r] = run_process(vtk_argv);
            vtk_cpu[r] = last_process_cpu;
            vtk_still_s[r] = run_process(vtks_argv);
            vtk_still_cpu[r] = last_process_cpu;
            if (vtk_s[r] < 0 || vtk_still_s[r] < 0)
                vruns = 0; /* python3-vtk9 missing, or the script failed: no VTK figures */
        }
        if (r < mruns) {
            mpl_s[r] = run_process(mpl_argv);
            mpl_cpu[r] = last_process_cpu;
            mpl1_s[r] = run_process(mpl1_argv);
            mpl1_cpu[r] = last_process_cpu;
            mpl_still_s[r] = run_process(mpls_argv);
            mpl_still_cpu[r] = last_process_cpu;
        }
    }
    if (xvfb > 0) {
        kill(xvfb, SIGTERM);
        waitpid(xvfb, NULL, 0);
    }
    /* One run's Matplotlib ratios: run 0's figures, before the medians sort them. */
    double mpl_ratio0 = mruns > 0 ? mpl_s[0] / e2e_s[0] : -1.0, mpl1_ratio0 = mruns > 0 ? mpl1_s[0] / one_s[0] : -1.0;
    double still_ratio0 = mruns > 0 ? mpl_still_s[0] / still_s[0] : -1.0;
    double mpl = -1.0, mpl1 = -1.0, mpl_still = -1.0;
    if (mruns > 0 && mpl_s[0] > 0 && mpl1_s[0] > 0 && mpl_still_s[0] > 0) {
        mpl = nt_bench_median(mpl_s, mruns);
        mpl1 = nt_bench_median(mpl1_s, mruns);
        mpl_still = nt_bench_median(mpl_still_s, mruns);
    }
    /* One run's ratio: run 0's figures (before sorting for the medians). */
    double ratio0 = e2e_s[0] / ((render_ms[0] + encode_ms[0]) * frames / 1e3);
    double cpu_ratio0 = e2e_cpu[0] / ((render_cpu_ms[0] + encode_cpu_ms[0]) * frames / 1e3);
    double mr = nt_bench_median(render_ms, runs), me = nt_bench_median(encode_ms, runs),
           mt = nt_bench_median(e2e_s, runs);
    double ms = nt_bench_median(still_s, runs), m1 = nt_bench_median(one_s, runs);
    printf("\n%-44s %12s\n", "figure", "median");
    printf("%-44s %9.2f ms\n", "render only, per frame", mr);
    printf("%-44s %9.2f ms\n", "render only, CPU (all threads) per frame", nt_bench_median(render_cpu_ms, runs));
    double mp = nt_bench_median(plain_ms, runs);
    printf("%-44s %9.2f ms   (cones + box: %+.1f %%)\n", "render only, cones and box off, per frame", mp,
           100.0 * (mr / mp - 1.0));
    printf("%-44s %9.2f ms\n", "encode only (H.264 veryfast crf 18), per frame", me);
    printf("%-44s %9.2f fps\n", "end to end `nutate render` (process)", frames / mt);
    printf("%-44s %9.3f s\n", "end to end wall time", mt);
    printf("%-44s %9.3f s\n", "`nutate still` from process start", ms);
    printf("%-44s %9.3f s\n", "end to end, one pane (`render retrograde`)", m1);
    printf("\nratios\n");
    printf("  end-to-end / (render-only + encode-only), run 1: %.3f   median runs: %.3f   (target <= 1.25)\n", ratio0,
           mt / ((mr + me) * frames / 1e3));
    if (mpl > 0)
        printf("  Matplotlib+FFMpegWriter / nutate (median): %.2fx   (%.2f s vs %.2f s; target >= 4x)\n", mpl / mt, mpl,
               mt);
    if (mpl1 > 0)
        printf("  one pane, Matplotlib / nutate (median): %.2fx   (%.2f s vs %.2f s; target >= 4x)\n", mpl1 / m1, mpl1,
               m1);
    if (mpl_still > 0)
        printf("  still from process start, Matplotlib / nutate (median): %.2fx   (%.3f s vs %.3f s; target >= 3x)\n",
               mpl_still / ms, mpl_still, ms);
    if (mpl > 0)
        printf("  Matplotlib / nutate, run 1: two panes %.2fx, one pane %.2fx, still %.2fx\n", mpl_ratio0, mpl1_ratio0,
               still_ratio0);
    /* CPU seconds (user + system, every thread): what a loaded machine's wall times hide. */
    double mrc = nt_bench_median(render_cpu_ms, runs), mec = nt_bench_median(encode_cpu_ms, runs);
    double mtc = nt_bench_median(e2e_cpu, runs);
    printf("\nCPU (user + system, all threads; medians)\n");
    printf("  render only %.2f ms/frame, encode only %.2f ms/frame; end to end %.3f s, one pane %.3f s, still %.3f s\n",
           mrc, mec, mtc, nt_bench_median(one_cpu, runs), nt_bench_median(still_cpu, runs));
    printf("  end-to-end / (render-only + encode-only) CPU, run 1: %.3f   median runs: %.3f\n", cpu_ratio0,
           mtc / ((mrc + mec) * frames / 1e3));
    if (mpl > 0) {
        printf("  Matplotlib / nutate CPU: two panes %.2fx, one pane %.2fx, still %.2fx (%.2f, %.2f, %.3f s)\n",
               nt_bench_median(mpl_cpu, mruns) / mtc, nt_bench_median(mpl1_cpu, mruns) / nt_bench_median(one_cpu, runs),
               nt_bench_median(mpl_still_cpu, mruns) / nt_bench_median(still_cpu, runs),
               nt_bench_median(mpl_cpu, mruns), nt_bench_median(mpl1_cpu, mruns),
               nt_bench_median(mpl_still_cpu, mruns));
    }
    if (matplotlib && mpl <= 0)
        printf("  Matplotlib comparison skipped (python3-matplotlib or the script not available)\n");
    if (vruns > 0) {
        double m1c = nt_bench_median(one_cpu, runs), s1 = nt_bench_median(still1_s, runs);
        double s1c = nt_bench_median(still1_cpu, runs);
        double v = nt_bench_median(vtk_s, vruns), vc = nt_bench_median(vtk_cpu, vruns);
        double vs = nt_bench_median(vtk_still_s, vruns), vsc = nt_bench_median(vtk_still_cpu, vruns);
        printf("\nVTK 9 (bench/vtk_precession.py, Xvfb, the same content as `render retrograde`; medians of %d)\n",
               vruns);
        printf(
            "  one pane, VTK / nutate: wall %.2fx (%.2f s vs %.2f s), CPU %.2fx (%.2f s vs %.2f s); target >= 5x, >= 4x\n",
            v / m1, v, m1, vc / m1c, vc, m1c);
        printf("  still from process start (retrograde, t = 1 s), VTK / nutate: wall %.2fx (%.3f s vs %.3f s), "
               "CPU %.2fx (%.3f s vs %.3f s); target >= 5x\n",
               vs / s1, vs, s1, vsc / s1c, vsc, s1c);
    } else if (use_vtk) {
        printf("  VTK comparison skipped (Xvfb, python3-vtk9 or the script not available)\n");
    }
    char cmd[PATH_MAX + 16];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    if (system(cmd) != 0)
        fprintf(stderr, "bench_render: could not remove %s\n", tmpdir);
    for (int i = 0; i < 2; i++) {
        nt_trajectory_destroy(&p.traj[i]);
        nt_model_destroy(p.model[i]);
    }
    return 0;
}
