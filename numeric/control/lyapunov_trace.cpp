#include "numeric/control/lyapunov_trace.hpp"

#include <cmath>

#include "lemmas/theorem1_bound.hpp"

namespace ppfxt::numeric {

namespace {

/// What lyapunov_at needs of a law that does not change along a run, formed once per run.
struct LawTerms {
  lemmas::ControlModel<double> model;
  lemmas::LawConstants<double> constants;
  explicit LawTerms(const ProposedLawParams& law)
      : model{law.model.J_alpha, law.model.L_a, law.model.m_e, law.model.g},
        constants(lemmas::law_constants<double>(law, lemmas::law_exponents<double>(law.p, law.q),
                                                model)) {}
};

LyapunovPoint lyapunov_at(const ProposedLawParams& law, const LawTerms& lt,
                          const PlantParams& plant, const Sample& s) {
  const double dbar1 = plant.d_amp;
  const lemmas::ErrorState<double> st{s.w1, s.w2, s.zeta1, s.zeta2, s.omega_hat};
  lemmas::ClosedLoopInputs<double> in;
  in.eta1 = s.eta1, in.eta2 = s.eta2, in.x1 = s.x1, in.x1d_rate = law.reference.rate(s.t);
  in.z2 = lemmas::z2_of(law.z2, s.z1, s.w1);
  in.eps_f = s.x1f - s.alpha1;
  in.dx1f = lemmas::differentiator_rates(law.k1f, law.k2f, law.mu_f, s.x1f, s.x2f, s.alpha1).x1f;
  in.d1 = disturbance(plant, s.t);
  LyapunovPoint out;
  out.V = lemmas::lyapunov_function(st, dbar1, law.lambda1);
  out.vdot = lemmas::lyapunov_rate(st, lemmas::closed_loop_rates(lt.constants, lt.model, st, in),
                                   dbar1, law.lambda1);
  out.eps_f = in.eps_f;
  return out;
}

}  // namespace

LyapunovPoint lyapunov_at(const ProposedLawParams& law, const PlantParams& plant, const Sample& s) {
  return lyapunov_at(law, LawTerms(law), plant, s);
}

lemmas::SettlingParams<double> bound40_rates_of(const lemmas::ControlGains<double>& gains,
                                                const lemmas::Ratio& p, const lemmas::Ratio& q,
                                                double mu3, double tau) {
  const double pd = p.value<double>(), qd = q.value<double>();
  const auto co = lemmas::bound39_coefficients(gains, pd, qd, lemmas::Bound39Form::corrected);
  return lemmas::bound40_rates(co, gains.lambda1, pd, qd, tau, mu3,
                               lemmas::power_mean_constant((1 + qd) / 2));
}

double LyapunovTrace::rhs40(std::size_t i) const {
  return -lemmas::bound40_decay(s40, at.at(i).V) + mu3_run;
}

LyapunovTrace lyapunov_trace(const ProposedLawParams& law, const PlantParams& plant,
                             const RunResult& run, double tau) {
  LyapunovTrace tr;
  tr.s40 = bound40_rates_of(law, law.p, law.q, 0, tau);
  tr.mu3_run = -HUGE_VAL;
  const auto& samples = run.samples;
  for (const auto& s : samples) {
    if (std::fabs(s.x1f - s.alpha1) > kEpsFLevel) tr.t1 = s.t;
  }
  tr.at.reserve(samples.size());
  const LawTerms terms(law);
  for (const auto& s : samples) {
    tr.at.push_back(lyapunov_at(law, terms, plant, s));
    if (s.t <= tr.t1) continue;
    const LyapunovPoint& pt = tr.at.back();
    const double need = pt.vdot + lemmas::bound40_decay(tr.s40, pt.V);
    ++tr.steps_after_t1;
    tr.max_abs_eps_f_after_t1 = std::max(tr.max_abs_eps_f_after_t1, std::fabs(pt.eps_f));
    if (need > tr.mu3_run) {
      tr.mu3_run = need;
      tr.t_of_mu3_run = s.t;
    }
  }
  tr.s40.mu3 = tr.mu3_run;
  return tr;
}

}  // namespace ppfxt::numeric
