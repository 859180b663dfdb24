/* sf_file_watch: tells when a file was saved (Linux inotify), without
 * blocking, so the preview can poll it once a frame.
 *
 * The folder is watched, not the file: editors save by writing a new file
 * and renaming it over the old one, which replaces the inode a file watch
 * would follow. A write closed or a rename onto the name counts as a save
 * (a file just created is not one yet: its content is still coming). */
#ifndef SF_FILE_WATCH_H
#define SF_FILE_WATCH_H

#include "sf_error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct sf_file_watch {
    int descriptor;           /* the inotify instance; -1 when closed */
    char name[256];           /* the file's name within its folder */
} sf_file_watch;

bool sf_file_watch_open(sf_file_watch *watch, const char *path, sf_error *err);
/* True when the file was saved since the last call (events are drained). */
bool sf_file_watch_saved(sf_file_watch *watch);
void sf_file_watch_close(sf_file_watch *watch);

#ifdef __cplusplus
}
#endif
#endif
