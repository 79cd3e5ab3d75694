/* nutate — the sans font through fontconfig (see fonts.h). */
#include "fonts.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include <fontconfig/fontconfig.h>

static pthread_mutex_t font_lock = PTHREAD_MUTEX_INITIALIZER;

nt_result nt_fonts_find(bool bold, char *path, size_t size, nt_error *err)
{
    path[0] = 0;
    /* The process's current configuration (fontconfig loads it once, on first use; Pango's
     * font maps use the same one); the lock keeps our use of it serial. */
    pthread_mutex_lock(&font_lock);
    nt_result r = NT_OK;
    FcPattern *pat = FcNameParse((const FcChar8 *)(bold ? "DejaVu Sans:bold" : "DejaVu Sans"));
    FcPattern *match = NULL;
    if (pat) {
        FcConfigSubstitute(NULL, pat, FcMatchPattern);
        FcDefaultSubstitute(pat);
        FcResult res;
        match = FcFontMatch(NULL, pat, &res);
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
    pthread_mutex_unlock(&font_lock);
    return r;
}
