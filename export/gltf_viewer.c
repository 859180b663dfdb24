/* The viewer page beside a .glb (sf_gltf.h): export/view.html (embedded),
 * with the .glb's name put in, three.js's module files and the studio
 * environment as a Radiance .hdr, added to the export's file set. */
#define _GNU_SOURCE /* dladdr */
#include "sf_embedded.h"
#include "sf_environment.h"
#include "sf_file.h"
#include "sf_gltf.h"

#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* What view.html imports, from an npm three package (r187): the module
 * build (three.module.js imports three.core.js), the loaders for the .glb
 * and the .hdr, the orbit controls, and the two files GLTFLoader.js
 * imports. All are copied flat beside the page (view.html's import map).
 * CMakeLists.txt reads this list (one quoted path a line) to install the
 * same files into share/skinforge/three. */
static const char *const three_files[] = {
    "build/three.module.js",
    "build/three.core.js",
    "examples/jsm/loaders/GLTFLoader.js",
    "examples/jsm/loaders/HDRLoader.js",
    "examples/jsm/controls/OrbitControls.js",
    "examples/jsm/utils/BufferGeometryUtils.js",
    "examples/jsm/utils/SkeletonUtils.js",
};

/* Whether folder holds every file the page imports. */
static bool has_three_files(const char *folder)
{
    for (size_t i = 0; i < sizeof three_files / sizeof three_files[0]; i++) {
        char path[4096];
        sf_file_join(folder, three_files[i], path, sizeof path);
        if (access(path, R_OK) != 0)
            return false;
    }
    return true;
}

bool sf_gltf_three_folder(char *out, size_t out_size, sf_error *err)
{
    /* A folder named by the environment is the only one looked in: a
     * mistyped one is an error, never quietly another three.js. */
    const char *named = getenv("SKINFORGE_THREE_DIR");
    if (named && named[0]) {
        snprintf(out, out_size, "%s", named);
        return has_three_files(out) ||
               sf_error_set(err, "three.js's files are not in SKINFORGE_THREE_DIR (%s)", named);
    }
    /* An installed tree: share/skinforge/three beside the lib/ that holds
     * the library (or the program it is linked into), wherever the tree
     * was moved; then the source tree the library was built from. */
    char installed[4096] = "";
    Dl_info self;
    if (dladdr((void *)sf_gltf_three_folder, &self) && self.dli_fname) {
        char lib[4096];
        sf_file_dirname(self.dli_fname, lib, sizeof lib);
        sf_file_join(lib, "../share/skinforge/three", installed, sizeof installed);
        snprintf(out, out_size, "%s", installed);
        if (has_three_files(out))
            return true;
    }
    snprintf(out, out_size, "%s", SKINFORGE_THREE_DIR);
    return has_three_files(out) ||
           sf_error_set(err, "three.js's files are in none of %s%s%s (SKINFORGE_THREE_DIR "
                        "names another npm three folder)", installed, installed[0] ? ", " : "",
                        SKINFORGE_THREE_DIR);
}

/* The .glb's name percent-encoded (RFC 3986: all but letters, digits and
 * "-._~"), so that it is one safe token wherever the page puts it: a
 * relative URL for the loader, text in the title and a comment. */
static void encode_name(const char *glb, char *out)
{
    static const char hex[] = "0123456789ABCDEF";
    for (const unsigned char *at = (const unsigned char *)glb; *at; at++)
        if ((*at >= 'a' && *at <= 'z') || (*at >= 'A' && *at <= 'Z') ||
            (*at >= '0' && *at <= '9') || strchr("-._~", *at))
            *out++ = (char)*at;
        else {
            *out++ = '%';
            *out++ = hex[*at >> 4];
            *out++ = hex[*at & 15];
        }
    *out = '\0';
}

/* view.html with every @MODEL@ replaced by the .glb's encoded name. */
static char *page(const char *glb)
{
    static const char marker[] = "@MODEL@";
    const char *template = sf_embedded_file("export/view.html", NULL);
    char *name = malloc(3 * strlen(glb) + 1);
    if (!template || !name) {
        free(name);
        return NULL;
    }
    encode_name(glb, name);
    size_t count = 0;
    for (const char *at = template; (at = strstr(at, marker)); at += strlen(marker))
        count++;
    char *out = malloc(strlen(template) + count * strlen(name) + 1);
    char *to = out;
    for (const char *at = template, *next; out; at = next + strlen(marker)) {
        next = strstr(at, marker);
        size_t length = next ? (size_t)(next - at) : strlen(at);
        memcpy(to, at, length);
        to += length;
        if (!next)
            break;
        memcpy(to, name, strlen(name));
        to += strlen(name);
    }
    if (out)
        *to = '\0';
    free(name);
    return out;
}

bool sf_gltf_add_viewer(sf_file_set *files, const char *glb, const char *three,
                        sf_error *err)
{
    static const char needed[] =
        "view.html: three.js's files are needed (scripts/install-deps.sh installs them)";
    char found[4096];
    if (!three && !sf_gltf_three_folder(found, sizeof found, err))
        return sf_error_prefix(err, "%s", needed);
    if (!three)
        three = found;
    bool ok = true;
    for (size_t i = 0; ok && i < sizeof three_files / sizeof three_files[0]; i++) {
        char path[4096];
        sf_file_join(three, three_files[i], path, sizeof path);
        char *text = NULL;
        size_t size = 0;
        ok = (sf_file_read(path, &text, &size, err) || sf_error_prefix(err, "%s", needed)) &&
             sf_file_set_add_bytes(files, strrchr(three_files[i], '/') + 1, text, size, err);
        free(text);
    }
    char *html = ok ? page(glb) : NULL;
    ok = ok && (html || sf_error_set(err, "view.html: out of memory, or not embedded in "
                                          "this build")) &&
         sf_file_set_add_bytes(files, "view.html", html, strlen(html), err);
    free(html);
    sf_environment studio = {0};
    ok = ok && sf_environment_make_studio(0, &studio, err) &&
         sf_file_set_add_image(files, "environment.hdr", &studio.radiance,
                               &(sf_image_write_desc){.file_type = SF_PIXEL_FLOAT}, err);
    sf_environment_free(&studio);
    return ok;
}
