#pragma once
// Student t distribution: CDF via the regularised incomplete beta function (Lentz
// continued fraction) and the inverse CDF by safeguarded Newton / bisection. Real-valued
// degrees of freedom (Welch's test needs them).
namespace activemap::slam::objects {

// I_x(a, b), a, b > 0, x in [0, 1]; NaN outside.
double regularized_incomplete_beta(double a, double b, double x);
// P(T <= t) for T ~ t(df), df > 0; NaN for bad input.
double student_t_cdf(double t, double df);
// t with P(T <= t) = p, p in (0, 1), df > 0; NaN for bad input. Accurate to ~1e-10.
double student_t_quantile(double p, double df);
// Two-sided p-value of a t statistic: 2 (1 - F(|t|)).
double student_t_two_sided_p(double t, double df);
// Standard normal CDF.
double normal_cdf(double z);

}  // namespace activemap::slam::objects
