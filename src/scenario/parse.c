/* nutate — reading scenario files (libinih), built-in presets, --set overrides.
 *
 * libinih calls us once per key but, as Debian builds it, does not pass line numbers; we feed
 * it through ini_parse_stream with a reader of our own that counts the lines it hands out, so
 * when the handler runs, the current count is the key's line. */
#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "keys.h"
#include "text.h"
#include "validate.h"
#include "nutate/scenario.h"

/* Records that `key` (as written; "[name]" for a section header) was set at `line` of the file
 * or, with line 0, by `option`. Entries from `first` on are this parse's: a key (under either of
 * its names) or a section that one file gives twice is refused naming both lines; an option
 * overrides whatever was there. */
static nt_result record_origin(nt_scenario *sc, int first, const char *loc, const char *key, int line,
                               const char *option, nt_error *err)
{
    nt_scenario_record *rec = &sc->record;
    int i = nt_key_record_find(rec, key);
    if (i >= first && first >= 0 && line > 0 && rec->keys[i].line > 0) {
        if (strcmp(rec->keys[i].key, key) != 0)
            return nt_error_set(err, NT_ERR_INPUT, "%s: %s: given twice: line %d gave it as %s (one value, two names)",
                                loc, key, rec->keys[i].line, rec->keys[i].key);
        return nt_error_set(err, NT_ERR_INPUT,
                            "%s: %s: given twice (first at line %d): a file gives each %s once "
                            "(--set overrides a file's value)",
                            loc, key, rec->keys[i].line, key[0] == '[' ? "section" : "key");
    }
    if (i >= 0) { /* an earlier parse's or an option's: this one replaces it, at the end */
        memmove(&rec->keys[i], &rec->keys[i + 1], (size_t)(rec->key_count - i - 1) * sizeof rec->keys[0]);
        rec->key_count--;
    }
    if (rec->key_count >= NT_MAX_KEYS) /* cannot happen: keys.c checks the bound */
        return nt_error_set(err, NT_ERR_INTERNAL, "%s: %s: more than %d keys in the record", loc, key, NT_MAX_KEYS);
    nt_key_origin *o = &rec->keys[rec->key_count++];
    snprintf(o->key, sizeof o->key, "%s", key);
    o->line = line;
    snprintf(o->option, sizeof o->option, "%s", line > 0 ? "" : option);
    return NT_OK;
}

int nt_scenario_key_line(const nt_scenario *sc, const char *key)
{
    int i = sc ? nt_key_record_find(&sc->record, key) : -1;
    return i >= 0 ? sc->record.keys[i].line : 0;
}

bool nt_scenario_key_given(const nt_scenario *sc, const char *key)
{
    return sc && nt_key_record_find(&sc->record, key) >= 0;
}

/* Marks a section as present: [damper] and [orbit] switch their models on. */
static void note_section(nt_scenario *sc, const char *section)
{
    int wheel;
    if (strcmp(section, "damper") == 0)
        sc->physics.damper.enabled = true;
    else if (strcmp(section, "orbit") == 0)
        sc->physics.orbit.enabled = true;
    else if (nt_key_wheel_index(section, &wheel) && wheel <= NT_MAX_WHEELS) {
        sc->record.wheel_defined[wheel - 1] = true;
        if (wheel > sc->physics.wheel_count)
            sc->physics.wheel_count = wheel;
    } else if (nt_key_caption_index(section, &wheel) && wheel <= NT_MAX_CAPTIONS) {
        sc->record.caption_defined[wheel - 1] = true;
        if (wheel > sc->caption_count)
            sc->caption_count = wheel;
    } else {
        nt_key_section_begin(sc, section);
    }
}

/* The title, captions and annotations are Pango markup (docs/scenario.md). Text that is not
 * valid markup is drawn as written; when it looks meant as markup (a tag, an entity) that is
 * worth one warning, naming the line. Plain text that merely holds "<" or "&" is not. */
static void check_markup(const char *loc, const char *section, const char *name, const char *value)
{
    bool markup = (strcmp(section, "scenario") == 0 && strcmp(name, "title") == 0) ||
                  ((strncmp(section, "caption.", 8) == 0 || strncmp(section, "annotation.", 11) == 0) &&
                   strcmp(name, "text") == 0);
    char why[200];
    if (markup && nt_markup_intended(value) && !nt_markup_check(value, why, sizeof why))
        nt_log(NT_LOG_WARN, "%s: %s.%s: not valid markup (%s): drawn as written", loc, section, name, why);
}

