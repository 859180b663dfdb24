/* Writes that cannot lose data (platform/file.c, docs/reliability.md), on
 * the skinforge binary run as a child process:
 *  - a full disk, made with RLIMIT_FSIZE (and SIGXFSZ ignored, so write()
 *    fails with EFBIG): `render --out X.png`, `render --out X.exr` and
 *    `generate --out DIR` over an existing output and into a new one exit
 *    non-zero with one line naming the target and the reason, leave the
 *    old output byte-identical (or no output at all) and no temporary;
 *  - SIGTERM in the middle of writing a texture set, new or over an old
 *    one: the child dies of the signal, no temporary is left, and the set
 *    is the old one, absent, or whole; in-process, a temporary is removed
 *    by the handler, and a signal while held waits for the commit;
 *  - sf_preset_save under the same limit keeps the preset byte-identical. */
#include "sf_file.h"
#include "sf_generator.h"
#include "test_util.h"

#include <dirent.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static char tmp[4096]; /* this test's directory */
static char output[16384];

/* What SIGXFSZ would otherwise end: the child sees EFBIG, as on a full disk. */
static void limit_file_size(unsigned long bytes)
{
    struct rlimit limit = {bytes, bytes};
    signal(SIGXFSZ, SIG_IGN);
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0)
        _exit(125);
}

/* Starts skinforge with `arguments` (NULL-terminated), files limited to
 * limit bytes (0: no limit), its stdout and stderr into *from_child. */
static pid_t start(const char *const *arguments, rlim_t limit, int *from_child)
{
    return sf_test_start_cli(arguments, limit ? limit_file_size : NULL, limit, from_child);
}

/* What the child printed, into output; its wait status. */
static int finish(pid_t pid, int from_child)
{
    return sf_test_finish_cli(pid, from_child, output, sizeof output);
}

static int run(const char *const *arguments, rlim_t limit)
{
    int from_child;
    pid_t pid = start(arguments, limit, &from_child);
    return pid < 0 ? -1 : finish(pid, from_child);
}

static void run_ok(const char *const *arguments)
{
    int status = run(arguments, 0);
    CHECK_MSG(WIFEXITED(status) && WEXITSTATUS(status) == 0, "%s %s failed:\n%s",
              arguments[0], arguments[1], output);
}

static long long file_size(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0 ? (long long)info.st_size : -1;
}

static bool same_bytes(const char *a, const char *b)
{
    char *x = NULL, *y = NULL;
    size_t x_size = 0, y_size = 0;
    sf_error err = {0};
    bool same = sf_file_read(a, &x, &x_size, &err) && sf_file_read(b, &y, &y_size, &err) &&
                x_size == y_size && memcmp(x, y, x_size) == 0;
    free(x);
    free(y);
    return same;
}

static bool copy_file(const char *from, const char *to)
{
    char *bytes = NULL;
    size_t size = 0;
    sf_error err = {0};
    bool ok = sf_file_read(from, &bytes, &size, &err) &&
              sf_file_write_atomic(to, bytes, size, &err);
    CHECK_MSG(ok, "%s", err.message);
    free(bytes);
    return ok;
}

/* The files of a folder, by name (no subfolders). */
static int folder_files(const char *folder, char names[][256], int most)
{
    int count = 0;
    DIR *dir = opendir(folder);
    for (struct dirent *entry; dir && (entry = readdir(dir)) && count < most;)
        if (entry->d_name[0] != '.' || strstr(entry->d_name, ".tmp-"))
            snprintf(names[count++], 256, "%s", entry->d_name);
    if (dir)
        closedir(dir);
    return count;
}

enum { MOST_FILES = 16 };

static void copy_folder(const char *from, const char *to)
{
    char names[MOST_FILES][256], a[4400], b[4400];
    CHECK(mkdir(to, 0755) == 0);
    for (int i = 0, count = folder_files(from, names, MOST_FILES); i < count; i++) {
        snprintf(a, sizeof a, "%s/%s", from, names[i]);
        snprintf(b, sizeof b, "%s/%s", to, names[i]);
        copy_file(a, b);
    }
}

/* Both folders hold the same files, byte for byte. */
static bool same_folder(const char *a, const char *b)
{
    char names[MOST_FILES][256], other[MOST_FILES][256], x[4400], y[4400];
    int count = folder_files(a, names, MOST_FILES);
    bool same = count > 0 && count == folder_files(b, other, MOST_FILES);
    for (int i = 0; same && i < count; i++) {
        snprintf(x, sizeof x, "%s/%s", a, names[i]);
        snprintf(y, sizeof y, "%s/%s", b, names[i]);
        same = same_bytes(x, y);
    }
    return same;
}

/* One line, "skinforge: error: ", naming the target and why. */
static void check_message(const char *target, const char *reason)
{
    CHECK_MSG(strncmp(output, "skinforge: error: ", 18) == 0 && strstr(output, target) &&
                  strstr(output, reason) && !strstr(output, ".tmp-") &&
                  strchr(output, '\n') == output + strlen(output) - 1,
              "printed:\n%s\nexpected one line naming %s and saying \"%s\"", output, target,
              reason);
}

