/* nutate — choosing the GL backend (--gl, NUTATE_GL) and `nutate info --gl`. */
#include <string.h>

#include "cli/cli.h"
#include "nutate/json.h"
#include "nutate/render.h"

int nt_cli_gl_backend(const char *value, const char *verb, nt_gl_backend *out)
{
    if (value) {
        if (nt_gl_backend_parse(value, out))
            return 0;
        return nt_cli_usage_error(verb, "--gl: needs auto, osmesa or egl (got '%s')", value);
    }
    nt_error err = { 0 };
    if (nt_gl_backend_from_env(out, &err) != NT_OK)
        return nt_cli_fail(&err);
    return 0;
}

int nt_cli_gl_report(nt_gl_backend want, bool as_json)
{
    /* The smallest renderer: the same context a render gets, none of its frame memory. */
    nt_renderer_def def = nt_renderer_def_default();
    def.width = def.height = 16;
    def.msaa_samples = 1;
    def.backend = want;
    nt_renderer *r = NULL;
    nt_error err = { 0 };
    if (nt_renderer_create(&def, &r, &err) != NT_OK)
        return nt_cli_fail(&err);
    const char *backend = nt_gl_backend_name(nt_renderer_backend(r));
    if (as_json) {
        printf("{\"gl\": {\"asked\": ");
        nt_json_write_string(stdout, nt_gl_backend_name(want));
        printf(", \"backend\": ");
        nt_json_write_string(stdout, backend);
        printf(", \"renderer\": ");
        nt_json_write_string(stdout, nt_renderer_gl_renderer(r));
        printf(", \"version\": ");
        nt_json_write_string(stdout, nt_renderer_gl_version(r));
        printf(", \"device\": ");
        nt_json_write_string(stdout, nt_renderer_gl_device(r));
        printf("}}\n");
    } else {
        printf("%-10s %s%s\n", "backend", backend, want == NT_GL_AUTO ? " (auto)" : "");
        printf("%-10s %s\n", "renderer", nt_renderer_gl_renderer(r));
        printf("%-10s %s\n", "version", nt_renderer_gl_version(r));
        printf("%-10s %s\n", "device", nt_renderer_gl_device(r));
    }
    nt_renderer_destroy(r);
    return 0;
}
