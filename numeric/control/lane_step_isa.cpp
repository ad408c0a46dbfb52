// The lane step of numeric/control/lane_step.hpp for one instruction set: compiled three times by
// numeric/CMakeLists.txt, with PPFXT_LANE_WIDTH=8 and -mavx512f, with PPFXT_LANE_WIDTH=4 and
// -mavx2 -mfma, and with PPFXT_LANE_WIDTH=1 for the build's own target (every x86-64 processor),
// all three with -ffp-contract=off, so that every product and sum rounds on its own. The
// elementary functions are SLEEF's deterministic ones (Sleef_cinz_*: no fused multiply-add; the
// same bits from the AVX-512F, the AVX and the plain-C variant), so a run's values do not depend
// on the width it was stepped at nor on the processor. Everything defined here has internal
// linkage (the lane type is in an unnamed namespace, so are the templates instantiated with it);
// the only code shared with the rest of the program is reached through LaneHooks, and the scalar
// templates of the headers are never instantiated with double here. So no function compiled for
// AVX2 or AVX-512 can be chosen by the linker for a caller on a processor without it.
#include "numeric/control/lane_step.hpp"

#include <cmath>
#include <cstdint>
#include <numeric>

#if PPFXT_LANE_WIDTH == 8 || PPFXT_LANE_WIDTH == 4
#include <immintrin.h>
#elif PPFXT_LANE_WIDTH != 1
#error "PPFXT_LANE_WIDTH must be 1, 4 or 8"
#endif

// SLEEF's deterministic functions (libsleef; declared here, as sleef.h declares its vector
// variants only for a translation unit compiled for them). 1-ulp (u10) variants.
#define PPFXT_SLEEF_DECLARE(R, A, suffix)                                  \
  extern "C" __attribute__((const, nothrow)) R Sleef_cinz_expd##suffix(A); \
  extern "C" __attribute__((const, nothrow)) R Sleef_cinz_logd##suffix(A); \
  extern "C" __attribute__((const, nothrow)) R Sleef_cinz_sind##suffix(A); \
  extern "C" __attribute__((const, nothrow)) R Sleef_cinz_cosd##suffix(A);
#if PPFXT_LANE_WIDTH == 8
PPFXT_SLEEF_DECLARE(__m512d, __m512d, 8_u10avx512fnofma)
#define PPFXT_LANE_MATH(f) Sleef_cinz_##f##d8_u10avx512fnofma
#elif PPFXT_LANE_WIDTH == 4
PPFXT_SLEEF_DECLARE(__m256d, __m256d, 4_u10avx)
#define PPFXT_LANE_MATH(f) Sleef_cinz_##f##d4_u10avx
#else
PPFXT_SLEEF_DECLARE(double, double, 1_u10purec)
#define PPFXT_LANE_MATH(f) Sleef_cinz_##f##d1_u10purec
#endif
#undef PPFXT_SLEEF_DECLARE

