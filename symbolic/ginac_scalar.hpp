// GiNaC::ex as a scalar of the lemmas/ templates: the ScalarOps<T> operations ADL cannot give
// (pi, Gamma). max/min have no symbolic meaning and throw std::domain_error (compare the two
// branches separately instead).
#pragma once

#include <ginac/ginac.h>

#include <stdexcept>

#include "lemmas/scalar.hpp"

namespace ppfxt {

template <>
struct ScalarOps<GiNaC::ex> {
  static GiNaC::ex pi() { return GiNaC::Pi; }
  static GiNaC::ex tgamma(const GiNaC::ex& x) { return GiNaC::tgamma(x); }
  static GiNaC::ex max(const GiNaC::ex&, const GiNaC::ex&) {
    throw std::domain_error("max of symbolic expressions: compare the branches separately");
  }
  static GiNaC::ex min(const GiNaC::ex&, const GiNaC::ex&) {
    throw std::domain_error("min of symbolic expressions: compare the branches separately");
  }
};

}  // namespace ppfxt
