// Text of a GiNaC expression that is the same in every process. GiNaC orders the operands of a
// sum or product by hash values that include the address of a class-info object, so its own
// printing (and with it a report's evidence) changes with the address layout of the run.
// canonical_text prints sums and products with their operands sorted by their own canonical
// text, recursively; everything else as GiNaC prints it.
#pragma once

#include <string>

#include <ginac/ginac.h>

namespace ppfxt::symbolic {

std::string canonical_text(const GiNaC::ex& e);

/// A residual as one fraction N/D with N and D expanded and the overall sign fixed by the text
/// (GiNaC's normal() may hand back -N/-D depending on its term order), canonically printed.
std::string canonical_fraction_text(const GiNaC::ex& e);

}  // namespace ppfxt::symbolic
