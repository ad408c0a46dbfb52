#include "numeric/claims/all_claims.hpp"

namespace ppfxt::numeric {

Registry build_registry() {
  Registry r;
  register_settling_claims(r);
  register_inequality_claims(r);
  register_certified_claims(r);
  register_closed_loop_claims(r);
  return r;
}

}  // namespace ppfxt::numeric
