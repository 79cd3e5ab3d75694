/* nutate — the font of the overlay and the figures (internal): the sans family ("DejaVu Sans",
 * whose metrics the layouts were measured with: fontconfig answers with the closest installed
 * family when it is missing) found through fontconfig; a system with no font at all is a clear
 * NT_ERR_INPUT, never a silent fallback. Text itself is shaped by Pango (text.h), which finds
 * the same family through fontconfig. Thread-safe. */
#ifndef NT_CORE_FONTS_H
#define NT_CORE_FONTS_H

#include <stdbool.h>
#include <stddef.h>

#include "nutate/result.h"

/* The file of the regular or bold sans face, through fontconfig. */
nt_result nt_fonts_find(bool bold, char *path, size_t size, nt_error *err);

#endif
