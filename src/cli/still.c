/* nutate still — one frame at time t as a PNG. */
#include <math.h>
#include <string.h>
#include <strings.h>

#include "cli/cli.h"
#include "nutate/limits.h"
#include "nutate/png.h"
#include "nutate/video.h"

static void help(void)
{
    printf("usage: nutate still [SCENARIO ...] [-t SECONDS] -o OUT.png [options]\n"
           "\n"
           "Renders one frame of SCENARIO (default: the preset `direct-vs-retrograde`) at simulated\n"
           "time SECONDS (default 0) to a PNG (RGBA, sRGB). Two or more scenarios: side by side.\n"
           "\n"
           "options: -t SECONDS  --width PX --height PX  --set SECTION.KEY=V  --msaa N\n"
           "         --no-overlay  --preview  --shaders DIR  --duration S  --quiet\n"
           "         --layout-json FILE  (also write where the labels, arrows and boxes went, as JSON)\n"
           "         --gl auto|osmesa|egl  (GL backend; default $NUTATE_GL, else auto: EGL, then OSMesa)\n"
           "         --no-limits  (allow more than 4096 x 4096 px)\n"
           "OUT may be a character device, FIFO or /dev/stdout (written in place) or a link\n"
           "(written through to its target); see docs/output.md.\n");
}

int nt_cli_still(int argc, char **argv)
{
    nt_cli_common c = { 0 };
    nt_render_opts o = { .crf = -1 };
    const char *layout_json = NULL;
    double t = 0.0;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i]; /* the option, before its value moves i on */
        int used = nt_cli_common_arg(&c, argc, argv, &i);
        if (used == 0 && strcmp(argv[i], "--layout-json") == 0) {
            if (i + 1 >= argc)
                return nt_cli_usage_error("still", "--layout-json: needs a file");
            layout_json = argv[++i];
            continue;
        }
        char name[8];
        const char *eq = nt_cli_option_split(argv[i], name, sizeof name);
        if (used == 0 && (strcmp(name, "-t") == 0 || strcmp(name, "--time") == 0)) {
            const char *v = eq ? eq : i + 1 < argc ? argv[++i] : NULL;
            if (!v || !nt_parse_double(v, &t) || t < 0.0)
                return nt_cli_usage_error("still", "-t: needs a time >= 0 in seconds");
            continue;
        }
        if (used == 0)
            used = nt_cli_render_arg(&o, argc, argv, &i, "still");
        if (used < 0)
            return 2;
        if (used == 0 || o.framemd5 || o.preset || o.crf >= 0)
            return nt_cli_usage_error("still", "unknown option '%s'", arg);
    }
    if (c.help) {
        help();
        return 0;
    }
    if (!c.output)
        return nt_cli_usage_error("still", "-o OUT.png is required");
    size_t len = strlen(c.output);
    if (len < 4 || strcasecmp(c.output + len - 4, ".png") != 0)
        return nt_cli_usage_error("still", "%s: the output must be a .png file", c.output);
    nt_gl_backend gl;
    int gl_rc = nt_cli_gl_backend(o.gl, "still", &gl);
    if (gl_rc)
        return gl_rc;

    nt_error err = { 0 };
    int width = c.width, height = c.height; /* 0: the default size; the options are 1..8192 */
    if (nt_frame_size_resolve(&width, &height, &err) != NT_OK)
        return nt_cli_usage_error("still", "%s", err.message);
    if (o.preview)
        nt_video_preview(&width, &height, &o.msaa, NULL);
    if (!c.no_limits && nt_limit_check("--width x --height", (long long)width * height, NT_LIMIT_FRAME_PIXELS, "pixels",
                                       "a smaller frame", &err) != NT_OK)
        return nt_cli_usage_error("still", "%s", err.message);
    int rc = nt_cli_check_output(c.output); /* a directory or a socket: refused before any work */
    if (rc)
        return rc;
    nt_study_def sdef = nt_cli_study_def(&c, "direct-vs-retrograde");
    nt_study *study = NULL;
    if (nt_study_create(&sdef, &study, &err) != NT_OK)
        return nt_cli_fail(&err);
    if (t > nt_study_duration(study)) {
        double duration = nt_study_duration(study);
        nt_study_destroy(study);
        return nt_cli_usage_error("still", "-t %g: past the scenario's duration (%g s)", t, duration);
    }
    /* Integrate only up to t: samples every 1/60 s of video time keep traces smooth. */
    if (nt_study_integrate(study, t, 0.0, &err) != NT_OK) {
        nt_study_destroy(study);
        return nt_cli_fail(&err);
    }
    nt_frame_renderer *fr = NULL;
    nt_image img = { 0 };
    nt_frame_def fdef = { .width = width,
                          .height = height,
                          .msaa_samples = o.msaa,
                          .no_overlay = o.no_overlay,
                          .shader_dir = o.shaders,
                          .gl_backend = gl };
    nt_result r = nt_frame_renderer_create(&fdef, &fr, &err);
    if (r == NT_OK)
        r = nt_frame_render(fr, nt_study_panes(study), nt_study_pane_count(study), t, &img, &err);
    if (r == NT_OK) {
        nt_cli_output_begin(); /* a signal now waits for the PNG to be whole (or removed) */
        r = nt_png_write(c.output, &img, &err);
        if (r == NT_OK && layout_json)
            r = nt_frame_layout_write(fr, layout_json, &err);
        nt_cli_output_end();
    }
    nt_image_destroy(&img);
    nt_frame_renderer_destroy(fr);
    nt_study_destroy(study);
    return r == NT_OK ? 0 : nt_cli_fail(&err);
}
