/* nutate — the EGL context backend: a GL 3.3 core context with no window system and no surface.
 *
 * The display: NUTATE_GL_DEVICE chooses (docs/rendering.md). Unset or `auto`, a hardware
 * device of EGL_EXT_platform_device is preferred (one without EGL_MESA_device_software: a GPU
 * under Mesa's or NVIDIA's driver), the first that initialises; with none (or with Mesa's own
 * LIBGL_ALWAYS_SOFTWARE set), EGL_MESA_platform_surfaceless (llvmpipe where there is no GPU),
 * then any device. `hardware`, `software`, a device number (0 = the first eglQueryDevicesEXT
 * gives) or a /dev/dri file (the device's DRM node or render node) take that device or fail:
 * no silent fallback when a device was named. The context is bound with
 * eglBindAPI(EGL_OPENGL_API), made current with no surface (EGL_KHR_surfaceless_context): the
 * renderer draws only into its own framebuffer objects, exactly as with OSMesa.
 *
 * libEGL is loaded at run time (dlopen, on the first context created), not linked, for the
 * reason backend_osmesa.c gives, and so that one binary runs where only one of the two libraries
 * exists. GL entry points come from eglGetProcAddress, which gives core functions as well as
 * extensions under EGL 1.5 or EGL_KHR_client_get_all_proc_addresses (libglvnd and Mesa have
 * both). NUTATE_EGL_LIBRARY names another library file to load (docs/rendering.md).
 *
 * The display is initialised once per process and never terminated: EGL displays are not
 * reference-counted, so one renderer's eglTerminate would pull the display from under
 * another's context (test_render_bg_cache keeps two renderers alive at once). */
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "backend.h"

#define NT_EGL_FUNCTIONS(X)                                                                                            \
    X(eglGetProcAddress)                                                                                               \
    X(eglGetError)                                                                                                     \
    X(eglQueryString)                                                                                                  \
    X(eglInitialize)                                                                                                   \
    X(eglBindAPI)                                                                                                      \
    X(eglChooseConfig)                                                                                                 \
    X(eglCreateContext)                                                                                                \
    X(eglDestroyContext)                                                                                               \
    X(eglMakeCurrent)                                                                                                  \
    X(eglGetCurrentContext)

/* Members named and typed as egl.h declares the functions. */
static struct {
#define NT_EGL_MEMBER(name) __typeof__(name) *name; /* NOLINT(bugprone-macro-parentheses): a declarator */
    NT_EGL_FUNCTIONS(NT_EGL_MEMBER)
#undef NT_EGL_MEMBER
    PFNEGLGETPLATFORMDISPLAYEXTPROC eglGetPlatformDisplayEXT;
    PFNEGLQUERYDEVICESEXTPROC eglQueryDevicesEXT;
    PFNEGLQUERYDEVICESTRINGEXTPROC eglQueryDeviceStringEXT;
} egl;

static bool egl_loaded;
static char egl_failure[NT_ERROR_MESSAGE_MAX];
static EGLDisplay egl_display = EGL_NO_DISPLAY;
static char egl_platform[64]; /* how egl_display was found, for messages */
static char egl_device[160];  /* which device it is, for nutate info --gl and bench_render */

/* Whether the space-separated extension list has `name` as a whole word. */
static bool has_extension(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = list; p && (p = strstr(p, name)) != NULL; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == 0))
            return true;
    return false;
}

static const char *egl_error_name(EGLint e)
{
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "an EGL error";
    }
}

/* Initialises a display of `platform`; EGL_NO_DISPLAY when it gives none (reason in why). */
static EGLDisplay try_display(EGLenum platform, void *native, char *why, size_t why_size)
{
    EGLDisplay d = egl.eglGetPlatformDisplayEXT(platform, native, NULL);
    if (d == EGL_NO_DISPLAY) {
        snprintf(why, why_size, "no display (%s)", egl_error_name(egl.eglGetError()));
        return EGL_NO_DISPLAY;
    }
    EGLint major = 0, minor = 0;
    if (!egl.eglInitialize(d, &major, &minor)) {
        snprintf(why, why_size, "eglInitialize failed (%s)", egl_error_name(egl.eglGetError()));
        return EGL_NO_DISPLAY;
    }
    const char *ext = egl.eglQueryString(d, EGL_EXTENSIONS);
    if (!has_extension(ext, "EGL_KHR_surfaceless_context")) {
        snprintf(why, why_size, "EGL %d.%d without EGL_KHR_surfaceless_context", major, minor);
        return EGL_NO_DISPLAY;
    }
    return d;
}

