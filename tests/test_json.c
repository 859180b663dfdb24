/* sf_json: locating values in source text, load errors, and the typed
 * readers' messages (whole strings, FILE:LINE:COLUMN included). */
#include "sf_json.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A path from test shorthand, "a.b[1].c"; the keys are kept in `keys`. */
static sf_json_path parse_path(const char *dotted, char keys[16][32])
{
    sf_json_path path = {0};
    int count = 0;
    while (*dotted) {
        if (*dotted == '[') {
            path = sf_json_path_index(&path, atoi(dotted + 1));
            dotted = strchr(dotted, ']') + 1;
        } else {
            if (*dotted == '.')
                dotted++;
            size_t length = strcspn(dotted, ".[");
            snprintf(keys[count], 32, "%.*s", (int)length, dotted);
            path = sf_json_path_key(&path, keys[count++]);
            dotted += length;
        }
    }
    return path;
}

static void check_locate(const char *text, const char *dotted, int line,
                         int column)
{
    char keys[16][32];
    sf_json_path path = parse_path(dotted, keys);
    int found_line = 0, found_column = 0;
    CHECK_MSG(sf_json_locate(text, &path, &found_line, &found_column),
              "'%s' not located", dotted);
    CHECK_MSG(found_line == line && found_column == column,
              "'%s': expected %d:%d, got %d:%d", dotted, line, column,
              found_line, found_column);
}

static void check_message(const sf_error *err, const char *expected)
{
    CHECK_MSG(strcmp(err->message, expected) == 0, "\n  got      '%s'\n  expected '%s'",
              err->message, expected);
}

static void test_nested(void)
{
    const char *text = "{\n"
                       "  \"a\": {\n"
                       "    \"b\": [10, {\"c\": true}, [1, 2, 3]],\n"
                       "    \"d\": \"x\"\n"
                       "  },\n"
                       "  \"e\": null\n"
                       "}\n";
    check_locate(text, "", 1, 1);
    check_locate(text, "a", 2, 8);
    check_locate(text, "a.b", 3, 10);
    check_locate(text, "a.b[0]", 3, 11);
    check_locate(text, "a.b[1].c", 3, 21);
    check_locate(text, "a.b[2][2]", 3, 35);
    check_locate(text, "a.d", 4, 10);
    check_locate(text, "e", 6, 8);
    /* Missing steps: the container they are missing from. */
    check_locate(text, "a.zz", 2, 8);
    check_locate(text, "zz.yy", 1, 1);
    check_locate(text, "a.b[5]", 3, 10);
    check_locate(text, "a.d.x", 4, 10); /* a string has no members */
}

static void test_root(void)
{
    check_locate("  \n  [1, 2]", "", 2, 3);
    check_locate("  \n  [1, 2]", "[1]", 2, 7);
    int line = 0, column = 0;
    sf_json_path root = {0};
    CHECK(!sf_json_locate(" \n\t ", &root, &line, &column));
}

static void test_tricky_strings(void)
{
    /* Braces, brackets, commas, colons and quotes inside strings, escaped
     * backslashes and quotes, and a key written with a \u escape
     * ("u\u0041" is "uA"). */
    const char *text =
        "{\"s\": \"}{][,:\\\"\", \"t\": \"\\\\\", \"u\\u0041\": \"\\u00e9\\\"}\", \"n\": 5}";
    check_locate(text, "s", 1, 7);
    check_locate(text, "t", 1, 24);
    check_locate(text, "uA", 1, 41);
    check_locate(text, "n", 1, 59);
}

static void test_multi_line_values(void)
{
    const char *text = "{\n"
                       "  \"first\": [\n"
                       "    1,\n"
                       "    2\n"
                       "  ],\n"
                       "  \"second\": {\n"
                       "    \"x\": \"line, with: {brackets}\"\n"
                       "  },\n"
                       "  \"third\": 3\n"
                       "}\n";
    check_locate(text, "first[1]", 4, 5);
    check_locate(text, "second.x", 7, 10);
    check_locate(text, "third", 9, 12);
}

