/* A program that links libskinforge.a statically (tests/test_install.sh)
 * and has its own glad: the names below are glad's, which the library
 * holds too, made local inside it, so they do not collide. */
#include <skinforge.h>

#include <stdio.h>

void *glad_glClear = NULL;
int gladLoadGL(void *load)
{
    (void)load;
    return 0;
}

int main(void)
{
    sf_error err = {0};
    sf_error_set(&err, "static %s", sf_version());
    printf("%s\n", err.message);
    return sf_version_number() == SF_VERSION_NUMBER && gladLoadGL(NULL) == 0 && !glad_glClear
               ? 0
               : 1;
}
