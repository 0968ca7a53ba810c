/* A small SVG line-plot writer: the plots of wrc sim, replay and bench, viewable in any
 * browser without a plotting library. */
#include "svg.h"

#include <math.h>

#define W 900
#define H 300
#define ML 80 /* margins */
#define MR 150
#define MT 30
#define MB 45

static const char *const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                      "#8c564b"};

static double tr(double v, int lg)
{
    return lg ? log10(v) : v;
}

static void panel(FILE *f, const svg_panel *p, int y0)
{
    double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (size_t i = 0; i < p->n; i++) {
        double xv = tr(p->x[i], p->log_x);
        if (isfinite(xv)) {
            xmin = fmin(xmin, xv);
            xmax = fmax(xmax, xv);
        }
        for (int s = 0; s < p->series; s++) {
            double yv = tr(p->y[s][i], p->log_y);
            if (isfinite(yv)) {
                ymin = fmin(ymin, yv);
                ymax = fmax(ymax, yv);
            }
        }
    }
    if (!(xmax > xmin))
        xmax = xmin + 1;
    if (!(ymax > ymin)) {
        ymax += 1;
        ymin -= 1;
    }
    double pad = 0.05 * (ymax - ymin);
    ymin -= pad;
    ymax += pad;
    const int pw = W - ML - MR, ph = H - MT - MB;
#define PX(v) (ML + (tr(v, p->log_x) - xmin) / (xmax - xmin) * pw)
#define PY(v) (y0 + MT + ph - (tr(v, p->log_y) - ymin) / (ymax - ymin) * ph)
    fprintf(f, "<rect x='%d' y='%d' width='%d' height='%d' fill='none' stroke='#444'/>\n", ML,
            y0 + MT, pw, ph);
    fprintf(f, "<text x='%d' y='%d' font-size='15' font-weight='bold'>%s</text>\n", ML, y0 + 20,
            p->title);
    for (int k = 0; k <= 4; k++) {
        double xv = xmin + k * (xmax - xmin) / 4, yv = ymin + k * (ymax - ymin) / 4;
        double xs = ML + k * pw / 4.0, ys = y0 + MT + ph - k * ph / 4.0;
        fprintf(f, "<line x1='%.1f' y1='%d' x2='%.1f' y2='%d' stroke='#ddd'/>\n", xs, y0 + MT, xs,
                y0 + MT + ph);
        fprintf(f, "<line x1='%d' y1='%.1f' x2='%d' y2='%.1f' stroke='#ddd'/>\n", ML, ys, ML + pw, ys);
        fprintf(f, "<text x='%.1f' y='%d' font-size='11' text-anchor='middle'>%.4g</text>\n", xs,
                y0 + MT + ph + 15, p->log_x ? pow(10, xv) : xv);
        fprintf(f, "<text x='%d' y='%.1f' font-size='11' text-anchor='end'>%.4g</text>\n", ML - 5,
                ys + 4, p->log_y ? pow(10, yv) : yv);
    }
    fprintf(f, "<text x='%d' y='%d' font-size='12' text-anchor='middle'>%s</text>\n", ML + pw / 2,
            y0 + H - 8, p->xlabel);
    fprintf(f, "<text x='15' y='%d' font-size='12' transform='rotate(-90 15 %d)' "
               "text-anchor='middle'>%s</text>\n",
            y0 + MT + ph / 2, y0 + MT + ph / 2, p->ylabel);
    /* at most about 2000 points a line */
    size_t stride = p->n > 2000 ? p->n / 2000 : 1;
    for (int s = 0; s < p->series; s++) {
        fprintf(f, "<polyline fill='none' stroke='%s' stroke-width='1.3' points='",
                colours[s % 6]);
        for (size_t i = 0; i < p->n; i += stride)
            if (isfinite(tr(p->x[i], p->log_x)) && isfinite(tr(p->y[s][i], p->log_y)))
                fprintf(f, "%.1f,%.1f ", PX(p->x[i]), PY(p->y[s][i]));
        fprintf(f, "'/>\n");
        fprintf(f, "<line x1='%d' y1='%d' x2='%d' y2='%d' stroke='%s' stroke-width='3'/>\n",
                ML + pw + 10, y0 + MT + 10 + 18 * s, ML + pw + 30, y0 + MT + 10 + 18 * s,
                colours[s % 6]);
        fprintf(f, "<text x='%d' y='%d' font-size='12'>%s</text>\n", ML + pw + 35,
                y0 + MT + 14 + 18 * s, p->names[s]);
    }
#undef PX
#undef PY
}

int svg_write(const char *path, const svg_panel *panels, int n_panels)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return 0;
    fprintf(f, "<svg xmlns='http://www.w3.org/2000/svg' width='%d' height='%d' "
               "font-family='sans-serif'>\n<rect width='100%%' height='100%%' fill='white'/>\n",
            W, H * n_panels);
    for (int i = 0; i < n_panels; i++)
        panel(f, &panels[i], i * H);
    fprintf(f, "</svg>\n");
    return fclose(f) == 0;
}
