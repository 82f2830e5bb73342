/* ini.c — reading POV-Ray .ini files: Key=Value settings, switches, nested ini names, ; comments. */
#include "cli/options.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#define INI_MAX_DEPTH 10

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r' || s[n - 1] == '\n'))
        s[--n] = '\0';
    return s;
}

/* Cuts a ';' comment that is not inside double quotes. */
static void cut_comment(char *s)
{
    int q = 0;
    for (; *s; s++) {
        if (*s == '"')
            q = !q;
        else if (*s == ';' && !q) {
            *s = '\0';
            return;
        }
    }
}

/* Removes one pair of surrounding double quotes. */
static char *unquote(char *s)
{
    size_t n = strlen(s);
    if (n >= 2 && s[0] == '"' && s[n - 1] == '"') {
        s[n - 1] = '\0';
        return s + 1;
    }
    return s;
}

/* A line of switches and file names: "+W320 +H240 -A other.ini". */
static int switch_line(CliOptions *o, char *line, const char *where, int depth)
{
    char *save = NULL;
    for (char *w = strtok_r(line, " \t", &save); w; w = strtok_r(NULL, " \t", &save)) {
        int rc;
        if (w[0] == '+' || w[0] == '-')
            rc = cli_apply_switch(o, w, where);
        else {
            size_t n = strlen(w);
            if (n > 4 && !strcasecmp(w + n - 4, ".ini"))
                rc = cli_read_ini(o, w, depth + 1);
            else {
                fprintf(stderr, "prt: %sunexpected '%s' (expected Key=Value, a switch or an .ini file)\n",
                        where, w);
                rc = 2;
            }
        }
        if (rc)
            return rc;
    }
    return 0;
}

int cli_read_ini(CliOptions *o, const char *path, int depth)
{
    if (depth > INI_MAX_DEPTH) {
        fprintf(stderr, "prt: %s: ini files nested too deeply\n", path);
        return 2;
    }
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "prt: cannot read '%s': %s\n", path, strerror(errno));
        return 2;
    }
    char buf[4096];
    int lineno = 0, rc = 0;
    while (rc == 0 && fgets(buf, sizeof buf, f)) {
        lineno++;
        char where[512];
        snprintf(where, sizeof where, "%s:%d: ", path, lineno);
        size_t len = strlen(buf);
        if (len == sizeof buf - 1 && buf[len - 1] != '\n') {
            fprintf(stderr, "prt: %sline too long\n", where);
            rc = 2;
            break;
        }
        cut_comment(buf);
        char *line = trim(buf);
        if (!*line || line[0] == '[')   /* blank, or a [section] label (ignored) */
            continue;
        char *eq = strchr(line, '=');
        if (line[0] == '+' || line[0] == '-' || !eq) {
            rc = switch_line(o, line, where, depth);
            continue;
        }
        char text[4096];
        snprintf(text, sizeof text, "%s", line);
        *eq = '\0';
        char *key = trim(line);
        char *val = unquote(trim(eq + 1));
        if (!*key) {
            fprintf(stderr, "prt: %sunexpected '%s' (expected Key=Value)\n", where, text);
            rc = 2;
            break;
        }
        rc = cli_apply_setting(o, key, val, text, where);
    }
    if (rc == 0 && ferror(f)) {
        fprintf(stderr, "prt: cannot read '%s': %s\n", path, strerror(errno));
        rc = 2;
    }
    fclose(f);
    return rc;
}
