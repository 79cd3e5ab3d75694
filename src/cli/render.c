/* nutate render — the animation: every pane side by side on one clock, encoded to MP4 (H.264),
 * WebM (VP9), GIF or a PNG sequence while the next frames render. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli/cli.h"
#include "nutate/limits.h"
#include "nutate/video.h"

static void help(void)
{
    printf("usage: nutate render [SCENARIO ...] [-o OUT] [options]\n"
           "\n"
           "Renders the animation of SCENARIO (default: the preset `direct-vs-retrograde`); two or\n"
           "more scenarios (or a composite one) are drawn side by side on one clock.\n"
           "OUT's extension picks the output: .mp4 (H.264, yuv420p, +faststart), .webm (VP9),\n"
           ".gif, or a pattern with %%d / %%04d ending in .png for a PNG sequence (written whole:\n"
           "frames of the same pattern left by a longer earlier run are removed). Default: NAME.mp4\n"
           "in the current directory, NAME being the first scenario's. A character device, FIFO\n"
           "or /dev/stdout is written in place; a link, through to its target (docs/output.md).\n"
           "\n"
           "options:\n"
           "  -o OUT                 output file\n"
           "  --width PX --height PX frame size (default 1280 x 720; GIF 640 x 360)\n"
           "  --fps N                frames per second (default 30; GIF 15)\n"
           "  --duration S           simulated seconds (overrides scenario.duration)\n"
           "  --set SECTION.KEY=V    override a scenario key (repeatable)\n"
           "  --crf N                quality (H.264 0-51, default 18; VP9 0-63, default 32; GIF and\n"
           "                         PNG: a warning, ignored)\n"
           "  --preset NAME          x264 preset (default veryfast; MP4 only, else a warning)\n"
           "  --msaa N               multisampling (1, 2, 4, 8; default 4)\n"
           "  --no-overlay           3-D scene only, no text\n"
           "  --preview              half the size, no multisampling: a quick look, several times faster\n"
           "  --shaders DIR          load the GLSL shaders from DIR instead of the built-in ones\n"
           "  --framemd5 FILE        also write the MD5 of every rendered RGBA frame, one line a frame\n"
           "  --gl auto|osmesa|egl   GL backend (default: $NUTATE_GL, else auto: EGL, then OSMesa)\n"
           "  --frames A:B           only frames [A, B) of the whole render (timestamps, PNG numbers and\n"
           "                         --framemd5 lines those of the whole; join parts with `nutate concat`)\n"
           "  --chunk K/N            the K-th of N near-equal chunks (K from 1)\n"
           "  --plan                 print the render's frames, fps and duration as JSON; render nothing\n"
           "  --quiet                no progress line\n"
           "  --no-limits            allow more than 4096 x 4096 px a frame and 1 000 000 frames\n");
}

int nt_cli_render_arg(nt_render_opts *o, int argc, char **argv, int *i, const char *verb)
{
    const char *a = argv[*i];
    if (strcmp(a, "--no-overlay") == 0 || strcmp(a, "--preview") == 0) {
        *(a[2] == 'n' ? &o->no_overlay : &o->preview) = true;
        return 1;
    }
    static const char *const with_value[] = { "--crf", "--preset", "--msaa", "--shaders", "--framemd5", "--gl" };
    for (int k = 0; k < 6; k++) {
        size_t n = strlen(with_value[k]);
        if (strncmp(a, with_value[k], n) != 0 || (a[n] != 0 && a[n] != '='))
            continue;
        const char *v = a[n] == '=' ? a + n + 1 : (*i + 1 < argc ? argv[++*i] : NULL);
        if (!v) {
            nt_cli_usage_error(verb, "%s needs a value", with_value[k]);
            return -1;
        }
        int num = 0;
        switch (k) {
        case 0:
            if (!nt_parse_int(v, &num) || num < 0 || num > 63) {
                nt_cli_usage_error(verb, "--crf: needs a whole number 0..63 (got '%s')", v);
                return -1;
            }
            o->crf = num;
            break;
        case 1: o->preset = v; break;
        case 2:
            if (!nt_parse_int(v, &num) || (num != 1 && num != 2 && num != 4 && num != 8)) {
                nt_cli_usage_error(verb, "--msaa: needs 1, 2, 4 or 8 (got '%s')", v);
                return -1;
            }
            o->msaa = num;
            break;
        case 3: o->shaders = v; break;
        case 4: o->framemd5 = v; break;
        case 5: o->gl = v; break;
        }
        return 1;
    }
    return 0;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(long k, long n, void *started)
{
    if (k % 5 != 0 && k != n)
        return;
    double elapsed = now_s() - *(double *)started;
    int width = 30, filled = (int)((double)width * (double)k / (double)n);
    char bar[64];
    for (int i = 0; i < width; i++)
        bar[i] = i < filled ? '#' : '-';
    bar[width] = 0;
    double eta = k > 0 ? elapsed * (double)(n - k) / (double)k : 0.0;
    fprintf(stderr, "\rrendering [%s] %ld/%ld frames, %.1f s, %.0f s left ", bar, k, n, elapsed, eta);
}

int nt_cli_render(int argc, char **argv)
{
    nt_cli_common c = { 0 };
    nt_render_opts o = { .crf = -1 };
    const char *range[2] = { NULL, NULL }; /* --frames, --chunk */
    bool plan = false;
    for (int i = 1; i < argc; i++) {
        bool frames_opt = strcmp(argv[i], "--frames") == 0, chunk_opt = strcmp(argv[i], "--chunk") == 0;
        if ((frames_opt || chunk_opt) && i + 1 < argc) {
            range[chunk_opt] = argv[++i];
            continue;
        }
        if (strcmp(argv[i], "--plan") == 0) {
            plan = true;
            continue;
        }
        int used = nt_cli_common_arg(&c, argc, argv, &i);
        if (used == 0)
            used = nt_cli_render_arg(&o, argc, argv, &i, "render");
        if (used < 0)
            return 2;
        if (used == 0)
            return nt_cli_usage_error("render", "unknown option '%s'", argv[i]);
    }
    if (c.help) {
        help();
        return 0;
    }
    nt_gl_backend gl;
    int gl_rc = nt_cli_gl_backend(o.gl, "render", &gl);
    if (gl_rc)
        return gl_rc;
    char out_default[NT_NAME_MAX + 8];
    const char *out = c.output;
    if (!out) {
        char name[NT_NAME_MAX];
        nt_study_name_of(c.scenario_count ? c.scenarios[0] : "direct-vs-retrograde", name, sizeof name);
        snprintf(out_default, sizeof out_default, "%s.mp4", name);
        out = out_default;
    }
    /* The format's frame size and rate unless given: a GIF is made smaller and slower. */
    int width = c.width, height = c.height, fps = c.fps;
    nt_video_default_size(nt_video_format_from_path(out), &width, &height, &fps);
    /* Everything about the outputs that can be refused is refused before any integration. */
    nt_error err = { 0 };
    if (nt_video_output_check(out, &err) != NT_OK || (o.framemd5 && nt_cli_check_output(o.framemd5) != 0) ||
        (o.framemd5 && nt_video_output_check_distinct(out, "--framemd5", o.framemd5, &err) != NT_OK) ||
        (!c.no_limits && nt_limit_check("--width x --height", (long long)width * height, NT_LIMIT_FRAME_PIXELS,
                                        "pixels", "a smaller frame", &err) != NT_OK)) {
        if (err.code == NT_OK)
            return 2; /* framemd5's check printed its message */
        return nt_cli_usage_error("render", "%s", err.message);
    }
    nt_video_format format = nt_video_format_from_path(out);
    if (o.preset && format != NT_VIDEO_MP4)
        nt_cli_warn("render", "--preset is an x264 (MP4) option: ignored for %s", out);
    if (o.crf >= 0 && (format == NT_VIDEO_GIF || format == NT_VIDEO_PNG_SEQUENCE))
        nt_cli_warn("render", "--crf sets MP4 and WebM quality: ignored for %s (%s)", out,
                    format == NT_VIDEO_GIF ? "a fixed palette" : "lossless");
    if (o.preview)
        nt_video_preview(&width, &height, &o.msaa, &o.preset);

    nt_study_def sdef = nt_cli_study_def(&c, "direct-vs-retrograde");
    nt_study *study = NULL;
    if (nt_study_create(&sdef, &study, &err) != NT_OK)
        return nt_cli_fail(&err);
    long frames, first, last;
    if (nt_study_video_frames(study, fps, c.no_limits, range[0], range[1], &frames, &first, &last, &err) != NT_OK) {
        nt_study_destroy(study);
        return nt_cli_usage_error("render", "%s", err.message);
    }
    if (plan) {
        printf("{\"frames\": %ld, \"fps\": %d, \"duration\": %.17g, \"simulated_duration\": %.17g, \"first\": %ld, "
               "\"last\": %ld}\n",
               frames, fps, (double)frames / fps, nt_study_duration(study), first, last);
        nt_study_destroy(study);
        return 0;
    }
    if (nt_study_integrate(study, -1.0, 0.0, &err) != NT_OK) {
        nt_study_destroy(study);
        return nt_cli_fail(&err);
    }

    nt_video_def vdef = nt_video_def_default();
    vdef.path = out;
    vdef.width = width;
    vdef.height = height;
    vdef.fps = fps;
    vdef.crf = o.crf;
    vdef.lossless = o.crf == 0;
    vdef.preset = o.preset;
    vdef.part = range[0] || range[1];
    bool show_progress = !c.quiet && nt_cli_isatty_stderr();
    double started = now_s();
    nt_study_video_def def = nt_study_video_def_default();
    def.frame = (nt_frame_def){ .width = width,
                                .height = height,
                                .msaa_samples = o.msaa,
                                .no_overlay = o.no_overlay,
                                .shader_dir = o.shaders,
                                .gl_backend = gl };
    def.video = &vdef;
    def.framemd5 = o.framemd5;
    def.first = first;
    def.last = last;
    def.should_stop = nt_cli_interrupted;
    def.progress = show_progress ? progress : NULL;
    def.user = &started;
    long stale = 0;
    nt_cli_output_begin();
    nt_result r = nt_study_render_video(study, &def, &stale, &err);
    nt_cli_output_end();
    if (show_progress)
        fprintf(stderr, "\n");
    if (r != NT_OK) {
        nt_study_destroy(study);
        return nt_cli_interrupted() ? nt_cli_interrupt_fail(out) : nt_cli_fail(&err);
    }
    if (stale > 0 && !c.quiet)
        fprintf(stderr, "nutate render: removed %ld frame%s of %s past frame %ld, left by an earlier, longer run\n",
                stale, stale == 1 ? "" : "s", out, frames - 1);
    if (!c.quiet) {
        int ew, eh;
        nt_video_encoded_size(format, width, height, &ew, &eh);
        fprintf(stderr, "wrote %s: %ld frames, %dx%d, %d fps, %.2f s (%g s simulated)", out, last - first, ew, eh, fps,
                (double)(last - first) / fps, nt_study_duration(study));
        if (vdef.part)
            fprintf(stderr, ": frames %ld to %ld of %ld", first, last - 1, frames);
        fputc('\n', stderr);
        if (ew != width || eh != height)
            fprintf(stderr, "note: H.264 needs even sizes: %dx%d padded to %dx%d by repeating the last %s\n", width,
                    height, ew, eh,
                    ew != width && eh != height ? "column and row"
                    : ew != width               ? "column"
                                                : "row");
    }
    nt_study_destroy(study);
    return 0;
}
