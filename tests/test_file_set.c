/* sf_file_set's raw files (sf_file_set_add_bytes): the bytes land as they
 * are, only at the commit, beside the set's other files, in a new folder
 * and in one that exists (whose other files stay); a discarded set leaves
 * neither its files nor a new folder. */
#include "sf_file.h"
#include "sf_file_set.h"
#include "test_util.h"

#include <stdlib.h>
#include <string.h>

/* Whether the file holds exactly these bytes. */
static bool holds(const char *path, const void *bytes, size_t size)
{
    FILE *file = fopen(path, "rb");
    unsigned char read[64];
    size_t got = file ? fread(read, 1, sizeof read, file) : 0;
    if (file)
        fclose(file);
    return file && got == size && memcmp(read, bytes, size) == 0;
}

static void add_and_commit(const char *folder, bool fresh)
{
    static const unsigned char bytes[] = {'g', 'l', 'T', 'F', 0, 0xff, '\n', 2};
    char path[4200];
    sf_error err = {0};
    sf_file_set *set = sf_file_set_begin(folder, &err);
    json_t *json = json_pack("{s:i}", "n", 1);
    CHECK_MSG(set && sf_file_set_add_bytes(set, "model.glb", bytes, sizeof bytes, &err) &&
                  sf_file_set_add_json(set, "model.json", json, &err) &&
                  sf_file_set_count(set) == 2,
              "%s", err.message);
    snprintf(path, sizeof path, "%s/model.glb", folder);
    if (fresh)
        CHECK(!sf_test_file_exists(folder)); /* not before the commit */
    CHECK_MSG(sf_file_set_commit(set, &err), "%s", err.message);
    CHECK(holds(path, bytes, sizeof bytes));
    snprintf(path, sizeof path, "%s/model.json", folder);
    CHECK(holds(path, "{\n  \"n\": 1\n}\n", 13));
    json_decref(json);
}

int main(void)
{
    const char *tmp = sf_test_tmpdir("file_set");
    char folder[4096], other[4200];
    snprintf(folder, sizeof folder, "%s/new", tmp);
    add_and_commit(folder, true);
    /* Over the same files, in a folder holding another, which stays. */
    snprintf(other, sizeof other, "%s/other.txt", folder);
    CHECK(sf_test_write_file(other, "stays"));
    add_and_commit(folder, false);
    CHECK(holds(other, "stays", 5));

    /* Discarded: nothing appears, and a new folder neither. */
    sf_error err = {0};
    snprintf(folder, sizeof folder, "%s/discarded", tmp);
    sf_file_set *set = sf_file_set_begin(folder, &err);
    CHECK_MSG(set && sf_file_set_add_bytes(set, "a.bin", "x", 1, &err), "%s", err.message);
    sf_file_set_discard(set);
    CHECK(!sf_test_file_exists(folder));
    return sf_test_finish("test_file_set");
}