static void test_line_endings_and_columns(void)
{
    /* CRLF: only \n ends a line; the \r is the last column of its line. */
    const char *crlf = "{\r\n  \"a\": 1,\r\n  \"b\": [\r\n    2\r\n  ]\r\n}\r\n";
    check_locate(crlf, "a", 2, 8);
    check_locate(crlf, "b", 3, 8);
    check_locate(crlf, "b[0]", 4, 5);
    /* A tab is one column, as in jansson. */
    check_locate("{\n\t\"a\":\t1\n}", "a", 2, 7);
    /* So is a multi-byte UTF-8 character ("\xc3\xa9" is e-acute). */
    check_locate("{\"\xc3\xa9\": 1, \"b\": 2}", "b", 1, 15);
}

/* jansson's syntax error and our locator count lines and columns alike:
 * the error at a one-character token lands where the locator finds the
 * value that replaces it. CRLF, tabs and UTF-8 come before it. */
static void test_agrees_with_jansson(void)
{
    const char *broken = "{\r\n"
                         "\t\"\xc3\xa9t\xc3\xa9\": \"caf\xc3\xa9\",\r\n"
                         "\t\"list\": [1,\t\"\xe2\x82\xac\", ?]\r\n"
                         "}\r\n";
    const char *fixed = "{\r\n"
                        "\t\"\xc3\xa9t\xc3\xa9\": \"caf\xc3\xa9\",\r\n"
                        "\t\"list\": [1,\t\"\xe2\x82\xac\", 7]\r\n"
                        "}\r\n";
    sf_json_doc doc;
    sf_error err = {0};
    CHECK(!sf_json_doc_parse("broken.json", broken, &doc, &err));
    check_message(&err, "broken.json:3:19: invalid token near '?'");
    check_locate(fixed, "list[2]", 3, 19);
    sf_json_doc_free(&doc); /* safe after a failed parse */
}

static void test_load(void)
{
    const char *dir = sf_test_tmpdir("json");
    char path[4200], expected[4400];
    sf_json_doc doc;
    sf_error err = {0};

    snprintf(path, sizeof path, "%s/missing.json", dir);
    CHECK(!sf_json_doc_load(path, &doc, &err));
    snprintf(expected, sizeof expected, "%s: cannot open: No such file or directory", path);
    check_message(&err, expected);
    CHECK_MSG(!err.file[0] && !err.line && !err.column, "no place in a file that is not there");

    snprintf(path, sizeof path, "%s/syntax.json", dir);
    CHECK(sf_test_write_file(path, "{\n  \"a\": 1,\n}\n"));
    CHECK(!sf_json_doc_load(path, &doc, &err));
    snprintf(expected, sizeof expected, "%s:3:1: string or '}' expected near '}'", path);
    check_message(&err, expected);
    /* The place travels in the error's fields too, for a caller to show. */
    CHECK_MSG(strcmp(err.file, path) == 0 && err.line == 3 && err.column == 1,
              "location %s:%d:%d", err.file, err.line, err.column);

    /* An artist's copy-paste slip: jansson points at the duplicate key's
     * closing quote. */
    snprintf(path, sizeof path, "%s/duplicate.json", dir);
    CHECK(sf_test_write_file(path, "{\n  \"a\": 1,\n  \"a\": 2\n}\n"));
    CHECK(!sf_json_doc_load(path, &doc, &err));
    snprintf(expected, sizeof expected, "%s:3:5: duplicate object key near '\"a\"'", path);
    check_message(&err, expected);

    snprintf(path, sizeof path, "%s/good.json", dir);
    CHECK(sf_test_write_file(path, "{\"a\": [1, 2]}"));
    CHECK(sf_json_doc_load(path, &doc, &err));
    CHECK(doc.root && strcmp(doc.path, path) == 0);
    CHECK(doc.text && strcmp(doc.text, "{\"a\": [1, 2]}") == 0);
    sf_json_doc_free(&doc);
    CHECK(!doc.root && !doc.text && !doc.path);
}

