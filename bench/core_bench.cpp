// SPDX-License-Identifier: MIT
/// bench/core_bench.cpp — the cost of analysing one matrix, and of axis-angle extraction beside
/// Eigen's AngleAxisd(Matrix3d) on the same inputs.
///
/// Inputs are a fixed set of pre-generated random rotations, visited in turn, so that branch
/// prediction cannot learn one matrix. The target for analyze() is < 1 µs per matrix.

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <random>
#include <vector>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"

namespace {

using rotviz::core::analyze;
using rotviz::core::axis_angle_from_rotation;

constexpr std::size_t kInputs = 1024;  // power of two: the index wraps with a mask

const std::vector<Eigen::Matrix3d>& rotations() {
  static const std::vector<Eigen::Matrix3d> inputs = [] {
    std::mt19937_64 rng(0x5eed'0115ULL);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<Eigen::Matrix3d> v;
    v.reserve(kInputs);
    for (std::size_t i = 0; i < kInputs; ++i) {
      v.push_back(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix());
    }
    return v;
  }();
  return inputs;
}

void BM_Analyze(benchmark::State& state) {
  const auto& in = rotations();
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = analyze(in[i++ & (kInputs - 1)]);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Analyze);

void BM_AnalyzeWithPoint(benchmark::State& state) {
  const auto& in = rotations();
  const Eigen::Vector3d v0(0.3, -1.2, 0.8);
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = analyze(in[i++ & (kInputs - 1)], v0);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AnalyzeWithPoint);

void BM_AxisAngle_Core(benchmark::State& state) {
  const auto& in = rotations();
  std::size_t i = 0;
  for (auto _ : state) {
    auto aa = axis_angle_from_rotation(in[i++ & (kInputs - 1)]);
    benchmark::DoNotOptimize(aa);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AxisAngle_Core);

void BM_AxisAngle_Eigen(benchmark::State& state) {
  const auto& in = rotations();
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::AngleAxisd aa(in[i++ & (kInputs - 1)]);
    benchmark::DoNotOptimize(aa);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AxisAngle_Eigen);

}  // namespace

BENCHMARK_MAIN();