/* Applies section.key = value from `where` (the file, with `line` and `first` as for
 * record_origin; or the option, with line 0); on error fills err. */
static nt_result apply_key(nt_scenario *sc, const char *where, int line, int first, const char *section,
                           const char *name, const char *value, nt_error *err)
{
    char loc[NT_PATH_MAX + 32];
    if (line > 0)
        snprintf(loc, sizeof loc, "%s:%d", where, line);
    else
        snprintf(loc, sizeof loc, "%s", where);
    if (!section[0])
        return nt_error_set(err, NT_ERR_INPUT, "%s: %s: key outside any [section]", loc, name);
    if (!nt_key_section_known(section)) {
        int wheel;
        if (nt_key_leading_zero(section))
            return nt_error_set(err, NT_ERR_INPUT, "%s: [%s]: section numbers have no leading zeros", loc, section);
        if (strncmp(section, "wheel", 5) == 0 && !nt_key_wheel_index(section, &wheel))
            return nt_error_set(err, NT_ERR_INPUT, "%s: [%s]: unknown section (wheels are [wheel.1], [wheel.2], ...)",
                                loc, section);
        return nt_error_set(
            err, NT_ERR_INPUT,
            "%s: [%s]: unknown section (known: scenario, body, initial, wheel.N, damper, control, orbit, integrator, view, caption.N, camera.N, annotation.N)",
            loc, section);
    }
    const nt_key_spec *k = nt_key_find(section, name);
    if (!k) {
        char known[600];
        nt_key_list(section, known, sizeof known);
        return nt_error_set(err, NT_ERR_INPUT, "%s: %s.%s: unknown key (known in [%s]: %s)", loc, section, name,
                            section, known);
    }
    char full[NT_NAME_MAX];
    snprintf(full, sizeof full, "%s.%s", section, name);
    /* a duplicate is refused before its value is even parsed: both lines are the news */
    nt_result r = record_origin(sc, first, loc, full, line, where, err);
    if (r != NT_OK)
        return r;
    char why[400];
    if (!nt_key_apply(sc, section, k, value, why, sizeof why))
        return nt_error_set(err, NT_ERR_INPUT, "%s: %s.%s: %s", loc, section, name, why);
    note_section(sc, section);
    check_markup(loc, section, name, value);
    if (strcmp(full, "body.inertia") == 0 && !sc->record.shape_given)
        sc->physics.body.shape = NT_SHAPE_AUTO;
    return NT_OK;
}

typedef struct parse_ctx {
    nt_scenario *sc;
    const char *file;
    const char *cursor; /* reader position in the text */
    int line;           /* lines handed to inih so far */
    int too_long;       /* first line longer than inih's buffer, 0 if none */
    nt_error *err;
    bool failed;
    int first; /* the record's first entry of this parse */
} parse_ctx;

static char *reader(char *str, int num, void *stream)
{
    parse_ctx *ctx = stream;
    const char *p = ctx->cursor;
    if (!*p)
        return NULL;
    int n = 0;
    while (p[n] && p[n] != '\n' && n < num - 2)
        n++;
    bool whole = p[n] == '\n' || p[n] == 0;
    if (p[n] == '\n')
        n++;
    memcpy(str, p, (size_t)n);
    str[n] = 0;
    ctx->cursor = p + n;
    ctx->line++;
    if (!whole) {
        /* Hand inih the rest of the line as more lines would misnumber everything after it:
         * stop here instead. */
        if (!ctx->too_long)
            ctx->too_long = ctx->line;
        ctx->failed = true;
    }
    return str;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    parse_ctx *ctx = user;
    if (ctx->failed)
        return 0;
    if (!name) { /* new section (only when inih is built to report them) */
        return 1;
    }
    /* inih keeps the spaces of "[ body ]"; scan_sections reads it as [body], and so do we. */
    char trimmed[NT_NAME_MAX];
    while (isspace((unsigned char)*section))
        section++;
    size_t n = strlen(section);
    while (n > 0 && isspace((unsigned char)section[n - 1]))
        n--;
    if (n >= sizeof trimmed)
        n = sizeof trimmed - 1;
    memcpy(trimmed, section, n);
    trimmed[n] = 0;
    if (apply_key(ctx->sc, ctx->file, ctx->line, ctx->first, trimmed, name, value ? value : "", ctx->err) != NT_OK) {
        ctx->failed = true;
        return 0;
    }
    return 1;
}

