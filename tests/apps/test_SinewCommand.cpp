// The `sinew` command as a process: exit codes, one-line errors on stderr, the
// report of `info`, the table `simulate` writes, and `convert` (upgrade, never
// replacing its input or an existing output unless asked).
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

const fs::path kModels = fs::path(SINEW_TEST_DATA_DIR) / "models";

struct Run {
  int exitCode = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs `sinew <arguments>` with stdout and stderr captured in files.
Run sinew(const std::string& arguments) {
  const fs::path dir = fs::temp_directory_path();
  // Each test case runs in its own process, maybe beside others (ctest -j).
  const std::string tag = std::to_string(::getpid());
  const fs::path out = dir / ("sinew_command_" + tag + ".out");
  const fs::path err = dir / ("sinew_command_" + tag + ".err");
  const std::string command = std::string("\"") + SINEW_COMMAND_PATH + "\" " + arguments + " > \"" +
                              out.string() + "\" 2> \"" + err.string() + "\"";
  const int status = std::system(command.c_str());
  Run run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return run;
}

std::string quoted(const fs::path& p) {
  std::string text = p.string();
  text.insert(text.begin(), '"');
  text.push_back('"');
  return text;
}

int countLines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST_CASE("sinew command: usage errors exit 2 with one line") {
  const Run run = sinew("simulate model.osim");
  CHECK(run.exitCode == 2);
  CHECK(run.err == "sinew: simulate: --final-time T is required\n");
  CHECK(run.out.empty());
}

TEST_CASE("sinew command: a missing or malformed file exits 1 with one line naming it") {
  const Run missing = sinew("info /nonexistent/model.osim");
  CHECK(missing.exitCode == 1);
  CHECK(countLines(missing.err) == 1);
  CHECK(missing.err.find("/nonexistent/model.osim") != std::string::npos);

  const fs::path bad = fs::temp_directory_path() / "sinew_command_malformed.osim";
  std::ofstream(bad) << "<OpenSimDocument Version=\"40000\">\n<Model name=\"m\">\n<BodySet>\n</Model>\n";
  const Run malformed = sinew("info " + quoted(bad));
  fs::remove(bad);
  CHECK(malformed.exitCode == 1);
  CHECK(countLines(malformed.err) == 1);
  CHECK(malformed.err.find("sinew_command_malformed.osim") != std::string::npos);
  CHECK(malformed.err.find("line") != std::string::npos);
}

TEST_CASE("sinew command: info reports the model") {
  const Run run = sinew(
      "info " + quoted(kModels / "opensim-models/Models/DoublePendulum/double_pendulum.osim"));
  REQUIRE(run.exitCode == 0);
  CHECK(run.out.find("Bodies (2):") != std::string::npos);
  CHECK(run.out.find("Coordinates (2):") != std::string::npos);
  CHECK(run.out.find("Degrees of freedom: 2") != std::string::npos);
  CHECK(run.out.find("Total mass:") != std::string::npos);
}

TEST_CASE("sinew command: simulate writes every state with 4.x labels and refuses to overwrite") {
  const fs::path states = fs::temp_directory_path() / "sinew_command_states.sto";
  fs::remove(states);
  const std::string model =
      quoted(kModels / "opensim-core/Applications/Forward/tests/resources/pendulum.osim");
  const Run run =
      sinew("simulate " + model + " --final-time 1 --report-interval 0.1 --states " + quoted(states));
  REQUIRE(run.exitCode == 0);
  CHECK(run.out.find("steps") != std::string::npos);
  const std::string table = slurp(states);
  CHECK(table.find("/jointset/GroundJoint/Pendulum_r1/value") != std::string::npos);
  CHECK(table.find("/jointset/GroundJoint/Pendulum_r1/speed") != std::string::npos);
  CHECK(table.find("nRows=11") != std::string::npos);  // 0, 0.1, ..., 1

  const Run again = sinew("simulate " + model + " --final-time 1 --states " + quoted(states));
  CHECK(again.exitCode == 1);
  CHECK(again.err.find("--overwrite") != std::string::npos);
  CHECK(slurp(states) == table);
  fs::remove(states);
}

TEST_CASE("sinew command: convert upgrades a 1.9 model and never replaces its input") {
  const fs::path input = fs::temp_directory_path() / "sinew_command_Pendulum.osim";
  const fs::path output = fs::temp_directory_path() / "sinew_command_Pendulum_40600.osim";
  fs::copy_file(kModels / "opensim-core/OpenSim/Tools/Test/Pendulum.osim", input,
                fs::copy_options::overwrite_existing);
  fs::remove(output);
  const std::string original = slurp(input);

  CHECK(sinew("convert " + quoted(input) + " " + quoted(input) + " --overwrite").exitCode == 1);
  CHECK(slurp(input) == original);

  REQUIRE(sinew("convert " + quoted(input) + " " + quoted(output)).exitCode == 0);
  const std::string converted = slurp(output);
  CHECK(converted.find("Version=\"40600\"") != std::string::npos);
  CHECK(converted.find("<JointSet") != std::string::npos);
  const Run info = sinew("info " + quoted(output));
  CHECK(info.exitCode == 0);
  CHECK(info.out.find("Coordinates (1):") != std::string::npos);

  CHECK(sinew("convert " + quoted(input) + " " + quoted(output)).exitCode == 1);
  fs::remove(input);
  fs::remove(output);
}

}  // namespace
