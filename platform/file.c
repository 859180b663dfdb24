#include "sf_file.h"
#include "sf_fd.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* --- Inputs ---------------------------------------------------------------------- */

/* Per kind: the words a failed open starts with (as each reader said it
 * before the check came first), what the limit is for, and the limit. */
static const struct {
    const char *cannot;
    const char *limit_for;
    long long limit;
} input_kinds[] = {
    [SF_INPUT_TEXT] = {"cannot open", "presets, scenes and scripts", 16ll << 20},
    [SF_INPUT_IMAGE] = {"cannot read image", "images", 2ll << 30},
    [SF_INPUT_MESH] = {"cannot load mesh", "mesh files", 2ll << 30},
};

static const char *file_type_name(mode_t mode)
{
    if (S_ISDIR(mode))
        return "a directory";
    if (S_ISFIFO(mode))
        return "a FIFO";
    if (S_ISSOCK(mode))
        return "a socket";
    return "a device";
}

static bool check_input(const char *path, sf_input_kind kind, const struct stat *info,
                        sf_error *err)
{
    if (!S_ISREG(info->st_mode))
        return sf_error_set(err, "%s: not a regular file (%s)", path,
                            file_type_name(info->st_mode));
    long long limit = input_kinds[kind].limit;
    if (info->st_size > limit)
        return sf_error_set(err, "%s: too large: %.1f MiB (the limit for %s is %lld MiB)",
                            path, (double)info->st_size / (1 << 20),
                            input_kinds[kind].limit_for, limit >> 20);
    return true;
}

/* The reader's own words and the system's reason, from errno. */
static bool cannot(const char *path, sf_input_kind kind, sf_error *err)
{
    return sf_error_set(err, "%s: %s: %s", path, input_kinds[kind].cannot, strerror(errno));
}

int sf_file_open_input(const char *path, sf_input_kind kind, long long *size,
                       sf_error *err)
{
    /* stat first: a FIFO or a device is refused without being opened at
     * all (opening a tape drive or a serial line has effects of its own). */
    struct stat named, opened;
    if (stat(path, &named) != 0 ? !cannot(path, kind, err)
                                : !check_input(path, kind, &named, err))
        return -1;
    /* O_NONBLOCK: were a FIFO swapped in since the stat, open would wait
     * for a writer; fstat then sees what was really opened. */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        cannot(path, kind, err);
        return -1;
    }
    bool ok = fstat(fd, &opened) == 0 ? check_input(path, kind, &opened, err)
                                      : cannot(path, kind, err);
    if (ok && fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK) != 0)
        ok = cannot(path, kind, err);
    if (!ok) {
        close(fd);
        return -1;
    }
    if (size)
        *size = (long long)opened.st_size;
    return fd;
}

FILE *sf_file_open_input_stream(const char *path, sf_input_kind kind, sf_error *err)
{
    int fd = sf_file_open_input(path, kind, NULL, err);
    if (fd < 0)
        return NULL;
    FILE *file = fdopen(fd, "rb");
    if (!file) {
        cannot(path, kind, err);
        close(fd);
    }
    return file;
}

bool sf_file_read(const char *path, char **out, size_t *size, sf_error *err)
{
    long long expected;
    int fd = sf_file_open_input(path, SF_INPUT_TEXT, &expected, err);
    if (fd < 0)
        return false;
    /* Read to the end, not to the size fstat gave: some files report 0
     * (/proc) and others grow meanwhile. The limit still holds. */
    size_t limit = (size_t)input_kinds[SF_INPUT_TEXT].limit;
    size_t used = 0, capacity = (size_t)expected + 4096;
    char *data = NULL;
    int failure = 0;
    while (!failure && used <= limit) {
        if (!data || used == capacity) {
            capacity = data ? 2 * capacity : capacity;
            char *grown = realloc(data, capacity + 1);
            if (!grown) {
                failure = ENOMEM;
                break;
            }
            data = grown;
        }
        ssize_t got = read(fd, data + used, capacity - used);
        if (got == 0)
            break;
        if (got > 0)
            used += (size_t)got;
        else if (errno != EINTR)
            failure = errno;
    }
    close(fd);
    if (failure || used > limit) {
        free(data);
        if (failure)
            return sf_error_set(err, "%s: cannot read: %s", path, strerror(failure));
        return sf_error_set(err, "%s: too large: over %zu MiB (the limit for %s)", path,
                            limit >> 20, input_kinds[SF_INPUT_TEXT].limit_for);
    }
    data[used] = '\0';
    *out = data;
    if (size)
        *size = used;
    return true;
}

/* --- Writes in flight -----------------------------------------------------------
 *
 * Every temporary file or folder a write has made and not yet renamed or
 * removed, so that a signal can remove them (sf_file_install_cleanup_handlers).
 * A handler may not allocate or lock, so this is a fixed table: a slot's path
 * is copied in before its state says it is in flight, and the handler reads
 * only the slots that say so. */

enum { MAX_IN_FLIGHT = 64 };
enum { SLOT_FREE, SLOT_CLAIMED, SLOT_IN_FLIGHT };
static char in_flight[MAX_IN_FLIGHT][PATH_MAX];
static atomic_int slot_state[MAX_IN_FLIGHT];

/* Set between sf_file_hold_signals and sf_file_release_signals; a signal that
 * comes then is kept in pending_signal and handled at the release. */
static volatile sig_atomic_t holding, pending_signal;

