// easy::monte_carlo_mpi under mpirun (tests/analysis/monte_carlo_mpi_test.cmake runs it on 1, 2
// and 3 ranks): rank 0 gets, bit for bit, the table and histories of the threaded campaign.
#include "easy/analysis/monte_carlo_mpi.hpp"

#include <gtest/gtest.h>

#include <mpi.h>

#include <chrono>
#include <thread>

#include "monte_carlo_test_model.hpp"

namespace {

using namespace monte_carlo_test;

class mpi_environment : public ::testing::Environment {
 public:
  void SetUp() override {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  void TearDown() override { MPI_Finalize(); }
};
[[maybe_unused]] ::testing::Environment* const environment =
    ::testing::AddGlobalTestEnvironment(new mpi_environment);

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int ranks() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

/// run_step, 20 ms slower per run on the last rank (when there are three or more): the other
/// worker finishes first and asks for work in the next campaign while rank 0 still serves this one.
struct slow_on_last_rank {
  std::vector<double> operator()(sys_t& sys, easy::monte_carlo_run& run) const {
    if (ranks() >= 3 && rank() == ranks() - 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return run_step{}(sys, run);
  }
};

void expect_same(const easy::monte_carlo_result& mpi, const easy::monte_carlo_result& threaded) {
  if (rank() != 0) {
    EXPECT_TRUE(mpi.runs.empty());  // the other ranks return no runs
    return;
  }
  ASSERT_EQ(mpi.runs.size(), threaded.runs.size());
  EXPECT_EQ(mpi.csv(), threaded.csv());
  std::size_t histories = 0;
  for (std::size_t i = 0; i < mpi.runs.size(); ++i) {
    ASSERT_EQ(mpi.runs[i].history.has_value(), threaded.runs[i].history.has_value()) << i;
    if (!mpi.runs[i].history) continue;
    ++histories;
    const auto& a = *mpi.runs[i].history;
    const auto& b = *threaded.runs[i].history;
    EXPECT_EQ(a.names(), b.names());
    EXPECT_EQ(a.units(), b.units());
    EXPECT_EQ(a.time(), b.time());
    for (std::size_t c = 0; c < a.columns(); ++c) EXPECT_EQ(a.column(c), b.column(c));
  }
  EXPECT_GT(histories, 0u);
}

TEST(MonteCarloMpi, RankZeroGetsTheThreadedResultsForAnyChunkSize) {
  const auto proto = prototype();
  const auto threaded = easy::monte_carlo(proto, mixed_spec(50, 1), run_step{});
  EXPECT_GT(threaded.failures(), 0u);  // failed runs travel too
  for (std::size_t chunk : {1u, 7u, 0u}) {
    SCOPED_TRACE(chunk);
    expect_same(easy::monte_carlo_mpi(proto, mixed_spec(50, 1), run_step{}, MPI_COMM_WORLD, chunk), threaded);
  }
}

TEST(MonteCarloMpi, TwoThreadsPerRankGiveTheSameResults) {
  const auto proto = prototype();
  const auto threaded = easy::monte_carlo(proto, mixed_spec(40, 3), run_step{});
  expect_same(easy::monte_carlo_mpi(proto, mixed_spec(40, 2), run_step{}, MPI_COMM_WORLD, 3), threaded);
}

// Regression (CI, 2026-12-18): back-to-back campaigns shared one communicator, and rank 0 took a
// fast rank's request for the second campaign as that rank's end of the first: it stopped
// serving with a slow rank's chunk outstanding ("7 runs are missing"), and that chunk arrived
// in the next campaign ("run 7 twice").
TEST(MonteCarloMpi, BackToBackCampaignsWithASlowRankKeepTheirRuns) {
  const auto proto = prototype();
  const auto threaded = easy::monte_carlo(proto, mixed_spec(12, 1), run_step{});
  for (int campaign = 0; campaign < 3; ++campaign) {
    SCOPED_TRACE(campaign);
    expect_same(easy::monte_carlo_mpi(proto, mixed_spec(12, 1), slow_on_last_rank{}, MPI_COMM_WORLD, 1), threaded);
  }
}

TEST(MonteCarloMpi, MoreRanksThanRunsIsFine) {
  const auto proto = prototype();
  auto spec = mixed_spec(1, 1);
  spec.keep_histories = {};
  const auto threaded = easy::monte_carlo(proto, spec, run_step{});
  const auto mpi = easy::monte_carlo_mpi(proto, spec, run_step{});
  if (rank() == 0) {
    EXPECT_EQ(mpi.csv(), threaded.csv());
  }
}

}  // namespace