static const char readers_text[] =
    "{\n"
    "  \"angle\": \"abc\",\n"
    "  \"big\": 200,\n"
    "  \"count\": 2.5,\n"
    "  \"flag\": 1,\n"
    "  \"name\": 7,\n"
    "  \"short\": [1, 2],\n"
    "  \"mixed\": [1, \"x\", 3],\n"
    "  \"mode\": \"spot\",\n"
    "  \"nested\": {\"k\": 1, \"colr\": 2},\n"
    "  \"good\": {\"number\": 45, \"int\": 3, \"flag\": true, \"name\": \"n\",\n"
    "           \"mode\": \"point\", \"vector\": [1, -2, 3.5]},\n"
    "  \"negative\": -1,\n"
    "  \"long\": \"a string far too long to be shown whole in a message\"\n"
    "}\n";

static void test_readers_accept(const sf_json_value *root)
{
    static const char *const modes[] = {"directional", "point", NULL};
    sf_json_value good;
    sf_error err = {0};
    float number = 0, vector[3] = {0};
    int integer = 0, mode = -1;
    bool flag = false;
    const char *name = NULL;
    CHECK(sf_json_get_object(root, "good", &good, &err) && good.json);
    CHECK(sf_json_get_number(&good, "number", &(sf_json_range){0, 180, true, true},
                             &number, &err));
    CHECK(number == 45);
    CHECK(sf_json_get_int(&good, "int", 0, 4, &integer, &err) && integer == 3);
    CHECK(sf_json_get_bool(&good, "flag", &flag, &err) && flag);
    CHECK(sf_json_get_string(&good, "name", &name, &err) && name && strcmp(name, "n") == 0);
    CHECK(sf_json_get_choice(&good, "mode", modes, &mode, &err) && mode == 1);
    CHECK(sf_json_get_vector(&good, "vector", 3,
                             &(sf_json_range){-INFINITY, INFINITY, false, false},
                             vector, &err));
    CHECK(vector[0] == 1 && vector[1] == -2 && vector[2] == 3.5f);

    /* Absent keys leave the defaults. */
    number = 7.5f;
    integer = 9;
    flag = true;
    name = "default";
    mode = 0;
    vector[0] = 42;
    sf_json_value absent;
    CHECK(sf_json_get_number(&good, "missing", &(sf_json_range){0, 1, false, false},
                             &number, &err) && number == 7.5f);
    CHECK(sf_json_get_int(&good, "missing", 0, 1, &integer, &err) && integer == 9);
    CHECK(sf_json_get_bool(&good, "missing", &flag, &err) && flag);
    CHECK(sf_json_get_string(&good, "missing", &name, &err) && strcmp(name, "default") == 0);
    CHECK(sf_json_get_choice(&good, "missing", modes, &mode, &err) && mode == 0);
    CHECK(sf_json_get_vector(&good, "missing", 3,
                             &(sf_json_range){0, 1, false, false}, vector, &err) &&
          vector[0] == 42);
    CHECK(sf_json_get_object(&good, "missing", &absent, &err) && !absent.json);
    /* ...and so do all the members of an absent object. */
    CHECK(sf_json_get_int(&absent, "int", 0, 4, &integer, &err) && integer == 9);
    CHECK(sf_json_check_keys(&absent, modes, &err));
}