/* Sections with no keys never reach the handler: find them ourselves, so `[damper]` alone
 * switches the damper on and `[nonsense]` alone is still an error. */
static nt_result scan_sections(nt_scenario *sc, const char *file, const char *text, int first, nt_error *err)
{
    int line = 0;
    const char *p = text;
    if ((unsigned char)p[0] == 0xEF && (unsigned char)p[1] == 0xBB && (unsigned char)p[2] == 0xBF)
        p += 3;
    while (*p) {
        line++;
        const char *end = strchr(p, '\n');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        const char *s = p;
        while (s < p + len && isspace((unsigned char)*s))
            s++;
        if (s < p + len && *s == '[') {
            const char *close = memchr(s, ']', (size_t)(p + len - s));
            if (close) {
                char name[NT_NAME_MAX];
                const char *a = s + 1, *b = close;
                while (a < b && isspace((unsigned char)*a))
                    a++;
                while (b > a && isspace((unsigned char)b[-1]))
                    b--;
                size_t n = (size_t)(b - a);
                if (n >= sizeof name)
                    n = sizeof name - 1;
                memcpy(name, a, n);
                name[n] = 0;
                if (nt_key_leading_zero(name))
                    return nt_error_set(err, NT_ERR_INPUT,
                                        "%s:%d: [%s]: section numbers have no leading zeros "
                                        "(one spelling for each: [wheel.1], [caption.2])",
                                        file, line, name);
                if (!nt_key_section_known(name))
                    return nt_error_set(
                        err, NT_ERR_INPUT,
                        "%s:%d: [%s]: unknown section (known: scenario, body, initial, wheel.N, damper, control, orbit, integrator, view, caption.N, camera.N, annotation.N)",
                        file, line, name);
                int wheel;
                if (nt_key_wheel_index(name, &wheel) && wheel > NT_MAX_WHEELS)
                    return nt_error_set(err, NT_ERR_INPUT, "%s:%d: [%s]: at most %d wheels", file, line, name,
                                        NT_MAX_WHEELS);
                if (nt_key_caption_index(name, &wheel) && wheel > NT_MAX_CAPTIONS)
                    return nt_error_set(err, NT_ERR_INPUT, "%s:%d: [%s]: at most %d captions", file, line, name,
                                        NT_MAX_CAPTIONS);
                if ((nt_key_camera_index(name, &wheel) && wheel > NT_MAX_CAMERA_KEYS) ||
                    (nt_key_annotation_index(name, &wheel) && wheel > NT_MAX_ANNOTATIONS))
                    return nt_error_set(err, NT_ERR_INPUT,
                                        "%s:%d: [%s]: at most %d camera keyframes and %d annotations", file, line, name,
                                        NT_MAX_CAMERA_KEYS, NT_MAX_ANNOTATIONS);
                char header[NT_NAME_MAX + 2], loc[NT_PATH_MAX + 16];
                snprintf(header, sizeof header, "[%s]", name);
                snprintf(loc, sizeof loc, "%s:%d", file, line);
                nt_result r = record_origin(sc, first, loc, header, line, "", err);
                if (r != NT_OK)
                    return r;
                note_section(sc, name);
                /* inih drops whatever follows the ']' without a word; only a comment may. */
                const char *rest = close + 1;
                while (rest < p + len && isspace((unsigned char)*rest))
                    rest++;
                if (rest < p + len && *rest != '#' && *rest != ';')
                    return nt_error_set(err, NT_ERR_INPUT, "%s:%d: [%s]: text after ']': %.*s", file, line, name,
                                        (int)(p + len - rest), rest);
            }
        }
        p = end ? end + 1 : p + len;
    }
    return NT_OK;
}

/* Debian's libinih exposes its options as process globals: set once, before the first parse
 * (pthread_once orders those writes before every parse's reads), never written again, so
 * parses on several threads at once share only constant settings. '#' and ';' start comments
 * anywhere (docs/interface.md), no multi-line values (an indented line is a key of its own),
 * long lines. */
