/* Whole writes to a file descriptor, for the writers that hold one
 * (platform/file.c's temporaries, renderer/mesh_import.c's pipe from the
 * child that reads a mesh). Internal. */
#ifndef SF_FD_H
#define SF_FD_H

#include <stddef.h>

/* Writes all `size` bytes, again after EINTR and short writes: 0, or the
 * errno that stopped it (EIO for a write that wrote nothing). */
int sf_fd_write_all(int fd, const void *data, size_t size);

#endif
