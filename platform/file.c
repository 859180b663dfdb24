#include "sf_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

bool sf_file_read(const char *path, char **out, size_t *size, sf_error *err)
{
    FILE *file = fopen(path, "rb");
    if (!file)
        return sf_error_set(err, "%s: cannot open: %s", path, strerror(errno));
    char *data = NULL;
    size_t used = 0, capacity = 0;
    for (;;) {
        if (used + 4096 + 1 > capacity) {
            capacity = capacity ? capacity * 2 : 65536;
            char *grown = realloc(data, capacity);
            if (!grown) {
                free(data);
                fclose(file);
                return sf_error_set(err, "%s: out of memory", path);
            }
            data = grown;
        }
        size_t got = fread(data + used, 1, capacity - used - 1, file);
        used += got;
        if (got == 0)
            break;
    }
    bool failed = ferror(file);
    fclose(file);
    if (failed) {
        free(data);
        return sf_error_set(err, "%s: read error", path);
    }
    data[used] = '\0';
    *out = data;
    if (size)
        *size = used;
    return true;
}

bool sf_file_temp_path(const char *final_path, char *out, size_t out_size,
                       sf_error *err)
{
    static unsigned counter;
    const char *slash = strrchr(final_path, '/');
    const char *name = slash ? slash + 1 : final_path;
    int dir_length = (int)(name - final_path);
    const char *dot = strrchr(name, '.');
    const char *extension = dot && dot != name ? dot : "";
    int stem_length = (int)(strlen(name) - strlen(extension));
    int written = snprintf(out, out_size, "%.*s.%.*s.tmp-%ld-%u%s", dir_length,
                           final_path, stem_length, name, (long)getpid(),
                           counter++, extension);
    if (written < 0 || (size_t)written >= out_size)
        return sf_error_set(err, "%s: path too long", final_path);
    return true;
}

bool sf_file_commit(const char *temp_path, const char *final_path, sf_error *err)
{
    /* Libraries (OIIO) write through their own handles: flush the data to
     * disk before the rename makes it the target, so a crash cannot leave a
     * renamed but empty file. */
    int fd = open(temp_path, O_RDONLY);
    if (fd >= 0) {
        fsync(fd);
        close(fd);
    }
    if (rename(temp_path, final_path) != 0) {
        int saved = errno;
        unlink(temp_path);
        return sf_error_set(err, "%s: cannot write: %s", final_path,
                            strerror(saved));
    }
    return true;
}

void sf_file_discard(const char *temp_path)
{
    unlink(temp_path);
}

bool sf_file_write_atomic(const char *path, const void *data, size_t size,
                          sf_error *err)
{
    char temp[4096];
    if (!sf_file_temp_path(path, temp, sizeof temp, err))
        return false;
    int fd = open(temp, O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0)
        return sf_error_set(err, "%s: cannot write: %s", path, strerror(errno));
    const char *bytes = data;
    size_t done = 0;
    while (done < size) {
        ssize_t wrote = write(fd, bytes + done, size - done);
        if (wrote < 0) {
            int saved = errno;
            close(fd);
            unlink(temp);
            return sf_error_set(err, "%s: cannot write: %s", path, strerror(saved));
        }
        done += (size_t)wrote;
    }
    if (close(fd) != 0) {
        int saved = errno;
        unlink(temp);
        return sf_error_set(err, "%s: cannot write: %s", path, strerror(saved));
    }
    return sf_file_commit(temp, path, err);
}

void sf_file_dirname(const char *path, char *out, size_t out_size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(out, out_size, ".");
    else if (slash == path)
        snprintf(out, out_size, "/");
    else
        snprintf(out, out_size, "%.*s", (int)(slash - path), path);
}

void sf_file_join(const char *dir, const char *relative, char *out,
                  size_t out_size)
{
    if (relative[0] == '/' || !dir[0] || strcmp(dir, ".") == 0)
        snprintf(out, out_size, "%s", relative);
    else
        snprintf(out, out_size, "%s/%s", dir, relative);
}

bool sf_file_relative(const char *path, const char *folder, char *out, size_t out_size)
{
    char from[PATH_MAX], to[PATH_MAX];
    if (!realpath(folder, from) || !realpath(path, to))
        return false;
    /* The longest shared prefix that ends at a component boundary of both. */
    size_t common = 0;
    for (size_t i = 0;; i++) {
        bool from_ends = from[i] == '\0' || from[i] == '/';
        bool to_ends = to[i] == '\0' || to[i] == '/';
        if (from_ends && to_ends)
            common = i;
        if (from[i] != to[i] || from[i] == '\0')
            break;
    }
    if (common == 0)
        return snprintf(out, out_size, "%s", to) < (int)out_size;
    size_t used = 0;
    for (const char *c = from + common; *c; c++)
        if (*c == '/')
            used += (size_t)snprintf(out + used, used < out_size ? out_size - used : 0, "../");
    used += (size_t)snprintf(out + used, used < out_size ? out_size - used : 0, "%s",
                             to + common + 1);
    return used < out_size;
}

bool sf_file_same(const char *a, const char *b)
{
    struct stat x, y;
    return stat(a, &x) == 0 && stat(b, &y) == 0 && x.st_dev == y.st_dev && x.st_ino == y.st_ino;
}

/* mkdir -p of the output's folder, so `--out out/x.png` works from a clean
 * checkout. */
bool sf_file_make_parent_folders(const char *path, sf_error *err)
{
    char folder[4096];
    sf_file_dirname(path, folder, sizeof folder);
    for (char *slash = folder + 1;; slash++) {
        char saved = *slash;
        if (saved != '/' && saved != '\0')
            continue;
        *slash = '\0';
        if (mkdir(folder, 0755) != 0 && errno != EEXIST)
            return sf_error_set(err, "%s: cannot create folder %s: %s", path, folder,
                                strerror(errno));
        *slash = saved;
        if (!saved)
            return true;
    }
}
