/* nutate — the one font module of the overlay and the figures (internal: public headers do
 * not include Cairo). Fonts are found through fontconfig, Cairo's own font library, by family
 * ("DejaVu Sans", whose metrics the layouts were measured with: fontconfig answers with the
 * closest installed family when it is missing); a system with no font at all is a clear
 * NT_ERR_INPUT, never a silent fallback. Faces are loaded through FreeType once per file and
 * load flags and kept for the process: Cairo caches faces past our last reference, so an
 * FT_Face must outlive every Cairo user. Thread-safe. */
#ifndef NT_CORE_FONTS_H
#define NT_CORE_FONTS_H

#include <stdbool.h>
#include <stddef.h>

#include <cairo.h>

#include "nutate/result.h"

/* The file of the regular or bold sans face, through fontconfig. */
nt_result nt_fonts_find(bool bold, char *path, size_t size, nt_error *err);
/* The Cairo face of the font file at path with FreeType load_flags (borrowed: kept for the
 * process; cairo_font_face_reference it to hold it past a cairo_font_face_destroy). NULL and
 * err set when the file does not load. */
cairo_font_face_t *nt_fonts_face(const char *path, int load_flags, nt_error *err);
/* nt_fonts_face of the family's regular or bold face found by nt_fonts_find. */
cairo_font_face_t *nt_fonts_sans(bool bold, int load_flags, nt_error *err);

#endif
