/* The library's version (include/skinforge.h). */
#include "skinforge.h"

#define SF_STRING(x) #x
#define SF_VERSION_STRING(a, b, c) SF_STRING(a) "." SF_STRING(b) "." SF_STRING(c)

const char *sf_version(void)
{
    return SF_VERSION_STRING(SF_VERSION_MAJOR, SF_VERSION_MINOR, SF_VERSION_PATCH);
}

int sf_version_number(void)
{
    return SF_VERSION_NUMBER;
}
