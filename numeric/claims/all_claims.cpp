#include "numeric/claims/all_claims.hpp"

#include "numeric/claims/funnel_order.hpp"
#include "numeric/claims/identities.hpp"
#include "numeric/claims/inequality_lemma5_6.hpp"
#include "numeric/claims/inequality_lemma7.hpp"
#include "numeric/claims/inequality_lemma8.hpp"
#include "numeric/claims/robustness.hpp"
#include "numeric/claims/settling_lemma1.hpp"
#include "numeric/claims/settling_lemma2_3.hpp"
#include "numeric/claims/settling_lemma4.hpp"
#include "numeric/claims/theorem1_proof.hpp"
#include "numeric/claims/theorem1_statement.hpp"

namespace ppfxt::numeric {

void register_settling_claims(Registry& r) {
  settling::register_lemma1_claims(r);
  settling::register_lemma2_3_claims(r);
  settling::register_lemma4_claims(r);
}

void register_inequality_claims(Registry& r) {
  inequalities::register_lemma5_6_claims(r);
  inequalities::register_lemma7_claims(r);
  inequalities::register_lemma8_claims(r);
}

Registry build_registry() {
  Registry r;
  register_settling_claims(r);
  register_inequality_claims(r);
  register_certified_claims(r);
  register_funnel_order_claims(r);
  register_closed_loop_claims(r);
  theorem1::register_theorem1_proof_claims(r);
  register_theorem1_statement_claims(r);
  register_robustness_claims(r);
  symbolic::register_symbolic_claims(r);
  return r;
}

}  // namespace ppfxt::numeric