namespace ppfxt::numeric::lanes {
namespace {

constexpr int VW = PPFXT_LANE_WIDTH;  ///< doubles per vector register
using V = double __attribute__((vector_size(8 * VW)));
using VI = long long __attribute__((vector_size(8 * VW)));
#if PPFXT_LANE_WIDTH == 8
using MM = __m512d;
#elif PPFXT_LANE_WIDTH == 4
using MM = __m256d;
#endif

V set1(double x) {
  V r;
  for (int i = 0; i < VW; ++i) r[i] = x;
  return r;
}
/// m ? a : b lane by lane (m: all ones or all zeros per lane).
V sel(VI m, V a, V b) { return (V)(((VI)a & m) | ((VI)b & ~m)); }
V abs_register(V x) { return sel((VI)(x < set1(0.0)), -x, x); }
/// An elementary function of SLEEF (above) on a register.
template <class F>
V call(F f, V a) {
#if PPFXT_LANE_WIDTH == 1
  return V{f(a[0])};
#else
  return reinterpret_cast<V>(f(reinterpret_cast<MM>(a)));
#endif
}
#if PPFXT_LANE_WIDTH == 8
/// The zero-masked form: GCC 12 reports the unmasked _mm512_sqrt_pd's _mm512_undefined_pd as
/// uninitialised once inlined here.
V sqrt_register(V a) { return reinterpret_cast<V>(_mm512_maskz_sqrt_pd(0xFF, (MM)a)); }
#elif PPFXT_LANE_WIDTH == 4
V sqrt_register(V a) { return reinterpret_cast<V>(_mm256_sqrt_pd((MM)a)); }
#else
V sqrt_register(V a) { return V{__builtin_sqrt(a[0])}; }
#endif

/// Vector registers per lane value. Two (two independent chains through the law for the
/// processor to overlap) measured no faster than one on Sim II's campaign: the step is bound by
/// the throughput of the vector functions, not by the latency of the law's chain.
constexpr int NV = 1;
/// Runs per group.
constexpr int W = NV * VW;
static_assert(W <= kMaxLanes);

/// W doubles, one per run: the scalar type the formulas are instantiated with.
struct Lane {
  V v[NV];
  Lane() : Lane(0.0) {}
  Lane(double x) {  // NOLINT: implicit, a constant in a formula, T(2)
    for (V& r : v) r = set1(x);
  }
};

/// f applied to each register of the arguments.
template <class F>
Lane each(const Lane& a, F f) {
  Lane r;
  for (int i = 0; i < NV; ++i) r.v[i] = f(a.v[i]);
  return r;
}
template <class F>
Lane each(const Lane& a, const Lane& b, F f) {
  Lane r;
  for (int i = 0; i < NV; ++i) r.v[i] = f(a.v[i], b.v[i]);
  return r;
}

Lane load(const double* p) {
  Lane r;
  __builtin_memcpy(&r.v, p, sizeof r.v);
  return r;
}
void store(double* p, const Lane& x) { __builtin_memcpy(p, &x.v, sizeof x.v); }

Lane operator+(const Lane& a, const Lane& b) {
  return each(a, b, [](V x, V y) { return x + y; });
}
Lane operator-(const Lane& a, const Lane& b) {
  return each(a, b, [](V x, V y) { return x - y; });
}
Lane operator*(const Lane& a, const Lane& b) {
  return each(a, b, [](V x, V y) { return x * y; });
}
Lane operator/(const Lane& a, const Lane& b) {
  return each(a, b, [](V x, V y) { return x / y; });
}
Lane operator-(const Lane& a) {
  return each(a, [](V x) { return -x; });
}

Lane abs(const Lane& x) { return each(x, abs_register); }
Lane sqrt(const Lane& x) { return each(x, sqrt_register); }
Lane exp(const Lane& x) {
  return each(x, [](V a) { return call(PPFXT_LANE_MATH(exp), a); });
}
Lane log(const Lane& x) {
  return each(x, [](V a) { return call(PPFXT_LANE_MATH(log), a); });
}
Lane sin(const Lane& x) {
  return each(x, [](V a) { return call(PPFXT_LANE_MATH(sin), a); });
}
Lane cos(const Lane& x) {
  return each(x, [](V a) { return call(PPFXT_LANE_MATH(cos), a); });
}
/// x < y ? a : b lane by lane.
Lane select_less(const Lane& x, const Lane& y, const Lane& a, const Lane& b) {
  Lane r;
  for (int i = 0; i < NV; ++i) r.v[i] = sel((VI)(x.v[i] < y.v[i]), a.v[i], b.v[i]);
  return r;
}
/// sgn of (34), lane by lane (lemmas::sign_of).
Lane sign_of(const Lane& x) {
  const Lane zero(0.0);
  return select_less(zero, x, Lane(1.0), select_less(x, zero, Lane(-1.0), zero));
}

}  // namespace
}  // namespace ppfxt::numeric::lanes

