/* nutate — fonts through fontconfig and FreeType, shared by the overlay and the figures (see
 * fonts.h). */
#include "fonts.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include <cairo-ft.h>
#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#define FONT_CACHE_MAX 8

typedef struct cached_font {
    char path[1024];
    int load_flags;
    FT_Face face;
    cairo_font_face_t *cairo_face;
} cached_font;

static pthread_mutex_t font_lock = PTHREAD_MUTEX_INITIALIZER;
static FT_Library font_library;
static bool font_library_ready;
static cached_font font_cache[FONT_CACHE_MAX];
static int font_cache_count;

nt_result nt_fonts_find(bool bold, char *path, size_t size, nt_error *err)
{
    path[0] = 0;
    /* FcInitLoadConfigAndFonts once per process: fontconfig's own initialisation is
     * thread-safe from 2.10 on; the lock keeps our use of it serial all the same. */
    pthread_mutex_lock(&font_lock);
    nt_result r = NT_OK;
    FcConfig *config = FcInitLoadConfigAndFonts();
    FcPattern *pat = FcNameParse((const FcChar8 *)(bold ? "DejaVu Sans:bold" : "DejaVu Sans"));
    FcPattern *match = NULL;
    if (config && pat) {
        FcConfigSubstitute(config, pat, FcMatchPattern);
        FcDefaultSubstitute(pat);
        FcResult res;
        match = FcFontMatch(config, pat, &res);
    }
    FcChar8 *file = NULL;
    if (!match || FcPatternGetString(match, FC_FILE, 0, &file) != FcResultMatch || !file || !*file)
        r = nt_error_set(err, NT_ERR_INPUT,
                         "no font found through fontconfig (`fc-list` lists none): install one, e.g. "
                         "Debian's fonts-dejavu-core");
    else if (strlen((const char *)file) >= size)
        r = nt_error_set(err, NT_ERR_INPUT, "%s: font path too long", (const char *)file);
    else
        snprintf(path, size, "%s", (const char *)file);
    if (match)
        FcPatternDestroy(match);
    if (pat)
        FcPatternDestroy(pat);
    if (config)
        FcConfigDestroy(config);
    pthread_mutex_unlock(&font_lock);
    return r;
}

cairo_font_face_t *nt_fonts_face(const char *path, int load_flags, nt_error *err)
{
    cairo_font_face_t *result = NULL;
    pthread_mutex_lock(&font_lock);
    for (int i = 0; i < font_cache_count; i++)
        if (strcmp(font_cache[i].path, path) == 0 && font_cache[i].load_flags == load_flags) {
            result = font_cache[i].cairo_face;
            break;
        }
    if (!result) {
        if (!font_library_ready && FT_Init_FreeType(&font_library) == 0)
            font_library_ready = true;
        FT_Face face = NULL;
        if (!font_library_ready) {
            nt_error_set(err, NT_ERR_INTERNAL, "FreeType does not initialise");
        } else if (font_cache_count >= FONT_CACHE_MAX) {
            nt_error_set(err, NT_ERR_INTERNAL, "font cache full (%d fonts)", FONT_CACHE_MAX);
        } else if (strlen(path) >= sizeof font_cache[0].path || FT_New_Face(font_library, path, 0, &face) != 0) {
            nt_error_set(err, NT_ERR_INPUT, "%s: cannot load the font", path);
        } else {
            cairo_font_face_t *cf = cairo_ft_font_face_create_for_ft_face(face, load_flags);
            if (cairo_font_face_status(cf) != CAIRO_STATUS_SUCCESS) {
                nt_error_set(err, NT_ERR_INTERNAL, "%s: cairo cannot use the font", path);
                cairo_font_face_destroy(cf);
                FT_Done_Face(face);
            } else {
                cached_font *c = &font_cache[font_cache_count++];
                snprintf(c->path, sizeof c->path, "%s", path);
                c->load_flags = load_flags;
                c->face = face;
                c->cairo_face = cf;
                result = cf;
            }
        }
    }
    pthread_mutex_unlock(&font_lock);
    return result;
}

cairo_font_face_t *nt_fonts_sans(bool bold, int load_flags, nt_error *err)
{
    char path[1024];
    if (nt_fonts_find(bold, path, sizeof path, err) != NT_OK)
        return NULL;
    return nt_fonts_face(path, load_flags, err);
}
