/* nutate — the work-size limits' one message (nutate/limits.h). */
#include "nutate/limits.h"

nt_result nt_limit_check(const char *what, long long value, long long limit, const char *unit, const char *advice,
                         nt_error *err)
{
    if (value <= limit)
        return NT_OK;
    what = what ? what : "value";
    unit = unit ? unit : "";
    advice = advice ? advice : "lower it";
    return nt_error_set(err, NT_ERR_INPUT, "%s: %lld %s is over the limit of %lld (%s, or --no-limits to go beyond)",
                        what, value, unit, limit, advice);
}
