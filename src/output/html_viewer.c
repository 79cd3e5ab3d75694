/* nutate — the HTML viewer out (nutate/gltf.h): assets/viewer/viewer.html with, at its
 * `<!-- nutate:parts -->` line, the module sources as inert text blocks (three.js and the three
 * add-ons it uses, from node_modules/ at build time, then assets/viewer/viewer.js), the glb in
 * base64 and the data JSON; assets/viewer/boot.js turns the sources into blob: modules when the
 * page opens, so nothing is fetched and file:// works. */
#include <stdio.h>
#include <string.h>

#include "embedded.h"
#include "nutate/atomic_file.h"
#include "nutate/gltf.h"
#include "output_internal.h"

static const char *viewer_file(const char *name)
{
    for (int i = 0; i < nt_embedded_viewer_count; i++)
        if (strcmp(nt_embedded_viewer[i].name, name) == 0)
            return nt_embedded_viewer[i].text;
    return NULL;
}

/* The module blocks, in the order boot.js loads them: id and file. */
static const char *const parts[][2] = {
    { "nt-three", "three.module.min.js" }, { "nt-bgu", "BufferGeometryUtils.js" },
    { "nt-gltf-loader", "GLTFLoader.js" }, { "nt-orbit", "OrbitControls.js" },
    { "nt-viewer", "viewer.js" },
};

bool nt_html_viewer_available(void)
{
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        if (!viewer_file(parts[i][1]))
            return false;
    return viewer_file("viewer.html") && viewer_file("boot.js");
}

/* JSON text inside a script element: "</" would end it, "<\/" is the same string to JSON. */
static void put_json(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (s[0] == '<' && s[1] == '/') {
            fputs("<\\/", f);
            s++;
        } else if (s[0] == '<' && s[1] == '!') {
            fputs("\\u003c", f); /* "<!--" would open a comment-like state */
        } else {
            fputc(*s, f);
        }
    }
}

nt_result nt_html_viewer_write(const char *path, const unsigned char *glb, size_t glb_size, const char *data_json,
                               nt_error *err)
{
    if (!path || !glb || glb_size == 0 || !data_json)
        return nt_error_set(err, NT_ERR_INPUT, "html viewer: no path, glb or data");
    if (!nt_html_viewer_available())
        return nt_error_set(err, NT_ERR_INPUT,
                            "html viewer: this build has no three.js (run `npm ci` in the source tree, then "
                            "reconfigure and rebuild)");
    const char *html = viewer_file("viewer.html"), *marker = "<!-- nutate:parts -->";
    const char *at = strstr(html, marker);
    if (!at)
        return nt_error_set(err, NT_ERR_INTERNAL, "html viewer: viewer.html has no parts marker");
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        if (strstr(viewer_file(parts[i][1]), "</script"))
            return nt_error_set(err, NT_ERR_INTERNAL, "html viewer: %s holds \"</script\"", parts[i][1]);
    nt_atomic_file f = { 0 };
    nt_result r = nt_atomic_file_open(&f, path, err);
    if (r != NT_OK)
        return r;
    fwrite(html, 1, (size_t)(at - html), f.fp);
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        fprintf(f.fp, "<script type=\"text/plain\" id=\"%s\">\n%s</script>\n", parts[i][0], viewer_file(parts[i][1]));
    fputs("<script type=\"application/octet-stream\" id=\"nt-glb\">", f.fp);
    nt_output_base64(f.fp, glb, glb_size);
    fputs("</script>\n<script type=\"application/json\" id=\"nt-data\">", f.fp);
    put_json(f.fp, data_json);
    fprintf(f.fp, "</script>\n<script>\n%s</script>\n", viewer_file("boot.js"));
    fputs(at + strlen(marker), f.fp);
    if (ferror(f.fp)) {
        nt_atomic_file_abort(&f);
        return nt_error_set(err, NT_ERR_IO, "%s: write failed", path);
    }
    return nt_atomic_file_commit(&f, err);
}