namespace ppfxt::lemmas {

using numeric::lanes::Lane;

template <>
inline constexpr bool is_numeric_scalar_v<Lane> = true;

/// sign(x)|x|^r lane by lane as exp(r ln|x|): the double hook's shared-logarithm form
/// (lemmas/signed_power.hpp) for every base (|x| = 0 gives exp(-inf) = 0, inf/NaN pass on).
template <>
struct SignedPowerOps<Lane> {
  static Lane with_sign(const Lane& x, const Lane& y, bool odd) {
    if (!odd) return y;
    return numeric::lanes::select_less(x, Lane(0.0), -y, y);
  }
  static Lane pow1(const Lane& x, const SignedPower<Lane>& r) {
    return with_sign(x, exp(r.exponent * log(abs(x))), r.odd_numerator);
  }
  /// x^a and x^b of one base. With the exact ratios a = i/d, b = j/d over one denominator d
  /// (lane_constants puts p, q, 1 + 2p over theirs: 9/15, 25/15, 33/15 for the paper's) and
  /// i, j <= kMaxRootPower: one root s = |x|^(1/d) = exp(ln|x| / d), then s^i and s^j by
  /// squarings (one exp where the double hook takes two; relative error about (i + 2) times that
  /// of s, 1e-14 for i = 33). Otherwise exp(a ln|x|) and exp(b ln|x|), the double hook's form.
  static void pow2(const Lane& x, const SignedPower<Lane>& a, const SignedPower<Lane>& b, Lane& xa,
                   Lane& xb) {
    const Lane l = log(abs(x));
    const std::int64_t d = a.den, i = a.num, j = b.num;
    if (d <= 0 || b.den != d || i <= 0 || j <= 0 || i > kMaxRootPower || j > kMaxRootPower) {
      xa = with_sign(x, exp(a.exponent * l), a.odd_numerator);
      xb = with_sign(x, exp(b.exponent * l), b.odd_numerator);
      return;
    }
    Lane square = exp(l * Lane(1.0 / static_cast<double>(d)));  // s, then s^2, s^4, ...
    Lane ya(1.0), yb(1.0);
    const std::int64_t top = i > j ? i : j;
    for (std::int64_t bit = 1; bit <= top; bit <<= 1) {
      if (i & bit) ya = (i & (bit - 1)) ? ya * square : square;  // the lowest set bit starts
      if (j & bit) yb = (j & (bit - 1)) ? yb * square : square;
      if ((bit << 1) <= top) square = square * square;
    }
    xa = with_sign(x, ya, a.odd_numerator);
    xb = with_sign(x, yb, b.odd_numerator);
  }
  /// The largest integer power taken by squarings in pow2.
  static constexpr std::int64_t kMaxRootPower = 64;
  static Lane abs_pow_plus_one(const Lane& x, const Lane& x_r, const SignedPower<Lane>&) {
    return abs(x) * abs(x_r);
  }
};

}  // namespace ppfxt::lemmas

