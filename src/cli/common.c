/* nutate — options and scenario loading shared by the verbs. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/cli.h"
#include "nutate/atomic_file.h"

/* Prints a message that quotes the command line the way the library's messages quote input:
 * control characters as \xNN, cut visibly with "…" (nt_text_escape). */
static void say_escaped(const char *fmt, va_list ap)
{
    char full[4096], shown[NT_ERROR_MESSAGE_MAX];
    vsnprintf(full, sizeof full, fmt, ap);
    nt_text_escape(shown, sizeof shown, full);
    fputs(shown, stderr);
}

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
static void
say(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    say_escaped(fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

int nt_cli_usage_error(const char *verb, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "nutate %s: ", verb);
    say_escaped(fmt, ap);
    fprintf(stderr, "\n(see `nutate %s --help`)\n", verb);
    va_end(ap);
    return 2;
}

int nt_cli_check_output(const char *path)
{
    static nt_output_target t; /* 8 KiB: not on the stack */
    nt_error err = { 0 };
    if (nt_output_target_resolve(path, &t, &err) != NT_OK)
        return nt_cli_fail(&err);
    return 0;
}

void nt_cli_warn(const char *verb, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "nutate %s: warning: ", verb);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

int nt_cli_exit_code(nt_result r)
{
    if (r == NT_OK)
        return 0;
    if (r == NT_ERR_INPUT)
        return 2;
    if (r == NT_ERR_INTERRUPTED)
        return 130; /* as after SIGINT; a verb that knows the signal returns 128 + its number */
    return 3;
}

int nt_cli_fail(const nt_error *err)
{
    if (err->code != NT_ERR_INPUT && nt_cli_pipe_closed())
        return NT_CLI_EXIT_PIPE; /* the reader has what it wanted (`| head`): quietly */
    fprintf(stderr, "nutate: %s\n", err->message[0] ? err->message : nt_result_string(err->code));
    return nt_cli_exit_code(err->code);
}

const char *nt_cli_option_split(const char *arg, char *name, size_t size)
{
    const char *eq = strncmp(arg, "--", 2) == 0 ? strchr(arg, '=') : NULL;
    size_t n = eq ? (size_t)(eq - arg) : strlen(arg);
    n = n < size ? n : size - 1;
    memcpy(name, arg, n);
    name[n] = 0;
    return eq ? eq + 1 : NULL;
}

/* Value of an option given as "--name VALUE" or "--name=VALUE"; NULL when argv[*i] is not it. */
static const char *option_value(const char *name, int argc, char **argv, int *i, bool *missing)
{
    const char *a = argv[*i];
    size_t n = strlen(name);
    *missing = false;
    if (strncmp(a, name, n) != 0)
        return NULL;
    if (a[n] == '=')
        return a + n + 1;
    if (a[n] != 0)
        return NULL;
    if (*i + 1 >= argc) {
        *missing = true;
        return NULL;
    }
    (*i)++;
    return argv[*i];
}

int nt_cli_common_arg(nt_cli_common *c, int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    bool missing = false;
    const char *v;
    if (c->operands_only)
        goto operand;
    if (strcmp(a, "--") == 0) {
        c->operands_only = true;
        return 1;
    }
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
        c->help = true;
        return 1;
    }
    if (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0) {
        c->quiet = true;
        return 1;
    }
    if (strcmp(a, "--no-limits") == 0) {
        c->no_limits = true;
        return 1;
    }
    if ((v = option_value("-o", argc, argv, i, &missing)) || missing ||
        (v = option_value("--output", argc, argv, i, &missing)) || missing) {
        if (missing) {
            say("nutate: %s: needs a file name", a);
            return -1;
        }
        c->output = v;
        return 1;
    }
    if ((v = option_value("--set", argc, argv, i, &missing)) || missing) {
        if (missing) {
            fprintf(stderr, "nutate: --set: needs SECTION.KEY=VALUE\n");
            return -1;
        }
        if (c->set_count == NT_CLI_MAX_SETS) {
            fprintf(stderr, "nutate: --set: at most %d overrides\n", NT_CLI_MAX_SETS);
            return -1;
        }
        c->sets[c->set_count++] = v;
        return 1;
    }
    static const char *const int_opts[] = { "--width", "--height", "--fps" };
    for (int k = 0; k < 3; k++) {
        if ((v = option_value(int_opts[k], argc, argv, i, &missing)) || missing) {
            int n;
            if (missing || !nt_parse_int(v, &n) || n < 1 || n > (k == 2 ? 240 : 8192)) {
                say("nutate: %s: needs a whole number in 1..%d%s%s%s", int_opts[k], k == 2 ? 240 : 8192,
                    missing ? "" : " (got '", missing ? "" : v, missing ? "" : "')");
                return -1;
            }
            if (k == 0)
                c->width = n;
            else if (k == 1)
                c->height = n;
            else
                c->fps = n;
            return 1;
        }
    }
    if ((v = option_value("--duration", argc, argv, i, &missing)) || missing) {
        double d;
        if (missing || !nt_parse_double(v, &d) || !(d > 0.0)) {
            say("nutate: --duration: needs a positive number of seconds%s%s%s", missing ? "" : " (got '",
                missing ? "" : v, missing ? "" : "')");
            return -1;
        }
        c->duration = d;
        return 1;
    }
    if (a[0] == '-' && a[1] != 0)
        return 0;
operand:
    if (c->scenario_count == NT_CLI_MAX_SCENARIOS) {
        fprintf(stderr, "nutate: at most %d scenarios\n", NT_CLI_MAX_SCENARIOS);
        return -1;
    }
    c->scenarios[c->scenario_count++] = a;
    return 1;
}

nt_study_def nt_cli_study_def(const nt_cli_common *c, const char *default_name)
{
    nt_study_def def = nt_study_def_default();
    def.scenarios = c->scenarios;
    def.scenario_count = c->scenario_count;
    if (default_name)
        def.default_scenario = default_name;
    def.sets = c->sets;
    def.set_count = c->set_count;
    def.duration = c->duration;
    return def;
}

int nt_cli_load_scenario(const nt_cli_common *c, const char *name_or_path, nt_scenario *dest)
{
    nt_study_def def = nt_cli_study_def(c, NULL);
    nt_error err = { 0 };
    return nt_study_load_scenario(&def, name_or_path, dest, &err) == NT_OK ? 0 : nt_cli_fail(&err);
}

int nt_cli_load_panes(const nt_cli_common *c, const char *const *names, int count, nt_scenario **panes, int *pane_count,
                      char *title, size_t title_size)
{
    nt_study_def def = nt_cli_study_def(c, NULL);
    def.scenarios = names;
    def.scenario_count = count;
    nt_error err = { 0 };
    if (nt_study_load_panes(&def, panes, pane_count, title, title_size, &err) != NT_OK)
        return nt_cli_fail(&err);
    return 0;
}

bool nt_cli_isatty_stderr(void)
{
    static int cached = -1;
    if (cached < 0)
        cached = isatty(2) ? 1 : 0;
    return cached == 1;
}
