/* Watching a file for saves through inotify (preview/sf_file_watch.h). */
#include "sf_file_watch.h"
#include "sf_file.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/inotify.h>
#include <unistd.h>

bool sf_file_watch_open(sf_file_watch *watch, const char *path, sf_error *err)
{
    char folder[4096];
    sf_file_dirname(path, folder, sizeof folder);
    const char *slash = strrchr(path, '/');
    snprintf(watch->name, sizeof watch->name, "%s", slash ? slash + 1 : path);
    watch->descriptor = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (watch->descriptor < 0)
        return sf_error_set(err, "%s: cannot watch for saves: %s", path, strerror(errno));
    if (inotify_add_watch(watch->descriptor, folder,
                          IN_CLOSE_WRITE | IN_MOVED_TO) < 0) {
        sf_error_set(err, "%s: cannot watch its folder %s: %s", path, folder, strerror(errno));
        sf_file_watch_close(watch);
        return false;
    }
    return true;
}

bool sf_file_watch_saved(sf_file_watch *watch)
{
    if (watch->descriptor < 0)
        return false;
    bool saved = false;
    _Alignas(struct inotify_event) char buffer[4096];
    ssize_t length;
    while ((length = read(watch->descriptor, buffer, sizeof buffer)) > 0) {
        for (char *at = buffer; at < buffer + length;) {
            const struct inotify_event *event = (const struct inotify_event *)at;
            if (event->len && strcmp(event->name, watch->name) == 0)
                saved = true;
            at += sizeof *event + event->len;
        }
    }
    return saved;
}

void sf_file_watch_close(sf_file_watch *watch)
{
    if (watch->descriptor >= 0)
        close(watch->descriptor);
    watch->descriptor = -1;
}
