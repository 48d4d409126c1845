// sinew_bench's main: Google Benchmark over every registered kernel, or, with
//   --count=<Measure>/<model>/<engine> [--iterations=N]   (N defaults to 1000)
// N plain calls of one kernel and nothing else, for instruction counts:
//   valgrind --tool=callgrind sinew_bench --count=ForwardDynamics/chain10/sinew --iterations=1000
// (run twice with different N and divide the difference to remove the set-up).
// Every Google Benchmark flag works as usual (--benchmark_filter, --benchmark_format=json, ...).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "bench/BenchKernel.h"

namespace {

using sinew::bench::Kernel;
using sinew::bench::kernelRegistry;

/// One kernel per name, made on first use (outside the timed loop) and kept.
Kernel& cachedKernel(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Kernel>> kernels;
  std::unique_ptr<Kernel>& k = kernels[name];
  if (!k) k = kernelRegistry().factories.at(name)();
  return *k;
}

int runCount(const std::string& name, long iterations) {
  if (!kernelRegistry().factories.count(name)) {
    std::fprintf(stderr, "sinew_bench: unknown kernel '%s'; run with --benchmark_list_tests\n",
                 name.c_str());
    return 1;
  }
  Kernel& k = cachedKernel(name);
  for (long i = 0; i < iterations; ++i) k.runOnce();
  std::printf("%s: %ld calls\n", name.c_str(), iterations);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  sinew::bench::registerEngineKernels();

  std::string countName;
  long iterations = 1000;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg.substr(0, 8) == "--count=")
      countName = std::string(arg.substr(8));
    else if (arg.substr(0, 13) == "--iterations=")
      iterations = std::atol(argv[i] + 13);
    else
      rest.push_back(argv[i]);
  }
  if (!countName.empty()) return runCount(countName, iterations);

  for (const std::string& name : kernelRegistry().order)
    benchmark::RegisterBenchmark(name.c_str(), [name](benchmark::State& state) {
      Kernel& k = cachedKernel(name);
      for (auto _ : state) k.runOnce();
    });
  int restCount = static_cast<int>(rest.size());
  benchmark::Initialize(&restCount, rest.data());
  if (benchmark::ReportUnrecognizedArguments(restCount, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
