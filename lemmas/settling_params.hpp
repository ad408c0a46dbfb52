// Parameters of the practical fixed-time inequality (3):
//   dV/dt <= -mu1 V^p - mu2 V^q + mu3,
// together with the split scalar tau of (6)-(7). Shared by Lemmas 1-4 and Remark 1.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace ppfxt::lemmas {

template <class T>
struct SettlingParams {
  T p;    ///< exponent of the slow term, dimensionless, 0 < p < 1 (3)
  T q;    ///< exponent of the fast term, dimensionless, q > 1 (3)
  T mu1;  ///< gain of V^p, [V^(1-p)/s], mu1 > 0 (3)
  T mu2;  ///< gain of V^q, [V^(1-q)/s], mu2 > 0 (3)
  T mu3;  ///< bounded perturbation, [V/s], 0 < mu3 < inf (3); mu3 = 0 is the unperturbed case
  T tau;  ///< split scalar of (6)-(7), dimensionless, 0 < tau < 1 (4)
};

namespace detail {
template <class T>
[[noreturn]] void throw_param(const char* name, const char* constraint, const T& value) {
  std::ostringstream os;
  os.precision(17);
  os << name << " must satisfy " << constraint << "; got " << value;
  throw std::invalid_argument(os.str());
}
}  // namespace detail

/// Checks the preconditions of Lemma 1, (3)-(4). Throws std::invalid_argument naming the first
/// parameter that violates them. mu3 >= 0 is accepted (mu3 = 0: the residual set is {0}).
template <class T>
void validate(const SettlingParams<T>& s) {
  if (!(s.p > 0 && s.p < 1)) detail::throw_param("p", "0 < p < 1 per (3)", s.p);
  if (!(s.q > 1)) detail::throw_param("q", "q > 1 per (3)", s.q);
  if (!(s.mu1 > 0)) detail::throw_param("mu1", "mu1 > 0 per (3)", s.mu1);
  if (!(s.mu2 > 0)) detail::throw_param("mu2", "mu2 > 0 per (3)", s.mu2);
  if (!(s.mu3 >= 0)) detail::throw_param("mu3", "0 <= mu3 < inf per (3)", s.mu3);
  if (!(s.tau > 0 && s.tau < 1)) detail::throw_param("tau", "0 < tau < 1 per (4)", s.tau);
}

/// Converts the parameters to another scalar type (e.g. double -> mp50 for a recheck). The
/// conversion is exact for double -> mp50.
template <class U, class T>
SettlingParams<U> convert(const SettlingParams<T>& s) {
  return {U(s.p), U(s.q), U(s.mu1), U(s.mu2), U(s.mu3), U(s.tau)};
}

}  // namespace ppfxt::lemmas