static void egl_load_once(void)
{
    /* libEGL.so.1: libglvnd's soname (Debian's libegl1, no -dev package needed). */
    static const char *const names[] = { "libEGL.so.1", NULL };
    char why[NT_ERROR_MESSAGE_MAX - 32];
    void *lib = nt_backend_dlopen("NUTATE_EGL_LIBRARY", names, why, sizeof why);
#define NT_EGL_LOAD(name)                                                                                              \
    if (lib && !nt_backend_dlsym(lib, #name, &egl.name, sizeof egl.name, why, sizeof why))                             \
        lib = NULL;
    NT_EGL_FUNCTIONS(NT_EGL_LOAD)
#undef NT_EGL_LOAD
    if (!lib) {
        snprintf(egl_failure, sizeof egl_failure, "cannot load libEGL: %s", why);
        return;
    }
    /* Client extensions (EGL_EXT_client_extensions): the platforms this libEGL knows. */
    const char *client = egl.eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    egl.eglGetPlatformDisplayEXT = (PFNEGLGETPLATFORMDISPLAYEXTPROC)egl.eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!client || !egl.eglGetPlatformDisplayEXT) {
        snprintf(egl_failure, sizeof egl_failure, "libEGL has no client extensions or eglGetPlatformDisplayEXT");
        return;
    }
    char want[80];
    const char *env = getenv("NUTATE_GL_DEVICE");
    snprintf(want, sizeof want, "%s", env && *env ? env : "auto");
    bool by_path = want[0] == '/';
    bool by_index = !by_path && want[0] >= '0' && want[0] <= '9';
    long index = by_index ? strtol(want, NULL, 10) : -1;
    if (!nt_gl_device_name_valid(want)) {
        snprintf(egl_failure, sizeof egl_failure,
                 "NUTATE_GL_DEVICE: '%.40s' names no device (auto, hardware, "
                 "software, a device number from 0, or a /dev/dri file)",
                 want);
        return;
    }
    const char *sw_env = getenv("LIBGL_ALWAYS_SOFTWARE");
    bool prefer_hw = strcmp(want, "auto") == 0 && !(sw_env && *sw_env && strcmp(sw_env, "0") != 0);

    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (has_extension(client, "EGL_EXT_platform_device")) {
        egl.eglQueryDevicesEXT = (PFNEGLQUERYDEVICESEXTPROC)egl.eglGetProcAddress("eglQueryDevicesEXT");
        egl.eglQueryDeviceStringEXT = (PFNEGLQUERYDEVICESTRINGEXTPROC)egl.eglGetProcAddress("eglQueryDeviceStringEXT");
        if (!egl.eglQueryDevicesEXT || !egl.eglQueryDeviceStringEXT || !egl.eglQueryDevicesEXT(16, devices, &n))
            n = 0;
    }
    char why_device[200] = "no EGL device (EGL_EXT_platform_device)";
    char listed[200] = "";
    if (n > 0)
        snprintf(why_device, sizeof why_device, "none matched");
    char why_surfaceless[160] = "EGL_MESA_platform_surfaceless not offered";
    /* Pass 0: the device named, or a hardware one; pass 1 (auto only): surfaceless, then any. */
    for (EGLint i = 0; i < n && egl_display == EGL_NO_DISPLAY; i++) {
        const char *ext = egl.eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
        bool software = has_extension(ext, "EGL_MESA_device_software");
        const char *node = has_extension(ext, "EGL_EXT_device_drm_render_node")
                               ? egl.eglQueryDeviceStringEXT(devices[i], EGL_DRM_RENDER_NODE_FILE_EXT)
                               : NULL;
        const char *card = has_extension(ext, "EGL_EXT_device_drm")
                               ? egl.eglQueryDeviceStringEXT(devices[i], EGL_DRM_DEVICE_FILE_EXT)
                               : NULL;
        size_t len = strlen(listed);
        snprintf(listed + len, sizeof listed - len, "%s%d %s%s%s", i ? ", " : "", (int)i,
                 software ? "software" : "hardware", node || card ? " " : "",
                 node   ? node
                 : card ? card
                        : "");
        bool named = by_index  ? index == i
                     : by_path ? (node && strcmp(node, want) == 0) || (card && strcmp(card, want) == 0)
                     : strcmp(want, "software") == 0 ? software
                                                     : !software && (prefer_hw || strcmp(want, "hardware") == 0);
        if (!named)
            continue;
        egl_display = try_display(EGL_PLATFORM_DEVICE_EXT, devices[i], why_device, sizeof why_device);
        snprintf(egl_platform, sizeof egl_platform, "device platform, device %d of %d", (int)i, (int)n);
        snprintf(egl_device, sizeof egl_device, "%s: EGL device %d of %d%s%s%s", software ? "software" : "hardware",
                 (int)i, (int)n, node || card ? " (" : "",
                 node   ? node
                 : card ? card
                        : "",
                 node || card ? ")" : "");
    }
    if (egl_display == EGL_NO_DISPLAY && strcmp(want, "auto") == 0) {
        if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
            egl_display = try_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, why_surfaceless,
                                      sizeof why_surfaceless);
            snprintf(egl_platform, sizeof egl_platform, "surfaceless platform");
            if (prefer_hw)
                snprintf(egl_device, sizeof egl_device, "EGL surfaceless platform (no hardware EGL device among %d)",
                         (int)n);
            else
                snprintf(egl_device, sizeof egl_device, "EGL surfaceless platform (LIBGL_ALWAYS_SOFTWARE set)");
        }
        for (EGLint i = 0; i < n && egl_display == EGL_NO_DISPLAY; i++) {
            egl_display = try_display(EGL_PLATFORM_DEVICE_EXT, devices[i], why_device, sizeof why_device);
            snprintf(egl_platform, sizeof egl_platform, "device platform, device %d of %d", (int)i, (int)n);
            snprintf(egl_device, sizeof egl_device, "EGL device %d of %d", (int)i, (int)n);
        }
    }
    if (egl_display == EGL_NO_DISPLAY) {
        if (strcmp(want, "auto") == 0)
            snprintf(egl_failure, sizeof egl_failure,
                     "no display without a window system (surfaceless: %s; "
                     "device: %s)",
                     why_surfaceless, why_device);
        else
            snprintf(egl_failure, sizeof egl_failure,
                     "NUTATE_GL_DEVICE=%.40s: no such EGL device gives a display "
                     "(the devices: %s; %s)",
                     want, n ? listed : "none", why_device);
        return;
    }
    egl_loaded = true;
}

