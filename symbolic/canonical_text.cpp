#include "symbolic/canonical_text.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace ppfxt::symbolic {

namespace {

std::string plain(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

/// Operands' canonical texts, sorted, joined by `sep`, in parentheses when there are several.
std::string joined(const GiNaC::ex& e, const char* sep) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < e.nops(); ++i) parts.push_back(canonical_text(e.op(i)));
  std::sort(parts.begin(), parts.end());
  std::string out = "(";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += sep;
    out += parts[i];
  }
  out += ")";
  return out;
}

}  // namespace

std::string canonical_text(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::add>(e)) return joined(e, "+");
  if (GiNaC::is_a<GiNaC::mul>(e)) return joined(e, "*");
  if (GiNaC::is_a<GiNaC::power>(e)) {
    std::string out = canonical_text(e.op(0));
    out += "^";
    out += canonical_text(e.op(1));
    return out;
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    std::string out = GiNaC::ex_to<GiNaC::function>(e).get_name();
    out += "(";
    for (std::size_t i = 0; i < e.nops(); ++i) {
      if (i) out += ",";
      out += canonical_text(e.op(i));
    }
    out += ")";
    return out;
  }
  return plain(e);
}

std::string canonical_fraction_text(const GiNaC::ex& e) {
  const GiNaC::ex nd = GiNaC::normal(e).numer_denom();
  GiNaC::ex num = nd.op(0).expand(), den = nd.op(1).expand();
  if (canonical_text((-den).expand()) < canonical_text(den)) {
    num = (-num).expand();
    den = (-den).expand();
  }
  std::string out = canonical_text(num);
  if (!den.is_equal(1)) {
    out += " / ";
    out += canonical_text(den);
  }
  return out;
}

}  // namespace ppfxt::symbolic
