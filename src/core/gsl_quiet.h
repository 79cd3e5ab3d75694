/* nutate — GSL reports, never aborts (the library never exits: result.h).
 *
 * GSL's default error handler prints and calls abort() on any error a GSL function detects
 * (a domain error in an elliptic integral, a failed allocation). The handler is one per
 * process, so the library cannot install it "for its own calls" only: every entry point that
 * calls GSL (src/sim/analytic_elliptic.c, src/sim/massprops.c) calls nt_gsl_quiet() first, which
 * switches the handler off once per process (pthread_once, so safe from several threads), and
 * then checks GSL's return codes and results itself. A program that wants GSL's aborts for its
 * own GSL calls may set its handler again after its first nutate call. */
#ifndef NUTATE_GSL_QUIET_H
#define NUTATE_GSL_QUIET_H

void nt_gsl_quiet(void);

#endif
