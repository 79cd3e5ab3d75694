/* nutate — the names of the GL backends (nt_gl_backend, render.h), NUTATE_GL and the names
 * NUTATE_GL_DEVICE takes (backend_egl.c chooses by them). */
#include <stdlib.h>
#include <string.h>

#include "backend.h"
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

bool nt_gl_device_name_valid(const char *name)
{
    if (!name || !*name || strcmp(name, "auto") == 0 || strcmp(name, "hardware") == 0 ||
        strcmp(name, "software") == 0 || name[0] == '/')
        return true;
    size_t n = strspn(name, "0123456789"); /* a device number: digits only, at most 9 */
    return name[n] == 0 && n <= 9;
}

nt_result nt_gl_backend_from_env(nt_gl_backend *out, nt_error *err)
{
    if (!out)
        return nt_error_set(err, NT_ERR_INPUT, "nt_gl_backend_from_env: %s is NULL", "out");
    const char *v = getenv("NUTATE_GL");
    *out = NT_GL_AUTO;
    const char *device = getenv("NUTATE_GL_DEVICE");
    if (!nt_gl_device_name_valid(device))
        return nt_error_set(err, NT_ERR_INPUT,
                            "NUTATE_GL_DEVICE: '%.64s' names no device (auto, hardware, "
                            "software, a device number from 0, or a /dev/dri file)",
                            device);
    if (!v || !*v || nt_gl_backend_parse(v, out))
        return NT_OK;
    return nt_error_set(err, NT_ERR_INPUT, "NUTATE_GL: '%.64s' is not a GL backend (auto, osmesa or egl)", v);
}
