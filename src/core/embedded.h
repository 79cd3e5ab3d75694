/* nutate — files embedded at build time by cmake/embed.cmake (presets from examples/,
 * shaders from shaders/, the HTML viewer's parts). */
#ifndef NUTATE_EMBEDDED_H
#define NUTATE_EMBEDDED_H

typedef struct nt_embedded_file {
    const char *stem; /* file name without extension */
    const char *name; /* file name */
    const char *text; /* contents, NUL-terminated */
} nt_embedded_file;

extern const nt_embedded_file nt_embedded_presets[];
extern const int nt_embedded_presets_count;
extern const nt_embedded_file nt_embedded_shaders[];
extern const int nt_embedded_shaders_count;
/* The HTML viewer's parts (cmake/part_export.cmake): assets/viewer/ and, when node_modules/
 * held it at configure time, three.js and the add-ons the viewer imports. */
extern const nt_embedded_file nt_embedded_viewer[];
extern const int nt_embedded_viewer_count;

#endif
