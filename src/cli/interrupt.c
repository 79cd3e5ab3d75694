/* nutate — Ctrl-C and SIGTERM without a crash and without leftovers (docs/interface.md: "never a
 * crash or a signal"; "on any failure nothing is left at OUT").
 *
 * While no output is open there is nothing to clean up, so the handler ends the process at
 * once with the shell's code for the signal (128 + N: 130 for SIGINT). While a verb writes an
 * output (between nt_cli_output_begin and _end) a temporary file exists beside OUT: the handler
 * only records the signal, and the verb's loop, which polls nt_cli_interrupted() once a frame or
 * a row, unwinds through its ordinary failure path (which removes the temporary). The same flag
 * stops the library's integration (nt_sim_set_cancel): a run stuck in the integrator (a stiff
 * scenario, thousands of steps between two rows) returns NT_ERR_INTERRUPTED within one step, so
 * the verb's loop sees the signal as promptly as between rows. A pipe closed
 * by the reader (`nutate simulate -o - | head`) becomes a write error (EPIPE), not SIGPIPE. */
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include "cli/cli.h"
#include "nutate/atomic_file.h"
#include "nutate/sim.h"

static volatile sig_atomic_t g_signal;   /* the signal received, 0 if none */
static volatile sig_atomic_t g_writing;  /* > 0 while an output's temporary exists */

static bool signalled(void *user)
{
    (void)user;
    return g_signal != 0;
}

static void on_signal(int sig)
{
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
    struct sigaction sa = { 0 };
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART; /* no EINTR inside the encoder's or libpng's writes */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    signal(SIGPIPE, SIG_IGN);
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

int nt_cli_interrupted(void)
{
    return g_signal ? 128 + (int)g_signal : 0;
}

int nt_cli_interrupt_fail(const char *out)
{
    fprintf(stderr, "nutate: interrupted: %s not written\n", out ? out : "output");
    return nt_cli_interrupted();
}
