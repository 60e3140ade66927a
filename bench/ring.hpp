// The timing loops of the microbenchmarks (bench.cpp, bench_general_6r.cpp): each iteration
// solves the next of kRing precomputed random problems, so the optimiser cannot fold them.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

namespace geoik_bench {

constexpr int kRing = 1024;

/// One item per iteration: solve(i) on problem i of the ring, its result kept alive.
template <typename Solve> void ring(benchmark::State& state, Solve solve) {
  int i = 0;
  for (auto _ : state) {
    auto result = solve(i);
    benchmark::DoNotOptimize(result);
    i = (i + 1) % kRing;
  }
  state.SetItemsProcessed(state.iterations());
}

/// The whole ring per iteration, as one stack: solve(outputs) fills outputs; time per pose.
template <typename T, typename Solve>
void stack(benchmark::State& state, std::size_t outputs, Solve solve) {
  std::vector<T> out(outputs);
  std::vector<char> is_ls(outputs);
  for (auto _ : state) {
    solve(out.data(), reinterpret_cast<bool*>(is_ls.data()));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kRing);
}

}  // namespace geoik_bench
