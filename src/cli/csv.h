#ifndef WRC_CLI_CSV_H
#define WRC_CLI_CSV_H

#include <stddef.h>
#include <stdio.h>
#include <wrc/wrc.h>

/* Reads contacts from a CSV file whose header names the columns: N (load), E (young),
 * nu (poisson), G (shear), f (friction), xi, eta, phi, and a geometry as A,B (curvatures),
 * R,Rw,Rr (radii) or a,b (semi-axes). Missing columns take the defaults. With a prefix,
 * only columns named prefix + name are read (one contact of a trace). Returns 1 on
 * success, 0 with a message printed. *out is malloc'ed. */
int csv_read_contacts(const char *path, const char *prefix, const wrc_contact *defaults,
                      wrc_contact **out, size_t *count);

#endif
