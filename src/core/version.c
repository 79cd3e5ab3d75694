/* nutate — the library's version (include/nutate/version.h, generated at configure time). */
#include "nutate/version.h"

const char *nt_version(void)
{
    return NT_VERSION_STRING;
}
