// Reading OpenSim models: ReadOsim/<model>/sinew (io::readOsim: parse, upgrade,
// check, build the components), InitSystem/<model>/sinew (Model::initSystem on
// the model read once), and ReadAndInit/<model>/sinew (both, as `sinew info`
// needs). The peer is OpenSim 4.5.2, which cannot run here: its figures, measured
// on this kind of machine, are in the issue (Rajagopal2016: read 41 ms,
// initSystem 16 ms; gait10dof18musc: 9 ms and 3 ms).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "io/osim/OsimReader.h"

namespace sinew::bench {
namespace {

namespace fs = std::filesystem;

fs::path modelPath(const std::string& relative) {
  return fs::path(SINEW_TEST_DATA_DIR) / "models" / relative;
}

const char* const kRajagopal = "opensim-models/Models/Rajagopal/Rajagopal2016.osim";
const char* const kGait = "opensim-models/Models/Gait10dof18musc/gait10dof18musc.osim";

void readOsim(benchmark::State& state, const char* relative) {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  const fs::path path = modelPath(relative);
  for (auto _ : state) {
    io::ModelReadResult result = io::readOsim(path, registry);
    benchmark::DoNotOptimize(result.model.get());
  }
}

void initSystem(benchmark::State& state, const char* relative) {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  io::ModelReadResult result = io::readOsim(modelPath(relative), registry);
  for (auto _ : state) {
    State s = result.model->initSystem();
    benchmark::DoNotOptimize(s.getQ().data());
  }
}

void readAndInit(benchmark::State& state, const char* relative) {
  const model::ComponentRegistry registry = model::ComponentRegistry::standard();
  const fs::path path = modelPath(relative);
  for (auto _ : state) {
    io::ModelReadResult result = io::readOsim(path, registry);
    State s = result.model->initSystem();
    benchmark::DoNotOptimize(s.getQ().data());
  }
}

BENCHMARK_CAPTURE(readOsim, Rajagopal2016, kRajagopal)
    ->Name("ReadOsim/Rajagopal2016/sinew")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(initSystem, Rajagopal2016, kRajagopal)
    ->Name("InitSystem/Rajagopal2016/sinew")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readAndInit, Rajagopal2016, kRajagopal)
    ->Name("ReadAndInit/Rajagopal2016/sinew")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readOsim, gait10dof18musc, kGait)
    ->Name("ReadOsim/gait10dof18musc/sinew")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(initSystem, gait10dof18musc, kGait)
    ->Name("InitSystem/gait10dof18musc/sinew")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readAndInit, gait10dof18musc, kGait)
    ->Name("ReadAndInit/gait10dof18musc/sinew")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sinew::bench
