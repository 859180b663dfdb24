/* The smallest client: the library's version against the headers'. */
#include <skinforge.h>

#include <stdio.h>

int main(void)
{
    printf("skinforge %s (headers %d.%d.%d)\n", sf_version(), SF_VERSION_MAJOR,
           SF_VERSION_MINOR, SF_VERSION_PATCH);
    return sf_version_number() / 100 == SF_VERSION_NUMBER / 100 ? 0 : 1;
}
