/* nutate — the names of the GL backends (nt_gl_backend, render.h) and NUTATE_GL. */
#include <stdlib.h>
#include <string.h>

#include "nutate/render.h"

static const char *const backend_names[] = { "auto", "osmesa", "egl" };

bool nt_gl_backend_parse(const char *name, nt_gl_backend *out)
{
    for (int b = 0; b < 3; b++) {
        if (name && strcmp(name, backend_names[b]) == 0) {
            *out = (nt_gl_backend)b;
            return true;
        }
    }
    return false;
}

const char *nt_gl_backend_name(nt_gl_backend b)
{
    return (unsigned)b < 3 ? backend_names[b] : "?";
}

nt_result nt_gl_backend_from_env(nt_gl_backend *out, nt_error *err)
{
    const char *v = getenv("NUTATE_GL");
    *out = NT_GL_AUTO;
    if (!v || !*v || nt_gl_backend_parse(v, out))
        return NT_OK;
    return nt_error_set(err, NT_ERR_INPUT, "NUTATE_GL: '%.64s' is not a GL backend (auto, osmesa or egl)", v);
}
