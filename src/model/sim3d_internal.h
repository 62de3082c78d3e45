/* Shared between the sim3d_*.c files only. */
#ifndef GEOREPORT_SIM3D_INTERNAL_H
#define GEOREPORT_SIM3D_INTERNAL_H
#include "georeport/sim3d.h"

/* Recursion coefficients a_nm, b_nm (n >= m + 2) of the column recursion
 * q_nm = a_nm t q_n-1,m - b_nm q_n-2,m. */
void sim3d_recursion_coefs(int nmax, double *a, double *b);
void sim3d_legendre_column(int nmax, double t, const double *a,
                           const double *b, double *q);

struct sim3d_workspace {
  int nmax;
  double *a, *b, *q;          /* sim3d_ncoef(nmax + 1): q_n,m+1 is read */
  double *k;                  /* k_nm of dP/dlat (sim3d_gravity.c)     */
  double *rn, *um, *cm, *sm;  /* (R/r)^n, u^m, cos m lon, sin m lon     */
};

#endif
