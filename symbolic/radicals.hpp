// Identities with square roots, decided by GiNaC. GiNaC's normal() treats sqrt(P) as an opaque
// symbol and does not know sqrt(P)^2 = P, so an identity between two forms that place their
// radicals differently (e.g. |w| x / (1 + sqrt(1 - x)) against |w| - w^2 sqrt(A/B), Lemma 7)
// is out of its reach. radical_residual closes that gap soundly:
//   1. split_positive_powers: (x y)^r = x^r y^r for x, y > 0 (possymbols, sums of positive
//      terms), after normalising each base, so that every radical is a power of one factor;
//      then x^a x^b = x^(a+b) with a + b normalised;
//   2. every power P^(k/2), k odd, becomes R_P^k with a new symbol R_P standing for sqrt(P) > 0;
//   3. the numerator of normal() of the result, a polynomial in the R_P, is reduced modulo
//      R_P^2 - P (polynomial remainder in R_P, coefficients polynomials in the rest).
// A zero result proves the identity wherever both forms are defined (substituting the real
// sqrt(P) for R_P satisfies every relation used). A nonzero result proves nothing either way:
// claims report it as the residual (verdict `fails`, never a silent pass).
#pragma once

#include <ginac/ginac.h>

namespace ppfxt::symbolic {

/// (x y)^r = x^r y^r where GiNaC can see x, y > 0; other powers are left as they are.
GiNaC::ex split_positive_powers(const GiNaC::ex& e);

/// The residual of `e` (an expression that should vanish) after steps 1-3 above; zero when the
/// identity e = 0 is proven.
GiNaC::ex radical_residual(const GiNaC::ex& e);

}  // namespace ppfxt::symbolic
