// ppfxt-mpi: `verify` and `montecarlo` split across the processes of an MPI job
// (`mpirun -np K ppfxt-mpi verify ...`). Rank r runs shard r/K exactly as `ppfxt ... --shard r/K`
// would; rank 0 receives every shard's report and merges them with the merge of `ppfxt merge`
// (app/distribution.hpp, app/merge.hpp), then writes --out and prints as the single run does.
// The report is the single-process run's for the same seed, timings aside. The work divides:
// rank r evaluates the samples i % K == r of every sampled claim (its campaigns' states go to
// rank 0, which replays them: numeric/engine/campaign_state.hpp); a claim without samples is
// computed whole on every rank. Use `--threads 1` with one rank per core. The options are
// those of ppfxt's subcommands, except --shard (the rank and the job size set it).
// Exit codes as ppfxt: 0 done, 1 --strict and a claim fails, 2 bad input, 3 internal error. An
// error on one rank aborts the job (MPI_Abort) with the code; command-line errors, seen by every
// rank alike, end each rank normally and only rank 0 prints them.
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/cli.hpp"
#include "app/distribution.hpp"
#include "app/exit_status.hpp"

namespace {

using ppfxt::app::kBadInput;
using ppfxt::app::kDone;
using ppfxt::app::kInternalError;

/// Largest message of one MPI call: the counts are int, so a report is sent in pieces of 2^30.
constexpr std::uint64_t kChunkBytes = std::uint64_t{1} << 30;
/// Tags of the two messages of a report: its size, then its bytes.
constexpr int kSizeTag = 1, kBytesTag = 2;

/// Every rank's text on rank 0 in rank order (empty elsewhere), sent point to point in chunks.
std::vector<std::string> gather_texts(const std::string& mine, int rank, int size) {
  if (rank != 0) {
    std::uint64_t n = mine.size();
    MPI_Send(&n, 1, MPI_UINT64_T, 0, kSizeTag, MPI_COMM_WORLD);
    for (std::uint64_t off = 0; off < n; off += kChunkBytes) {
      const int len = static_cast<int>(std::min(kChunkBytes, n - off));
      MPI_Send(mine.data() + off, len, MPI_CHAR, 0, kBytesTag, MPI_COMM_WORLD);
    }
    return {};
  }
  std::vector<std::string> all(static_cast<std::size_t>(size));
  all[0] = mine;
  for (int r = 1; r < size; ++r) {
    std::uint64_t n = 0;
    MPI_Recv(&n, 1, MPI_UINT64_T, r, kSizeTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    std::string& text = all[static_cast<std::size_t>(r)];
    text.resize(n);
    for (std::uint64_t off = 0; off < n; off += kChunkBytes) {
      const int len = static_cast<int>(std::min(kChunkBytes, n - off));
      MPI_Recv(text.data() + off, len, MPI_CHAR, r, kBytesTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
  }
  return all;
}

int run(int argc, char** argv, int rank) {
  using namespace ppfxt::app;
  CLI::App root{"ppfxt-mpi: ppfxt verify and montecarlo split across the ranks of an MPI job"};
  root.require_subcommand(1);
  root.set_version_flag("--version", PPFXT_VERSION);
  std::vector<Command> commands{add_verify_command(root), add_montecarlo_command(root)};
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Every rank parses the same words: rank 0 speaks for all.
    if (rank == 0) return root.exit(e) == 0 ? kDone : kBadInput;
    return e.get_exit_code() == 0 ? kDone : kBadInput;
  }
  for (auto& c : commands) {
    if (c.app->parsed()) return c.run();
  }
  return kBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ppfxt::app::Distribution d;
  d.shard = {static_cast<std::uint64_t>(rank), static_cast<std::uint64_t>(size)};
  d.writes = rank == 0;
  d.gather = [rank, size](const std::string& mine) { return gather_texts(mine, rank, size); };
  ppfxt::app::set_distribution(&d);
  int code = kInternalError;
  try {
    code = run(argc, argv, rank);
  } catch (const std::exception& e) {
    code = ppfxt::app::exit_code_of(e) == kBadInput ? kBadInput : kInternalError;
    fmt::print(stderr, "ppfxt-mpi (rank {} of {}): {}{}\n", rank, size,
               code == kBadInput ? "" : "internal error: ", ppfxt::app::printable(e.what()));
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  std::fflush(stdout);
  MPI_Finalize();
  return code;
}
