/* chi2.h: the chi-square quantile of POV-Ray's confidence tests. */
#ifndef SNELL_CHI2_H
#define SNELL_CHI2_H

/* The x at which the chi-square distribution with df degrees of freedom
 * has upper tail y (Cephes' chdtri). */
double chi2_upper_inverse(double df, double y);

#endif