/* Once per process, thread-safe; later calls give the first outcome. */
static nt_result egl_load(nt_error *err)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    pthread_once(&once, egl_load_once);
    if (egl_loaded)
        return NT_OK;
    return nt_error_set(err, NT_ERR_GL, "EGL: %s", egl_failure);
}

static nt_result egl_make_current(void *p, nt_error *err)
{
    EGLContext ctx = p;
    if (egl.eglGetCurrentContext() == ctx)
        return NT_OK;
    if (!egl.eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
        return nt_error_set(err, NT_ERR_GL, "EGL: eglMakeCurrent failed (%s)", egl_error_name(egl.eglGetError()));
    return NT_OK;
}

static void egl_release(void)
{
    egl.eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

static void egl_destroy(void *p)
{
    EGLContext ctx = p;
    if (!ctx)
        return;
    if (egl.eglGetCurrentContext() == ctx)
        egl.eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl.eglDestroyContext(egl_display, ctx);
}

static nt_result egl_create(void **out, nt_error *err)
{
    *out = NULL;
    nt_result loaded = egl_load(err);
    if (loaded != NT_OK)
        return loaded;
    if (!egl.eglBindAPI(EGL_OPENGL_API))
        return nt_error_set(err, NT_ERR_GL, "EGL (%s): eglBindAPI(EGL_OPENGL_API) failed: no desktop OpenGL (%s)",
                            egl_platform, egl_error_name(egl.eglGetError()));
    /* Any config that renders OpenGL: it only matters for the default framebuffer, which is never
     * drawn to (no surface at all); the FBOs choose their own formats. */
    EGLConfig config = NULL;
    EGLint count = 0;
    const EGLint config_attribs[] = { EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE };
    if (!egl.eglChooseConfig(egl_display, config_attribs, &config, 1, &count) || count < 1) {
        if (!has_extension(egl.eglQueryString(egl_display, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
            return nt_error_set(err, NT_ERR_GL, "EGL (%s): no config renders OpenGL", egl_platform);
        config = EGL_NO_CONFIG_KHR;
    }
    const EGLint context_attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE
    };
    EGLContext ctx = egl.eglCreateContext(egl_display, config, EGL_NO_CONTEXT, context_attribs);
    if (ctx == EGL_NO_CONTEXT)
        return nt_error_set(err, NT_ERR_GL, "EGL (%s): cannot create a GL 3.3 core context (%s)", egl_platform,
                            egl_error_name(egl.eglGetError()));
    *out = ctx;
    return NT_OK;
}

static const char *egl_device_name(void)
{
    return egl_device;
}

static nt_gl_proc egl_get_proc(void *p, const char *name)
{
    (void)p;
    return (nt_gl_proc)egl.eglGetProcAddress(name);
}

const nt_gl_backend_ops nt_gl_backend_egl = { "egl",        egl_create,  egl_make_current, egl_release,
                                              egl_get_proc, egl_destroy, egl_device_name };