static void set_inih_options(void)
{
    static char comment_prefixes[] = ";#";
    ini_allow_multiline = false;
    ini_allow_inline_comments = true;
    ini_inline_comment_prefixes = comment_prefixes;
    ini_start_comment_prefixes = comment_prefixes;
    ini_allow_bom = true;
    ini_use_stack = false;
    ini_allow_realloc = true;
    /* Debian builds it with a 200-byte line buffer (INI_MAX_LINE, INI_INITIAL_ALLOC) and grows
     * it only by handing the reader the rest of a long line; start at the full size, so every
     * line up to the limit reaches our reader whole and one longer is found there. */
    ini_max_line = NT_SCENARIO_MAX_LINE + 2;
    ini_initial_alloc = NT_SCENARIO_MAX_LINE + 2;
    ini_stop_on_first_error = true;
    ini_allow_no_value = false;
}

nt_result nt_scenario_parse(nt_scenario *sc, const char *file, const char *text, nt_error *err)
{
    if (!sc || !file || !text)
        return nt_error_set(err, NT_ERR_INPUT, "nt_scenario_parse: %s is NULL", !sc ? "sc" : !file ? "file" : "text");
    static pthread_once_t inih_once = PTHREAD_ONCE_INIT;
    pthread_once(&inih_once, set_inih_options);

    snprintf(sc->record.file, sizeof sc->record.file, "%s", file);
    int first = sc->record.key_count;
    nt_result r = scan_sections(sc, file, text, first, err);
    if (r != NT_OK)
        return r;
    parse_ctx ctx = { .sc = sc, .file = file, .cursor = text, .err = err, .first = first };
    int rc = ini_parse_stream(reader, &ctx, handler, &ctx);
    if (ctx.too_long)
        return nt_error_set(err, NT_ERR_INPUT, "%s:%d: line longer than %d characters (bytes; the limit of one line)",
                            file, ctx.too_long, NT_SCENARIO_MAX_LINE);
    if (ctx.failed)
        return NT_ERR_INPUT;
    if (rc > 0)
        return nt_error_set(err, NT_ERR_INPUT, "%s:%d: syntax error: expected [section], key = value or a comment",
                            file, rc);
    if (rc < 0)
        return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory while parsing", file);
    return NT_OK;
}

/* Reads a whole file; NT_ERR_INPUT with the reason when it cannot. The size limit is checked
 * on the bytes read, so it holds for pipes and files that grow as well as for regular files. */
static nt_result read_file(const char *path, char **text, nt_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot open: %s", path, strerror(errno));
    size_t cap = 4096, len = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t n = fread(buf + len, 1, cap - len - 1, f);
        len += n;
        if (len > NT_SCENARIO_MAX_BYTES) {
            free(buf);
            fclose(f);
            return nt_error_set(err, NT_ERR_INPUT, "%s: larger than %d MiB: not a scenario file", path,
                                (int)(NT_SCENARIO_MAX_BYTES >> 20));
        }
        if (len < cap - 1)
            break;
        /* Grow to at most one byte past the limit: enough to see that a file exceeds it. */
        size_t grown_cap = cap * 2 > NT_SCENARIO_MAX_BYTES + 2 ? NT_SCENARIO_MAX_BYTES + 2 : cap * 2;
        char *grown = realloc(buf, grown_cap);
        if (!grown)
            free(buf);
        buf = grown;
        cap = grown_cap;
    }
    int saved = errno;
    bool bad = ferror(f);
    fclose(f);
    if (!buf)
        return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", path);
    if (bad) {
        free(buf);
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot read: %s", path, strerror(saved ? saved : EIO));
    }
    buf[len] = 0;
    size_t nul = strlen(buf);
    if (nul != len) {
        int line = 1;
        for (size_t i = 0; i < nul; i++)
            line += buf[i] == '\n';
        free(buf);
        return nt_error_set(err, NT_ERR_INPUT, "%s:%d: a NUL byte (at byte %zu): not a text scenario file", path, line,
                            nul + 1);
    }
    *text = buf;
    return NT_OK;
}