static void check_failed(int status, const char *what)
{
    CHECK_MSG(WIFEXITED(status) && WEXITSTATUS(status) == 1, "%s: wait status %d:\n%s", what,
              status, output);
}

/* --- A full disk ------------------------------------------------------------------ */

static void test_full_disk_render(const char *name)
{
    char out[4200], before[4200];
    snprintf(out, sizeof out, "%s/%s", tmp, name);
    snprintf(before, sizeof before, "%s/before-%s", tmp, name);
    const char *render[] = {"render", "--model", "sphere", "--size", "64x64",
                            "--lightmap-size", "256", "--out", out, NULL};
    run_ok(render);
    if (!copy_file(out, before))
        return;
    /* Below the file's size, so that the write must fail. */
    const rlim_t limit = 1024;
    CHECK_MSG(file_size(out) > (long long)limit, "%s is only %lld bytes", out, file_size(out));
    /* Another view: a write that went through would change the bytes. */
    const char *fails[] = {"render", "--model", "sphere", "--size", "64x64",
                           "--lightmap-size", "256", "--view", "normal", "--out", out, NULL};
    check_failed(run(fails, limit), name);
    check_message(out, "File too large");
    CHECK_MSG(same_bytes(out, before), "%s changed", out);
    CHECK(sf_test_count_temporaries(tmp, false) == 0);
}

static const char *preset_path(void)
{
    static char path[4096];
    snprintf(path, sizeof path, "%s/presets/human.json", SKINFORGE_SOURCE_DIR);
    return path;
}

static void test_full_disk_set(void)
{
    char set[4200], before[4200], fresh[4200];
    snprintf(set, sizeof set, "%s/set", tmp);
    snprintf(before, sizeof before, "%s/set-before", tmp);
    snprintf(fresh, sizeof fresh, "%s/new/set", tmp);
    const char *small[] = {"generate", preset_path(), "--size", "64", "--out", set, NULL};
    run_ok(small);
    copy_folder(set, before);

    /* At 256 the albedo (about 30 KB) fits 64 KiB and the height map
     * (about 100 KB) does not: the failure comes with a file already
     * written. */
    const rlim_t limit = 64 * 1024;
    const char *larger[] = {"generate", preset_path(), "--size", "256", "--out", set, NULL};
    check_failed(run(larger, limit), "generate over a set");
    check_message(set, "File too large");
    CHECK_MSG(same_folder(set, before), "%s changed", set);
    CHECK(sf_test_count_temporaries(set, false) == 0 &&
          sf_test_count_temporaries(tmp, false) == 0);

    const char *into_new[] = {"generate", preset_path(), "--size", "256", "--out", fresh, NULL};
    check_failed(run(into_new, limit), "generate into a new folder");
    check_message(fresh, "File too large");
    CHECK_MSG(!sf_test_file_exists(fresh), "%s was left", fresh);
    char parent[4200];
    sf_file_dirname(fresh, parent, sizeof parent);
    CHECK(sf_test_count_temporaries(parent, false) == 0);

    /* The same set without the limit is written: the limit made it fail. */
    const char *unlimited[] = {"generate", preset_path(), "--size", "256", "--out", fresh, NULL};
    run_ok(unlimited);
    char file[4400];
    snprintf(file, sizeof file, "%s/height.png", fresh);
    CHECK_MSG(file_size(file) > (long long)limit, "%s: %lld bytes", file, file_size(file));
}

/* --- Signals ------------------------------------------------------------------- */

/* A temporary file inside a folder of parent (the set being written:
 * the temporary folder of a new set, or the old set itself). */
static bool writing_in(const char *parent)
{
    bool found = false;
    DIR *dir = opendir(parent);
    for (struct dirent *entry; dir && !found && (entry = readdir(dir));) {
        char folder[4400];
        snprintf(folder, sizeof folder, "%s/%s", parent, entry->d_name);
        found = strcmp(entry->d_name, ".") != 0 && strcmp(entry->d_name, "..") != 0 &&
                sf_test_count_temporaries(folder, false) > 0;
    }
    if (dir)
        closedir(dir);
    return found;
}

/* Starts a 1024 set into out (whose folder is parent), sends SIGTERM once a
 * file of it is being written, and checks the child died of it and left no
 * temporary. */
static void kill_while_writing(const char *parent, const char *out)
{
    const char *generate[] = {"generate", preset_path(), "--size", "1024", "--out", out, NULL};
    int from_child;
    pid_t pid = start(generate, 0, &from_child);
    bool seen = false;
    for (int waited = 0; !seen && waited < 240000; waited += 5) {
        seen = writing_in(parent);
        if (!seen && waitpid(pid, NULL, WNOHANG) == pid)
            break;
        nanosleep(&(struct timespec){0, 5 * 1000 * 1000}, NULL);
    }
    CHECK_MSG(seen, "no temporary file appeared in %s", parent);
    if (seen)
        kill(pid, SIGTERM);
    int status = finish(pid, from_child);
    CHECK_MSG(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM,
              "wait status %d, not SIGTERM's:\n%s", status, output);
    CHECK_MSG(sf_test_count_temporaries(parent, true) == 0, "temporaries left in %s", parent);
}