static void test_readers_refuse(const sf_json_value *root)
{
    static const char *const modes[] = {"directional", "point", NULL};
    static const char *const nested_keys[] = {"k", NULL};
    const sf_json_range degrees = {0, 180, false, false};
    const sf_json_range open_degrees = {0, 180, true, true};
    const sf_json_range non_negative = {0, INFINITY, false, false};
    const sf_json_range any = {-INFINITY, INFINITY, false, false};
    sf_error err = {0};
    float number = 0, vector[3];
    int integer = 0, mode = 0;
    bool flag = false;
    const char *name = NULL;
    sf_json_value nested, value;

    CHECK(!sf_json_get_number(root, "angle", &degrees, &number, &err));
    check_message(&err, "test.json:2:12: angle: expected a number in [0, 180], got \"abc\"");
    CHECK(!sf_json_get_number(root, "big", &open_degrees, &number, &err));
    check_message(&err, "test.json:3:10: big: expected a number in (0, 180), got 200");
    CHECK(!sf_json_get_number(root, "negative", &non_negative, &number, &err));
    check_message(&err, "test.json:13:15: negative: expected a number >= 0, got -1");
    CHECK_MSG(strcmp(err.file, "test.json") == 0 && err.line == 13 && err.column == 15,
              "a value's location %s:%d:%d", err.file, err.line, err.column);
    CHECK(!sf_json_get_int(root, "count", 0, 4, &integer, &err));
    check_message(&err, "test.json:4:12: count: expected an integer in [0, 4], got 2.5");
    CHECK(!sf_json_get_int(root, "big", 0, 4, &integer, &err));
    check_message(&err, "test.json:3:10: big: expected an integer in [0, 4], got 200");
    CHECK(!sf_json_get_bool(root, "flag", &flag, &err));
    check_message(&err, "test.json:5:11: flag: expected true or false, got 1");
    CHECK(!sf_json_get_string(root, "name", &name, &err));
    check_message(&err, "test.json:6:11: name: expected a string, got 7");
    CHECK(!sf_json_get_choice(root, "mode", modes, &mode, &err));
    check_message(&err, "test.json:9:11: mode: expected one of: directional, point; got \"spot\"");
    CHECK(!sf_json_get_vector(root, "short", 3, &any, vector, &err));
    check_message(&err, "test.json:7:12: short: expected an array of 3 numbers, got an array of 2 values");
    CHECK(!sf_json_get_vector(root, "mixed", 3, &any, vector, &err));
    check_message(&err, "test.json:8:16: mixed[1]: expected a number, got \"x\"");
    CHECK(!sf_json_get_object(root, "name", &value, &err));
    check_message(&err, "test.json:6:11: name: expected an object, got 7");
    CHECK(!sf_json_get_array(root, "nested", &value, &err));
    check_message(&err, "test.json:10:13: nested: expected an array, got an object");
    CHECK(!sf_json_get_number(root, "long", &any, &number, &err));
    check_message(&err, "test.json:14:11: long: expected a number, "
                        "got \"a string far too long to be shown wh...");

    value = sf_json_member(root, "short");
    CHECK(!sf_json_expect_object(&value, &err));
    check_message(&err, "test.json:7:12: short: expected an object, got an array of 2 values");

    /* An unknown key is reported where the key is, not its value. */
    CHECK(sf_json_get_object(root, "nested", &nested, &err));
    CHECK(!sf_json_check_keys(&nested, nested_keys, &err));
    check_message(&err, "test.json:10:22: nested: unknown key 'colr' (expected one of: k)");
    /* A missing key is reported at the object that lacks it. */
    CHECK(sf_json_require(&nested, "k", &err));
    CHECK(!sf_json_require(&nested, "z", &err));
    check_message(&err, "test.json:10:13: nested: missing key 'z'");

    /* The root has no path to name. */
    sf_json_value root_value = sf_json_root(root->doc);
    CHECK(!sf_json_error_at(&root_value, &err, "something about %s", "everything"));
    check_message(&err, "test.json:1:1: something about everything");
}

static void test_readers(void)
{
    sf_json_doc doc;
    sf_error err = {0};
    CHECK_MSG(sf_json_doc_parse("test.json", readers_text, &doc, &err), "%s", err.message);
    sf_json_value root = sf_json_root(&doc);
    test_readers_accept(&root);
    test_readers_refuse(&root);
    sf_json_doc_free(&doc);
}

int main(void)
{
    test_nested();
    test_root();
    test_tricky_strings();
    test_multi_line_values();
    test_line_endings_and_columns();
    test_agrees_with_jansson();
    test_load();
    test_readers();
    return sf_test_finish("test_json");
}