static bool track(const char *path, sf_error *err)
{
    if (strlen(path) >= PATH_MAX)
        return sf_error_set(err, "%s: path too long", path);
    for (int i = 0; i < MAX_IN_FLIGHT; i++) {
        int free_slot = SLOT_FREE;
        if (atomic_compare_exchange_strong(&slot_state[i], &free_slot, SLOT_CLAIMED)) {
            strcpy(in_flight[i], path);
            atomic_store(&slot_state[i], SLOT_IN_FLIGHT);
            return true;
        }
    }
    return sf_error_set(err, "%s: cannot write: more than %d files are being written at once",
                        path, MAX_IN_FLIGHT);
}

static void untrack(const char *path)
{
    for (int i = 0; i < MAX_IN_FLIGHT; i++)
        if (atomic_load(&slot_state[i]) == SLOT_IN_FLIGHT && strcmp(in_flight[i], path) == 0) {
            atomic_store(&slot_state[i], SLOT_FREE);
            return;
        }
}

/* Only unlink, rmdir, signal and raise: all async-signal-safe. Files first,
 * so that a temporary folder is empty when its turn comes. */
static void remove_in_flight(int number)
{
    if (holding) {
        pending_signal = number;
        return;
    }
    for (int i = 0; i < MAX_IN_FLIGHT; i++)
        if (atomic_load(&slot_state[i]) == SLOT_IN_FLIGHT)
            unlink(in_flight[i]);
    for (int i = 0; i < MAX_IN_FLIGHT; i++)
        if (atomic_load(&slot_state[i]) == SLOT_IN_FLIGHT)
            rmdir(in_flight[i]);
    /* The default action now, so the exit status says which signal (128 + N). */
    signal(number, SIG_DFL);
    raise(number);
}

void sf_file_install_cleanup_handlers(void)
{
    static const int numbers[] = {SIGINT, SIGTERM, SIGHUP};
    /* SA_RESTART: a signal held for later must not fail the reads and
     * writes it interrupts. */
    struct sigaction action = {.sa_handler = remove_in_flight, .sa_flags = SA_RESTART};
    sigemptyset(&action.sa_mask);
    for (size_t i = 0; i < sizeof numbers / sizeof numbers[0]; i++)
        sigaddset(&action.sa_mask, numbers[i]);
    for (size_t i = 0; i < sizeof numbers / sizeof numbers[0]; i++) {
        /* An ignored signal stays ignored: under nohup, SIGHUP must not
         * become a way to die. */
        struct sigaction old;
        if (sigaction(numbers[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
            sigaction(numbers[i], &action, NULL);
    }
}

void sf_file_hold_signals(void)
{
    holding = 1;
}

void sf_file_release_signals(void)
{
    holding = 0;
    if (pending_signal)
        raise(pending_signal);
}

/* --- Temporaries ------------------------------------------------------------------ */

bool sf_file_temp_path(const char *final_path, char *out, size_t out_size,
                       sf_error *err)
{
    static atomic_uint counter;
    const char *slash = strrchr(final_path, '/');
    const char *name = slash ? slash + 1 : final_path;
    int dir_length = (int)(name - final_path);
    const char *dot = strrchr(name, '.');
    const char *extension = dot && dot != name ? dot : "";
    int stem_length = (int)(strlen(name) - strlen(extension));
    int written = snprintf(out, out_size, "%.*s.%.*s.tmp-%ld-%u%s", dir_length,
                           final_path, stem_length, name, (long)getpid(),
                           atomic_fetch_add(&counter, 1), extension);
    if (written < 0 || (size_t)written >= out_size)
        return sf_error_set(err, "%s: path too long", final_path);
    return track(out, err);
}

bool sf_file_temp_folder(const char *final_folder, char *out, size_t out_size,
                         sf_error *err)
{
    if (!sf_file_temp_path(final_folder, out, out_size, err))
        return false;
    if (mkdir(out, 0755) != 0) {
        int saved = errno;
        untrack(out);
        return sf_error_set(err, "%s: cannot write: %s", final_folder, strerror(saved));
    }
    return true;
}

bool sf_file_commit(const char *temp_path, const char *final_path, sf_error *err)
{
    if (rename(temp_path, final_path) != 0) {
        int saved = errno;
        sf_file_discard(temp_path);
        return sf_error_set(err, "%s: cannot write: %s", final_path,
                            strerror(saved));
    }
    untrack(temp_path);
    return true;
}

void sf_file_discard(const char *temp_path)
{
    remove(temp_path);
    untrack(temp_path);
}

int sf_fd_write_all(int fd, const void *data, size_t size)
{
    const char *bytes = data;
    for (size_t done = 0; done < size;) {
        ssize_t wrote = write(fd, bytes + done, size - done);
        if (wrote > 0)
            done += (size_t)wrote;
        else if (wrote == 0 || errno != EINTR)
            return wrote == 0 ? EIO : errno;
    }
    return 0;
}

bool sf_file_write_temporary(const char *temp_path, const char *final_path, const void *data,
                             size_t size, sf_error *err)
{
    int fd = open(temp_path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        int saved = errno;
        untrack(temp_path);
        return sf_error_set(err, "%s: cannot write: %s", final_path, strerror(saved));
    }
    int failure = sf_fd_write_all(fd, data, size);
    /* On disk before the rename makes it the target: a full disk can
     * also show only here (delayed allocation, network file systems). */
    if (!failure && fsync(fd) != 0)
        failure = errno;
    if (close(fd) != 0 && !failure)
        failure = errno;
    if (failure) {
        sf_file_discard(temp_path);
        return sf_error_set(err, "%s: cannot write: %s", final_path, strerror(failure));
    }
    return true;
}

bool sf_file_write_atomic(const char *path, const void *data, size_t size,
                          sf_error *err)
{
    char temp[PATH_MAX];
    return sf_file_temp_path(path, temp, sizeof temp, err) &&
           sf_file_write_temporary(temp, path, data, size, err) &&
           sf_file_commit(temp, path, err);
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
