/* nutate — the driver of tests/test_null_args.sh: runs every call tests/null_args.py wrote, each
 * in a forked child (20 s at most), and reports a child that dies of a signal or hangs, and an
 * nt_result function that returns NT_OK with NULL in a pointer argument that may not be NULL. */
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

int nt_null_case_count(int f);
int nt_null_call(int f, int which, int *returns_result);
const char *nt_null_name(int f);
const char *nt_null_param(int f, int which);
int nt_null_may_be_ok(int f, int which);
int nt_null_function_count(void);

_Alignas(64) unsigned char nt_zero[1 << 20];
int nt_null_int; /* the integer arguments' value: 0, then 4 */

int main(void)
{
    int failed = 0, calls = 0, functions = 0;
    for (int f = 0; f < nt_null_function_count(); f++) {
        if (nt_null_case_count(f) > 0)
            functions++;
        for (int round = 0; round < 2; round++)
            for (int which = 0; which < nt_null_case_count(f); which++) {
                nt_null_int = round ? 4 : 0;
                calls++;
                fflush(stdout);
                pid_t pid = fork();
                if (pid < 0) {
                    perror("fork");
                    return 2;
                }
                if (pid == 0) {
                    alarm(20);
                    int devnull = open("/dev/null", O_WRONLY);
                    if (devnull >= 0) {
                        dup2(devnull, 1);
                        dup2(devnull, 2);
                    }
                    int returns_result = 0;
                    int r = nt_null_call(f, which, &returns_result);
                    _exit(!returns_result ? 2 : r == 0 ? 0 : 1);
                }
                int status = 0;
                waitpid(pid, &status, 0);
                char what[160];
                snprintf(what, sizeof what, "%s (integers %d)", nt_null_param(f, which), nt_null_int);
                if (WIFSIGNALED(status)) {
                    printf("FAILED: %s, NULL in %s: %s\n", nt_null_name(f), what,
                           WTERMSIG(status) == SIGALRM ? "hangs (20 s)" : strsignal(WTERMSIG(status)));
                    failed++;
                } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !nt_null_may_be_ok(f, which)) {
                    printf("FAILED: %s, NULL in %s: returns NT_OK\n", nt_null_name(f), what);
                    failed++;
                } else if (!WIFEXITED(status) || WEXITSTATUS(status) > 2) {
                    printf("FAILED: %s, NULL in %s: exit status %d\n", nt_null_name(f), what, WEXITSTATUS(status));
                    failed++;
                }
            }
    }
    printf("%s   %d functions with pointer arguments, %d calls with NULLs, %d failed\n", failed ? "FAILED:" : "ok",
           functions, calls, failed);
    return failed ? 1 : 0;
}