namespace ppfxt::numeric::lanes {
namespace {

/// The law's constants in lanes (every lane the same value).
lemmas::LawConstants<Lane> lane_constants(const lemmas::LawConstants<double>& c) {
  lemmas::LawConstants<Lane> r;
  r.gains = lemmas::gains_as<Lane>(c.gains);
  // The three exponents over their least common denominator, the one root of
  // SignedPowerOps<Lane>::pow2 (0/0, its two-exp form, where a ratio is not known).
  const lemmas::LawExponents<double>& e = c.pow;
  std::int64_t d = 0;
  const auto small = [](std::int64_t den) {
    return den > 0 && den <= lemmas::SignedPowerOps<Lane>::kMaxRootPower;
  };
  if (small(e.p.den) && small(e.q.den) && small(e.one_plus_2p.den)) {
    d = std::lcm(std::lcm(e.p.den, e.q.den), e.one_plus_2p.den);
  }
  const auto power = [d](const lemmas::SignedPower<double>& s) {
    const std::int64_t num = d > 0 ? s.num * (d / s.den) : 0;
    return lemmas::SignedPower<Lane>{Lane(s.exponent), s.odd_numerator, num, d};
  };
  r.pow = {power(e.p), power(e.q), power(e.one_plus_2p)};
  r.delta1_sq = c.delta1_sq, r.epsilon1_sq = c.epsilon1_sq;
  r.delta2_sq = c.delta2_sq, r.epsilon2_sq = c.epsilon2_sq;
  r.input_gain = c.input_gain, r.gravity_coeff = c.gravity_coeff;
  return r;
}

StepStatus worse(StepStatus a, StepStatus b) {
  return static_cast<int>(a) >= static_cast<int>(b) ? a : b;
}

/// The closed-loop right-hand side of W lanes: the law (with the measurement the hooks give) and
/// the plant (1) of each lane.
class LaneRhs {
 public:
  LaneRhs(const LaneProblem& p, const LaneHooks& h)
      : p_(p), h_(h), law_(lane_constants(p.constants)) {
    cfb_.k1 = p.cfb.k1, cfb_.k2 = p.cfb.k2, cfb_.omega_c = p.cfb.omega_c;
    cfb_.zeta_c = p.cfb.zeta_c, cfb_.input_gain = p.cfb.input_gain;
    cfb_.gravity_coeff = p.cfb.gravity_coeff;
    double J[W], La[W], me[W], g[W], amp[W], freq[W], phase[W];
    for (int k = 0; k < W; ++k) {
      const PlantParams& pl = p.plant[k < p.lanes ? k : 0];  // spare lanes repeat lane 0
      J[k] = pl.J_alpha, La[k] = pl.L_a, me[k] = pl.m_e, g[k] = pl.g;
      amp[k] = pl.d_amp, freq[k] = pl.d_freq, phase[k] = pl.d_phase;
    }
    J_ = load(J), La_ = load(La), me_ = load(me), g_ = load(g);
    amp_ = load(amp), freq_ = load(freq), phase_ = load(phase);
  }

  /// The measurement at t: the hook's, kept until its hold interval ends.
  void measure(double t) {
    if (t >= noise_from_ && t < noise_until_) return;
    double n1[W] = {}, n2[W] = {};
    noise_until_ = h_.measure(h_.ctx, t, n1, n2);
    noise_from_ = t;
    n1_ = load(n1), n2_ = load(n2);
  }

  /// x1d and its rate at stage time t, reference point j (lane_step.hpp) if it is t's.
  void reference(double t, std::uint64_t j, double& x1d, double& rate) const {
    if (j < p_.reference_point_count && p_.reference_points[j].t == t) {
      x1d = p_.reference_points[j].x1d, rate = p_.reference_points[j].rate;
      return;
    }
    h_.reference(h_.ctx, t, &x1d, &rate);
  }

