/* Batches of contacts in CSV files with named columns. */
#include <stdlib.h>
#include <string.h>

#include "csv.h"

/* Column names and what they set. Aliases give the long names of the C API. */
typedef enum { COL_N, COL_E, COL_NU, COL_G, COL_F, COL_XI, COL_ETA, COL_PHI, COL_A, COL_B,
               COL_R, COL_RW, COL_RR, COL_SA, COL_SB, COL_COUNT } column_id;
static const char *const col_names[COL_COUNT][2] = {
    {"N", "load"}, {"E", "young"}, {"nu", "poisson"}, {"G", "shear"}, {"f", "friction"},
    {"xi", "xi"}, {"eta", "eta"}, {"phi", "phi"}, {"A", "curvature_a"}, {"B", "curvature_b"},
    {"R", "rolling_radius"}, {"Rw", "wheel_radius"}, {"Rr", "rail_radius"}, {"a", "semi_axis_a"},
    {"b", "semi_axis_b"}};

static void chomp(char *s)
{
    size_t n = strlen(s);
    while (n && (s[n - 1] == '\n' || s[n - 1] == '\r' || s[n - 1] == ' '))
        s[--n] = '\0';
}

/* Splits line in place at commas; returns the number of fields (at most max). */
static int split(char *line, char **fields, int max)
{
    int n = 0;
    char *p = line;
    while (n < max) {
        while (*p == ' ')
            p++;
        fields[n++] = p;
        char *comma = strchr(p, ',');
        if (!comma)
            break;
        *comma = '\0';
        p = comma + 1;
    }
    for (int k = 0; k < n; k++)
        chomp(fields[k]);
    return n;
}

int csv_read_contacts(const char *path, const char *prefix, const wrc_contact *defaults,
                      wrc_contact **out, size_t *count)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "wrc solve: --input: cannot open '%s'\n", path);
        return 0;
    }
    char line[8192];
    char *fields[512];
    int where[COL_COUNT];
    for (int c = 0; c < COL_COUNT; c++)
        where[c] = -1;
    if (!fgets(line, sizeof line, f)) {
        fprintf(stderr, "wrc solve: --input: '%s' is empty\n", path);
        fclose(f);
        return 0;
    }
    chomp(line);
    int nf = split(line, fields, 512);
    size_t plen = prefix ? strlen(prefix) : 0;
    for (int k = 0; k < nf; k++) {
        const char *name = fields[k];
        if (plen) {
            if (strncmp(name, prefix, plen) != 0)
                continue;
            name += plen;
        }
        for (int c = 0; c < COL_COUNT; c++)
            if (strcmp(name, col_names[c][0]) == 0 || strcmp(name, col_names[c][1]) == 0)
                where[c] = k;
    }
    int has_curv = where[COL_A] >= 0 && where[COL_B] >= 0;
    int has_radii = where[COL_R] >= 0 && where[COL_RW] >= 0 && where[COL_RR] >= 0;
    int has_axes = where[COL_SA] >= 0 && where[COL_SB] >= 0;
    size_t cap = 1024, n = 0;
    wrc_contact *v = malloc(cap * sizeof *v);
    int ok = v != NULL;
    long lineno = 1;
    while (ok && fgets(line, sizeof line, f)) {
        lineno++;
        chomp(line);
        if (line[0] == '\0' || line[0] == '#')
            continue;
        int m = split(line, fields, 512);
        if (n == cap) {
            wrc_contact *w = realloc(v, 2 * cap * sizeof *v);
            if (!w) {
                ok = 0;
                break;
            }
            v = w;
            cap *= 2;
        }
        wrc_contact c = *defaults;
        double x[COL_COUNT] = {0};
        for (int col = 0; col < COL_COUNT && ok; col++) {
            if (where[col] < 0)
                continue;
            char *end;
            const char *t = where[col] < m ? fields[where[col]] : "";
            x[col] = strtod(t, &end);
            if (end == t || *end != '\0') {
                fprintf(stderr, "wrc solve: %s:%ld: column '%s': '%s' is not a number\n", path,
                        lineno, col_names[col][0], t);
                ok = 0;
            }
        }
        if (!ok)
            break;
        double *const dst[] = {&c.load, &c.young, &c.poisson, &c.shear, &c.friction,
                               &c.xi, &c.eta, &c.phi};
        for (int col = COL_N; col <= COL_PHI; col++)
            if (where[col] >= 0)
                *dst[col] = x[col];
        if (has_curv) {
            c.geometry.kind = WRC_GEOMETRY_CURVATURES;
            c.geometry.curvature_a = x[COL_A];
            c.geometry.curvature_b = x[COL_B];
        } else if (has_radii) {
            c.geometry.kind = WRC_GEOMETRY_RADII;
            c.geometry.rolling_radius = x[COL_R];
            c.geometry.wheel_radius = x[COL_RW];
            c.geometry.rail_radius = x[COL_RR];
        } else if (has_axes) {
            c.geometry.kind = WRC_GEOMETRY_SEMI_AXES;
            c.geometry.semi_axis_a = x[COL_SA];
            c.geometry.semi_axis_b = x[COL_SB];
        }
        v[n++] = c;
    }
    fclose(f);
    if (!ok) {
        free(v);
        return 0;
    }
    *out = v;
    *count = n;
    return 1;
}

