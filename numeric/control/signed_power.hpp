// The double powers sign(x)|x|^r of the controller step, for numeric/ users: the convention, the
// shared-logarithm pair and their preconditions are those of lemmas/signed_power.hpp.
#pragma once

#include "lemmas/signed_power.hpp"

namespace ppfxt::numeric {

/// x -> x^r for a positive rational r with odd denominator (double).
using SignedPower = lemmas::SignedPower<double>;
using lemmas::signed_power_pair;

}  // namespace ppfxt::numeric
