/* nutate — files embedded at build time by cmake/embed.cmake (presets from examples/,
 * shaders from shaders/). */
#ifndef NUTATE_EMBEDDED_H
#define NUTATE_EMBEDDED_H

typedef struct nt_embedded_file {
    const char *stem;  /* file name without extension */
    const char *name;  /* file name */
    const char *text;  /* contents, NUL-terminated */
} nt_embedded_file;

extern const nt_embedded_file nt_embedded_presets[];
extern const int nt_embedded_presets_count;
extern const nt_embedded_file nt_embedded_shaders[];
extern const int nt_embedded_shaders_count;

#endif