  /// dx = f(t, x) lane by lane at reference point j; status[k] of each lane; the law's outputs
  /// into rows if set. Flattened: every formula it calls is inlined into it (measured 3 % faster
  /// than GCC's own choice, which kept lemmas::smoothing out of line).
  [[gnu::flatten]] void eval(double t, std::uint64_t j, const Lane* x, Lane* dx, StepStatus* status,
                             LaneRow* rows) {
    double x1d = 0, rate = 0;
    measure(t);
    reference(t, j, x1d, rate);
    const Lane xm1 = x[0] + n1_, xm2 = x[1] + n2_;
    const Lane e1 = xm1 - Lane(x1d);
    for (int k = 0; k < W; ++k) status[k] = StepStatus::ok;
    Lane u1, sum;
    if (p_.law == LaneLaw::cfb) {
      const CfbTerms<Lane> o = cfb_law(cfb_, e1, Lane(rate), xm1, xm2, x[2], x[3], x[4]);
      dx[2] = o.dx1c, dx[3] = o.dx2c, dx[4] = o.dxi1, dx[5] = Lane(0.0), dx[6] = Lane(0.0);
      u1 = o.u1;
      sum = o.u1 + o.dx1c + o.dx2c + o.dxi1;
      if (rows) {
        double v[6][W];
        store(v[0], e1), store(v[1], o.u1), store(v[2], o.alpha1), store(v[3], o.v1);
        store(v[4], o.e2);
        for (int k = 0; k < p_.lanes; ++k) {
          LaneRow& r = rows[k];
          r.z1 = v[0][k], r.u1 = v[1][k], r.alpha1 = v[2][k], r.w1 = v[3][k], r.w2 = v[4][k];
          r.omega_hat = 0, r.zeta2 = 0, r.eta1 = 1, r.eta2 = 0;
        }
      }
    } else {
      lemmas::FunnelTerms<Lane> f{e1, Lane(1.0), Lane(0.0)};
      if (p_.law == LaneLaw::proposed) {
        // The eta kernel of (21)-(31) lane by lane: the generated scalar kernel of each run
        // (its codes and values are those of the scalar step, whatever the width).
        double ev[W], z[W], a[W], b[W];
        store(ev, e1);
        for (int k = 0; k < p_.lanes; ++k) {
          double o[3] = {0, 0, 0};
          status[k] = h_.scalar_eta(h_.ctx, k, t, ev[k], o);
          z[k] = o[0], a[k] = o[1], b[k] = o[2];
        }
        for (int k = p_.lanes; k < W; ++k) z[k] = 0, a[k] = 1, b[k] = 0;
        f = {load(z), load(a), load(b)};
      }
      const lemmas::LawState<Lane> s{x[2], x[3], x[4], x[5], x[6]};
      lemmas::LawOutput<Lane> o;
      lemmas::proposed_law(law_, p_.z2, f, Lane(rate), xm1, xm2, s, o);
      dx[2] = o.dot.x1f, dx[3] = o.dot.x2f, dx[4] = o.dot.zeta1, dx[5] = o.dot.zeta2;
      dx[6] = o.dot.omega_hat;
      u1 = o.u1;
      sum = o.u1 + o.dot.x1f + o.dot.x2f + o.dot.zeta1 + o.dot.zeta2 + o.dot.omega_hat + o.alpha1;
      if (rows) {
        double v[7][W];
        store(v[0], f.z1), store(v[1], o.u1), store(v[2], o.alpha1), store(v[3], o.w1);
        store(v[4], o.w2), store(v[5], f.eta1), store(v[6], f.eta2);
        for (int k = 0; k < p_.lanes; ++k) {
          LaneRow& r = rows[k];
          r.z1 = v[0][k], r.u1 = v[1][k], r.alpha1 = v[2][k], r.w1 = v[3][k], r.w2 = v[4][k];
          r.eta1 = v[5][k], r.eta2 = v[6][k];
        }
      }
    }
    if (rows) {
      for (int k = 0; k < p_.lanes; ++k) rows[k].x1d = x1d;
    }
    dx[7] = u1 * u1;
    double sums[W];
    store(sums, sum);
    for (int k = 0; k < p_.lanes; ++k) {
      // One sum is non-finite iff some term is (the scalar step's test).
      if (status[k] == StepStatus::ok && !__builtin_isfinite(sums[k])) {
        status[k] = StepStatus::non_finite;
      }
    }
    const Lane d1 = disturbance_at(amp_, freq_, phase_, Lane(t));
    dx[0] = x[1];
    dx[1] = elevation_acceleration(J_, La_, me_, g_, u1, x[0], d1);
  }

