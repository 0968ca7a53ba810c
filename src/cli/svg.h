#ifndef WRC_CLI_SVG_H
#define WRC_CLI_SVG_H

#include <stddef.h>
#include <stdio.h>

/* One panel of line plots: n points of x against each of the series. */
typedef struct svg_panel {
    const char *title, *xlabel, *ylabel;
    const double *x;
    const double *const *y; /* series */
    const char *const *names;
    int series;
    size_t n;
    int log_x, log_y;       /* log10 axes (values must be positive) */
} svg_panel;

/* Writes panels stacked vertically into an SVG file; returns 1 on success. */
int svg_write(const char *path, const svg_panel *panels, int n_panels);

#endif