static void test_signal(void)
{
    char parent[4200], out[4400], before[4400];
    snprintf(parent, sizeof parent, "%s/signal", tmp);
    CHECK(mkdir(parent, 0755) == 0);
    snprintf(out, sizeof out, "%s/set", parent);
    kill_while_writing(parent, out);
    /* Killed in the renames (which a signal waits for), it would be whole. */
    char sidecar[4500];
    snprintf(sidecar, sizeof sidecar, "%s/textures.json", out);
    CHECK_MSG(!sf_test_file_exists(out) || sf_test_file_exists(sidecar), "%s is partial", out);

    /* Over an existing set: it stays as it was. */
    snprintf(before, sizeof before, "%s/signal-set-before", tmp);
    const char *small[] = {"generate", preset_path(), "--size", "64", "--out", out, NULL};
    run_ok(small);
    copy_folder(out, before);
    kill_while_writing(parent, out);
    CHECK_MSG(same_folder(out, before), "%s changed", out);
}

/* Runs body(path, value) in a forked child, which ends with _exit: exit()
 * would run the parent's library destructors, which wait for threads a
 * forked child lacks (log4cplus). Its wait status. */
static int in_child(void (*body)(const char *, long), const char *path, long value)
{
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0)
        body(path, value);
    int status = -1;
    waitpid(pid, &status, 0);
    return status;
}

/* In a child with the handlers: a temporary written, then SIGTERM, with
 * signals held over the commit or not. Held, the signal waits until the
 * release and the target is written; not held, the temporary is removed. */
static _Noreturn void signal_in_child(const char *target, long held)
{
    sf_file_install_cleanup_handlers();
    char temp[4096];
    sf_error err = {0};
    if (!sf_file_temp_path(target, temp, sizeof temp, &err) ||
        !sf_file_write_temporary(temp, target, "new\n", 4, &err))
        _exit(1);
    if (held)
        sf_file_hold_signals();
    raise(SIGTERM);
    if (!held || !sf_file_commit(temp, target, &err))
        _exit(2);
    sf_file_release_signals();
    _exit(3); /* the release should have ended the process */
}

static void test_signal_registry(void)
{
    char target[4200];
    for (int held = 0; held <= 1; held++) {
        snprintf(target, sizeof target, "%s/registry-%d.txt", tmp, held);
        int status = in_child(signal_in_child, target, held);
        CHECK_MSG(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM,
                  "held %d: wait status %d, not SIGTERM's", held, status);
        CHECK_MSG(sf_test_file_exists(target) == held, "held %d: %s %s", held, target,
                  held ? "missing" : "written");
        CHECK(sf_test_count_temporaries(tmp, false) == 0);
    }
}

/* --- sf_preset_save ------------------------------------------------------------- */

/* In a child, so that the limit binds that process alone: the save fails,
 * naming the file and why. Exits 0 when it did. */
static _Noreturn void save_limited(const char *path, long limit)
{
    limit_file_size((rlim_t)limit);
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(path, &err);
    bool failed = preset && sf_preset_set_parameter(preset, "skin_tone", 0.8f, &err) &&
                  !sf_preset_save(preset, NULL, &err);
    bool says_why = strstr(err.message, path) && strstr(err.message, "File too large");
    if (!failed || !says_why)
        fprintf(stderr, "sf_preset_save: %s\n", failed ? err.message : "saved");
    sf_preset_free(preset);
    fflush(stderr);
    _exit(failed && says_why ? 0 : 1);
}

static void test_preset_save(void)
{
    char path[4200], before[4200];
    snprintf(path, sizeof path, "%s/human.json", tmp);
    snprintf(before, sizeof before, "%s/human-before.json", tmp);
    if (!copy_file(preset_path(), path) || !copy_file(path, before))
        return;
    const rlim_t limit = 512;
    CHECK(file_size(path) > (long long)limit);
    int status = in_child(save_limited, path, (long)limit);
    CHECK_MSG(WIFEXITED(status) && WEXITSTATUS(status) == 0, "the save under a limit: "
              "wait status %d", status);
    CHECK_MSG(same_bytes(path, before), "%s changed", path);
    CHECK(sf_test_count_temporaries(tmp, false) == 0);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "%s", sf_test_tmpdir("safe_writes"));
    test_full_disk_render("keep.png");
    test_full_disk_render("keep.exr");
    test_full_disk_set();
    test_preset_save();
    test_signal_registry();
    test_signal();
    return sf_test_finish("test_safe_writes");
}
