// Shared by the tests of the settling-time claims (tests/numeric/claims/settling_*_test.cpp):
// run contexts with a fixed seed, and one registered claim run on a small sample count.
#pragma once

#include <cstdint>
#include <string_view>

#include <gtest/gtest.h>

#include "numeric/claims/all_claims.hpp"
#include "numeric/engine/claim.hpp"

namespace ppfxt::numeric {

/// Seed 4242 on `threads` threads and `shard`.
inline RunContext ctx_with(unsigned threads, Shard shard = {}) {
  RunContext c;
  c.seed = 4242;
  c.threads = threads;
  c.shard = shard;
  return c;
}

/// Two threads, `samples` samples, the streams of claim `claim`.
inline RunContext ctx_samples(std::uint64_t samples, std::string_view claim) {
  RunContext c = ctx_with(2).for_claim(claim);
  c.samples = samples;
  return c;
}

/// The registered claim `id` run on `samples` samples (default seed).
inline ClaimRecord run_one(const char* id, std::uint64_t samples) {
  Registry r;
  register_settling_claims(r);
  RunContext ctx;
  ctx.samples = samples;
  auto recs = r.run(ctx, id);
  EXPECT_EQ(recs.size(), 1u) << id;
  return recs.at(0);
}

}  // namespace ppfxt::numeric