static void set_name_from_path(nt_scenario *sc, const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t n = strcspn(base, ".");
    if (n == 0)
        n = strlen(base);
    if (n >= sizeof sc->name)
        n = sizeof sc->name - 1;
    memcpy(sc->name, base, n);
    sc->name[n] = 0;
}

nt_result nt_scenario_load(nt_scenario *sc, const char *path_or_preset, nt_error *err)
{
    if (!sc || !path_or_preset)
        return nt_error_set(err, NT_ERR_INPUT, "nt_scenario_load: %s is NULL", !sc ? "sc" : "path_or_preset");
    nt_scenario_default(sc);
    FILE *probe = fopen(path_or_preset, "rb");
    if (probe) {
        fclose(probe);
        char *text = NULL;
        nt_result r = read_file(path_or_preset, &text, err);
        if (r != NT_OK)
            return r;
        set_name_from_path(sc, path_or_preset);
        r = nt_scenario_parse(sc, path_or_preset, text, err);
        free(text);
        return r;
    }
    const nt_preset *p = nt_preset_find(path_or_preset);
    if (p) {
        char file[NT_PATH_MAX];
        snprintf(file, sizeof file, "examples/%s.ini", p->name);
        nt_result r = nt_scenario_parse(sc, file, p->text, err);
        snprintf(sc->name, sizeof sc->name, "%s", p->name);
        return r;
    }
    if (strchr(path_or_preset, '/') || strchr(path_or_preset, '.'))
        return nt_error_set(err, NT_ERR_INPUT, "%s: cannot open: %s", path_or_preset, strerror(ENOENT));
    return nt_error_set(err, NT_ERR_INPUT, "%s: no such scenario file or preset (`nutate presets` lists the presets)",
                        path_or_preset);
}

nt_result nt_scenario_set(nt_scenario *sc, const char *assignment, nt_error *err)
{
    return nt_scenario_set_option(sc, "--set", assignment, err);
}

nt_result nt_scenario_set_option(nt_scenario *sc, const char *option, const char *assignment, nt_error *err)
{
    if (!sc || !option || !assignment)
        return nt_error_set(err, NT_ERR_INPUT, "%s: no scenario or no assignment (NULL)", option ? option : "--set");
    if (strlen(option) >= sizeof sc->record.keys[0].option)
        return nt_error_set(err, NT_ERR_INPUT, "%s: an option name of at most %zu bytes", option,
                            sizeof sc->record.keys[0].option - 1);
    const char *eq = strchr(assignment, '=');
    const char *dot = eq ? memchr(assignment, '.', (size_t)(eq - assignment)) : NULL;
    if (!eq || !dot)
        return nt_error_set(err, NT_ERR_INPUT, "%s: expected SECTION.KEY=VALUE (got '%s')", option, assignment);
    /* The section is everything before the last dot of the name, so wheel.2.mass works. */
    const char *last = dot;
    for (const char *p = dot; p < eq; p++)
        if (*p == '.')
            last = p;
    char section[NT_NAME_MAX], name[NT_NAME_MAX];
    size_t ls = (size_t)(last - assignment), ln = (size_t)(eq - last - 1);
    if (ls >= sizeof section || ln >= sizeof name)
        return nt_error_set(err, NT_ERR_INPUT, "%s: the key name (%zu characters before '=') is longer than %d", option,
                            (size_t)(eq - assignment), NT_NAME_MAX - 1);
    memcpy(section, assignment, ls);
    section[ls] = 0;
    memcpy(name, last + 1, ln);
    while (ln > 0 && isspace((unsigned char)name[ln - 1]))
        ln--;
    name[ln] = 0;
    /* The value as given, spaces around it trimmed; any length: the key's own rule says what
     * is too long (a title's 255 bytes), so the message names the key and the reason. */
    const char *v = eq + 1;
    while (isspace((unsigned char)*v))
        v++;
    size_t vl = strlen(v);
    while (vl > 0 && isspace((unsigned char)v[vl - 1]))
        vl--;
    char *value = malloc(vl + 1);
    if (!value)
        return nt_error_set(err, NT_ERR_NOMEM, "%s: out of memory", option);
    memcpy(value, v, vl);
    value[vl] = 0;
    nt_result r = apply_key(sc, option, 0, -1, section, name, value, err);
    free(value);
    return r;
}
