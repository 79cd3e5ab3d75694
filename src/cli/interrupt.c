/* nutate — signals without a crash and without leftovers; docs/signals.md says what each does.
 * Stopping signals end the process at once while no output is open (128 + N); while a verb
 * writes one (between nt_cli_output_begin and _end) they are only recorded, and the verb's loop
 * (nt_cli_interrupted, once a frame or a row) and the integrator (nt_sim_set_cancel, within a
 * step) unwind through the failure path, which removes the temporaries. SIGXFSZ is ignored (the
 * write fails: EFBIG); SIGPIPE is recorded, the write fails (EPIPE), and nt_cli_fail makes the
 * failure a quiet 141. */
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include "cli/cli.h"
#include "nutate/atomic_file.h"
#include "nutate/sim.h"

static volatile sig_atomic_t g_signal;  /* the signal received, 0 if none */
static volatile sig_atomic_t g_writing; /* > 0 while an output's temporary exists */
static volatile sig_atomic_t g_pipe;    /* a SIGPIPE came: a reader closed its pipe */

static bool signalled(void *user)
{
    (void)user;
    return g_signal != 0;
}

static void on_signal(int sig)
{
    if (sig == SIGPIPE) {
        g_pipe = 1;
        return;
    }
    if (!g_signal)
        g_signal = sig;
    if (!g_writing)
        _exit(128 + sig);
}

/* Abandons a wait for a FIFO's reader (nutate/atomic_file.h) once a signal came. */
static bool signal_received(void)
{
    return g_signal != 0;
}

void nt_cli_interrupt_install(void)
{
    nt_output_set_cancel(signal_received);
    static const int stops[] = { SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGALRM, SIGUSR1, SIGUSR2, SIGPIPE };
    struct sigaction sa = { 0 }, old;
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t k = 0; k < sizeof stops / sizeof stops[0]; k++)
        sigaddset(&sa.sa_mask, stops[k]); /* one handler at a time: the first signal's code wins */
    sa.sa_flags = SA_RESTART;             /* no EINTR inside the encoder's or libpng's writes */
    for (size_t k = 0; k < sizeof stops / sizeof stops[0]; k++)
        if (stops[k] != SIGHUP || (sigaction(SIGHUP, NULL, &old) == 0 && old.sa_handler != SIG_IGN))
            sigaction(stops[k], &sa, NULL);
    signal(SIGXFSZ, SIG_IGN);
    nt_sim_set_cancel(signalled, NULL);
}

void nt_cli_output_begin(void)
{
    g_writing = g_writing + 1;
}

void nt_cli_output_end(void)
{
    if (g_writing > 0)
        g_writing = g_writing - 1;
}

bool nt_cli_pipe_closed(void)
{
    return g_pipe != 0;
}

int nt_cli_interrupted(void)
{
    return g_signal ? 128 + (int)g_signal : 0;
}

int nt_cli_interrupt_fail(const char *out)
{
    fprintf(stderr, "nutate: interrupted: %s not written\n", out ? out : "output");
    return nt_cli_interrupted();
}
