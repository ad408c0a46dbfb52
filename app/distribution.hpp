// A campaign split across the processes of one job (`ppfxt-mpi`, app/mpi_main.cpp): process r
// of K runs shard r/K of `verify` or `montecarlo` exactly as `--shard r/K` would, holds the
// shard's report in memory instead of writing it, and hands it to gather(); the writing process
// (rank 0) receives every shard's report, in rank order, and merges them with the merge of
// `ppfxt merge` (app/merge.hpp) -- there is no second reduction. The other processes write
// nothing.
// The commands consult distribution(): null (the default, `ppfxt`) runs the campaign alone. An
// error on any process ends the whole job (app/mpi_main.cpp aborts it with the exit code).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "numeric/engine/claim.hpp"

namespace ppfxt::app {

struct Distribution {
  numeric::Shard shard;  ///< this process's shard: {rank, size}
  bool writes = false;   ///< this process merges and writes the report (rank 0)
  /// Collective: every process passes its shard's report text; the writer gets all of them in
  /// rank order, the others an empty vector.
  std::function<std::vector<std::string>(const std::string&)> gather;
};

/// The distribution in effect (null: a single process).
Distribution* distribution();
/// Installs `d` (app/mpi_main.cpp, before the command line is parsed); null removes it.
void set_distribution(Distribution* d);

}  // namespace ppfxt::app
