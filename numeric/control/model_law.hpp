// A funnel K_l, K_u and barrier z1 from a user's model file (symbolic/model.hpp) in place of a
// built-in PF (21)-(28) x UBF (29)/(30)/ppc pair: the model's kernel, compiled at run time
// (symbolic/model_runtime.hpp), reached through function pointers with the runtime ABI of
// symbolic/model_codegen.hpp (generate_model_runtime_source):
// clang-format off
//   eta(params, t, e1, out)   the kernel's code (PPFXT_OK, PPFXT_OUTSIDE_FUNNEL,
//                             PPFXT_INVALID_PARAMETER, PPFXT_NOT_REPRESENTABLE,
//                             PPFXT_FUNNEL_CROSSED of ppfxt_eta.h);
//                             with PPFXT_OK out[0..4] = z1, eta1 = dz1/de1, eta2 = dz1/dt (31),
//                             K_l(t), K_u(t), all finite
//   funnel(params, t, K)      K[0] = K_l(t), K[1] = K_u(t) (code PPFXT_OK) or a non-zero code
//   invalid(params, t, e1)    the name of the first input outside the kernel's domain, or null
// clang-format on
// params[] is in the model's parameter order; params[initial] is e1(0), set per run from the
// run's own e1(0) = x1(0) - x1d(0) (with_e0). This header needs no GiNaC and no compiler: the
// numeric library only calls the pointers; the app binds them (studies/model_scenario.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ppfxt::numeric {

/// The entry points of one loaded model kernel (the runtime ABI above).
struct ModelKernel {
  using EtaFn = int (*)(const double* params, double t, double e1, double* out);
  using FunnelFn = int (*)(const double* params, double t, double* K);
  using InvalidFn = const char* (*)(const double* params, double t, double e1);
  /// The number of doubles eta() writes: z1, eta1, eta2, K_l, K_u.
  static constexpr std::size_t kEtaOutputs = 5;
  std::string name;  ///< the model's name
  std::string file;  ///< the model file
  EtaFn eta = nullptr;
  FunnelFn funnel = nullptr;
  InvalidFn invalid = nullptr;
  std::shared_ptr<const void> library;  ///< keeps the shared object loaded
};

/// One run's model law: the kernel and its parameter values.
struct ModelLaw {
  std::shared_ptr<const ModelKernel> kernel;
  std::vector<std::string> parameters;  ///< names, in params[] order
  std::vector<double> params;           ///< values; params[initial] is replaced by e1(0)
  std::size_t initial = 0;              ///< the index of e1(0)
  std::size_t settling = 0;             ///< the index of Ts
  /// params with params[initial] = e0.
  std::vector<double> with_e0(double e0) const {
    std::vector<double> p = params;
    p[initial] = e0;
    return p;
  }
  /// Every axiom of `ppfxt model check` at with_e0(e0): returns where each holds or is
  /// certified, throws std::invalid_argument naming the axiom, its verdict and its evidence
  /// otherwise. Set by the app that bound the kernel (studies/model_scenario.hpp), which checked it
  /// at the scenario's own e1(0); a campaign that draws e1(0) calls it for each drawn value.
  /// Thread-safe. Empty: nothing can check (then a campaign refuses to draw e1(0)).
  std::function<void(double e0)> check_axioms;
};

}  // namespace ppfxt::numeric
