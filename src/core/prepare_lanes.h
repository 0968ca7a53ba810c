/* SPDX-License-Identifier: Apache-2.0 */
/* The preparation four contacts at a time, in the lanes of AVX2 vectors (prepare_avx2.c):
 * the fast test of validate.c and the preparation of prepare.c fused, with the same bits.
 * Used where the handle's kernel is AVX2 (so the CPU has it); else the scalar path. */
#ifndef WRC_PREPARE_LANES_H
#define WRC_PREPARE_LANES_H

#include "internal.h"

/* The fast test (wrc__contact_checked's verdict) on contacts [first, n), and for those
 * below `kept` that pass it their preparation into p[k], as wrc__prepare() would write it,
 * bit for bit. Returns the first contact the fast test refuses, or n; p[k] of a refused
 * contact is not written (its detailed checks, and wrc__prepare() where they accept it,
 * are the caller's). cache must not be NULL. */
size_t wrc__check_prepare_avx2(const wrc_config *cfg, const wrc_contact *c, size_t first,
                               size_t n, size_t kept, wrc_prepared *p, wrc_kalker_cache *cache);

/* prepare_scalar.h's wrc__check_prepare_one, built with the lanes' instruction set (the
 * same bits: no multiply-add fused). */
int wrc__check_prepare_one_avx2(const wrc_config *cfg, const wrc_contact *c, wrc_prepared *p,
                                wrc_kalker_cache *cache);

/* prepare_scalar.h's wrc__solve_one_contact (a call of one contact: its check, preparation
 * and kernel) built with the lanes' instruction set; wrc__solve_one_scalar (prepare.c) is
 * the generic build's. */
wrc_status wrc__solve_one_avx2(const wrc_config *cfg, wrc_workspace *ws, const wrc_contact *c,
                               wrc_result *result, wrc_error *err);

/* The cube root of wrc__cbrt_given_inverse() in each of 4 lanes (for the test). */
void wrc__cbrt_lanes_avx2(const double x[4], const double inv_x[4], double out[4]);

#endif