 private:
  const LaneProblem& p_;
  const LaneHooks& h_;
  lemmas::LawConstants<Lane> law_;
  CfbConstants<Lane> cfb_;
  Lane J_, La_, me_, g_, amp_, freq_, phase_;
  double noise_from_ = 0, noise_until_ = -1;  ///< the held measurement's times, none at first
  Lane n1_, n2_;
};

/// The rows of an accepted point: the state, the outputs eval() wrote, the statuses. The
/// proposed law's state slots 5, 6 are zeta2 and Omega_hat; cfb leaves them 0 (as its rows).
void finish_rows(const LaneProblem& p, const Lane* x, const StepStatus* status,
                 const StepStatus* stage, LaneRow* rows) {
  double v[kStateSize][W];
  for (int i = 0; i < kStateSize; ++i) store(v[i], x[i]);
  for (int k = 0; k < p.lanes; ++k) {
    LaneRow& r = rows[k];
    r.x1 = v[0][k], r.x2 = v[1][k], r.cost = v[7][k];
    r.x1f = v[2][k], r.x2f = v[3][k], r.zeta1 = v[4][k];
    if (p.law != LaneLaw::cfb) r.zeta2 = v[5][k], r.omega_hat = v[6][k];
    r.status = status[k];
    r.stage_status = stage[k];
  }
}

void run(const LaneProblem& p, const LaneHooks& h) {
  LaneRhs f(p, h);
  Lane x[kStateSize], k1[kStateSize], k2[kStateSize], k3[kStateSize], k4[kStateSize],
      xt[kStateSize];
  for (int i = 0; i < kStateSize; ++i) {
    double v[W];
    for (int k = 0; k < W; ++k) v[k] = p.x0[k < p.lanes ? k : 0][i];
    x[i] = load(v);
  }
  LaneRow rows[kMaxLanes] = {};
  StepStatus st[W], stage[W], s2[W], s3[W], s4[W];
  for (int k = 0; k < W; ++k) stage[k] = StepStatus::ok;
  double t = 0;
  f.eval(t, 0, x, k1, st, rows);
  finish_rows(p, x, st, stage, rows);
  if (!h.record(h.ctx, t, rows)) return;
  for (std::uint64_t i = 0; i < p.steps; ++i) {
    // Classical RK4 with the coefficients and stage times of Boost.Odeint's runge_kutta4.
    const double t_next = static_cast<double>(i + 1) * p.step;
    const double dt = t_next - t;
    const Lane half(0.5 * dt), sixth(dt * (1.0 / 6.0)), third(dt * (1.0 / 3.0)), full(dt);
    for (int j = 0; j < kStateSize; ++j) xt[j] = x[j] + half * k1[j];
    f.eval(t + 0.5 * dt, 2 * i + 1, xt, k2, s2, nullptr);
    for (int j = 0; j < kStateSize; ++j) xt[j] = x[j] + half * k2[j];
    f.eval(t + 0.5 * dt, 2 * i + 1, xt, k3, s3, nullptr);
    for (int j = 0; j < kStateSize; ++j) xt[j] = x[j] + full * k3[j];
    f.eval(t + dt, 2 * i + 2, xt, k4, s4, nullptr);
    for (int j = 0; j < kStateSize; ++j) {
      x[j] = x[j] + sixth * k1[j] + third * k2[j] + third * k3[j] + sixth * k4[j];
    }
    for (int k = 0; k < W; ++k) stage[k] = worse(s2[k], worse(s3[k], s4[k]));
    t = t_next;
    f.eval(t, 2 * i + 2, x, k1, st, rows);
    finish_rows(p, x, st, stage, rows);
    if (!h.record(h.ctx, t, rows)) break;
  }
}

}  // namespace

#if PPFXT_LANE_WIDTH == 8
void run_lanes_avx512(const LaneProblem& p, const LaneHooks& h) noexcept { run(p, h); }
int lanes_of_avx512() noexcept { return W; }
#elif PPFXT_LANE_WIDTH == 4
void run_lanes_avx2(const LaneProblem& p, const LaneHooks& h) noexcept { run(p, h); }
int lanes_of_avx2() noexcept { return W; }
#else
void run_lanes_one(const LaneProblem& p, const LaneHooks& h) noexcept { run(p, h); }
#endif

}  // namespace ppfxt::numeric::lanes
