/* nutate — GSL's aborting error handler off, once per process (gsl_quiet.h says why). */
#include "gsl_quiet.h"

#include <gsl/gsl_errno.h>
#include <pthread.h>

static pthread_once_t g_once = PTHREAD_ONCE_INIT;

static void quiet(void)
{
    gsl_set_error_handler_off();
}

void nt_gsl_quiet(void)
{
    pthread_once(&g_once, quiet);
}
