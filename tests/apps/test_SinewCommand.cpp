// The `sinew` command as a process: exit codes, one-line errors on stderr, the
// report of `info`, the table `simulate` writes (OpenSim 4.5.2's Arm26 run
// reproduced; controls files), `muscles` (CSV against finite differences), and
// `convert` (upgrade, never replacing its input or an existing output unless asked).
#include <doctest/doctest.h>

#include "tests/models/LagrangeInterpolation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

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

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == separator)
      fields.emplace_back();
    else if (c != '\r')
      fields.back() += c;
  }
  return fields;
}

/// A .sto file's data: labels after "time", one row of values per time.
struct Table {
  std::vector<std::string> labels;
  std::vector<double> times;
  std::vector<std::vector<double>> rows;

  int column(const std::string& label) const {
    const auto it = std::find(labels.begin(), labels.end(), label);
    return it == labels.end() ? -1 : static_cast<int>(it - labels.begin());
  }
  /// Column `c` at t: the cubic through the four rows nearest t (4-point Lagrange).
  double interpolate(int c, double t) const {
    return sinew::testing::lagrangeCubicAt(times, [&](int i) { return rows[size_t(i)][size_t(c)]; }, t);
  }
};

Table readSto(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind("endheader", 0) != 0) {
  }
  Table table;
  REQUIRE(std::getline(in, line));
  table.labels = split(line, '\t');
  REQUIRE(table.labels.front() == "time");
  table.labels.erase(table.labels.begin());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    for (const std::string& field : split(line, '\t')) row.push_back(std::stod(field));
    REQUIRE(row.size() == table.labels.size() + 1);
    table.times.push_back(row.front());
    row.erase(row.begin());
    table.rows.push_back(std::move(row));
  }
  return table;
}

const std::string kArm26Optimize =
    quoted(kModels / "opensim-core/OpenSim/Examples/SimpleOptimizationExample/Arm26_Optimize.osim");
const char* const kArm26Muscles[] = {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"};

/// `sinew simulate` of Arm26_Optimize for `seconds` with `options`, its states table.
Table simulateArm26(const std::string& options, double seconds, const std::string& tag) {
  const fs::path states = fs::temp_directory_path() / ("sinew_command_arm26_" + tag + "_" +
                                                       std::to_string(::getpid()) + ".sto");
  fs::remove(states);
  const Run run = sinew("simulate " + kArm26Optimize + " --final-time " + std::to_string(seconds) + " " +
                        options + " --quiet --states " + quoted(states));
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  Table table = readSto(states);
  fs::remove(states);
  return table;
}

/// The largest difference between two tables with the same rows and labels.
double largestDifference(const Table& a, const Table& b) {
  REQUIRE(a.labels == b.labels);
  REQUIRE(a.times == b.times);
  double largest = 0;
  for (size_t r = 0; r < a.rows.size(); ++r)
    for (size_t c = 0; c < a.labels.size(); ++c) largest = std::max(largest, std::abs(a.rows[r][c] - b.rows[r][c]));
  return largest;
}

/// One row of `sinew muscles --csv`.
struct MuscleRow {
  std::string muscle, coordinate;
  double momentArm, pathLength, fiberLength, tendonLength, pennationAngle, force;
};

const char* const kMusclesHeader =
    "muscle,coordinate,moment_arm,path_length,fiber_length,tendon_length,pennation_angle,force";

std::vector<MuscleRow> musclesCsv(const std::string& options) {
  const Run run = sinew("muscles " + kArm26Optimize + " --csv " + options);
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  std::istringstream in(run.out);
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line == kMusclesHeader);
  std::vector<MuscleRow> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line, ',');
    REQUIRE(f.size() == 8);
    rows.push_back({f[0], f[1], std::stod(f[2]), std::stod(f[3]), std::stod(f[4]), std::stod(f[5]),
                    std::stod(f[6]), std::stod(f[7])});
  }
  return rows;
}

const MuscleRow& rowOf(const std::vector<MuscleRow>& rows, const std::string& muscle,
                       const std::string& coordinate) {
  const auto it = std::find_if(rows.begin(), rows.end(), [&](const MuscleRow& r) {
    return r.muscle == muscle && r.coordinate == coordinate;
  });
  REQUIRE_MESSAGE(it != rows.end(), "no row for " << muscle << " about " << coordinate);
  return *it;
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

TEST_CASE("sinew command: simulate reproduces OpenSim 4.5.2's Arm26_Optimize run at excitation 0.5") {
  const fs::path states = fs::temp_directory_path() / ("sinew_command_arm26_" + std::to_string(::getpid()) + ".sto");
  fs::remove(states);
  const Run run = sinew("simulate " + kArm26Optimize +
                        " --final-time 1 --accuracy 1e-5 --excitation 0.5 --states " + quoted(states));
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  const Table ours = readSto(states);
  fs::remove(states);
  const Table reference = readSto(fs::path(SINEW_TEST_DATA_DIR) /
                                  "references/opensim-4.5.2-runs/Arm26_Optimize_exc0.5_acc1e-5_states.sto");
  REQUIRE(ours.labels.size() == reference.labels.size());
  REQUIRE(ours.times.front() == 0.0);
  REQUIRE(std::abs(ours.times.back() - 1.0) < 1e-12);
  // Largest difference per kind of column, over every row Sinew wrote.
  std::map<std::string, double> largest;
  for (size_t c = 0; c < ours.labels.size(); ++c) {
    const std::string& label = ours.labels[c];
    CAPTURE(label);
    const int expected = reference.column(label);
    REQUIRE(expected >= 0);
    const std::string kind = label.substr(label.find_last_of('/') + 1);  // value, speed, activation, fiber_length
    const double tolerance = kind == "speed" ? 1e-2 : 1e-3;
    double worst = 0;
    for (size_t k = 0; k < ours.times.size(); ++k)
      worst = std::max(worst, std::abs(ours.rows[k][c] - reference.interpolate(expected, ours.times[k])));
    CHECK(worst < tolerance);
    largest[kind] = std::max(largest[kind], worst);
  }
  for (const auto& [kind, worst] : largest) MESSAGE(kind << ": largest difference " << worst);
  MESSAGE("rows: Sinew " << ours.times.size() << ", OpenSim " << reference.times.size());
  CHECK(largest.size() == 4);
}

TEST_CASE("sinew command: simulate --controls (.sto and .xml) drives the muscles as --excitation does") {
  const double seconds = 0.2;
  const Table excited = simulateArm26("--excitation 0.5", seconds, "excited");
  const Table rest = simulateArm26("", seconds, "rest");
  const int activation = excited.column("/forceset/BRA/activation");
  REQUIRE(activation >= 0);
  CHECK(excited.rows.back()[size_t(activation)] > 0.45);  // rose from 0.05 towards 0.5
  CHECK(rest.rows.back()[size_t(activation)] < 0.05);     // fell towards min_control

  const std::string tag = std::to_string(::getpid());
  const fs::path table = fs::temp_directory_path() / ("sinew_command_controls_" + tag + ".sto");
  {
    std::ofstream out(table);
    out << "controls\nversion=1\nnRows=2\nnColumns=7\ninDegrees=no\nendheader\ntime";
    for (const char* m : kArm26Muscles) out << "\t" << m;
    out << "\n0\t0.5\t0.5\t0.5\t0.5\t0.5\t0.5\n1\t0.5\t0.5\t0.5\t0.5\t0.5\t0.5\n";
  }
  const fs::path xml = fs::temp_directory_path() / ("sinew_command_controls_" + tag + ".xml");
  {
    std::ofstream out(xml);
    out << "<OpenSimDocument Version=\"40000\">\n<ControlSet name=\"half\">\n<objects>\n";
    for (const char* m : kArm26Muscles)
      out << "<ControlLinear name=\"" << m << ".excitation\"><x_nodes>"
          << "<ControlLinearNode><t>0</t><value>0.5</value></ControlLinearNode>"
          << "<ControlLinearNode><t>1</t><value>0.5</value></ControlLinearNode></x_nodes></ControlLinear>\n";
    out << "</objects>\n</ControlSet>\n</OpenSimDocument>\n";
  }
  CHECK(largestDifference(simulateArm26("--controls " + quoted(table), seconds, "sto"), excited) < 1e-12);
  CHECK(largestDifference(simulateArm26("--controls " + quoted(xml), seconds, "xml"), excited) < 1e-12);

  // A column naming no actuator: one line naming the file, the column and the actuators.
  {
    std::ofstream out(table);
    out << "controls\nversion=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tbiceps\n0\t0.5\n";
  }
  const Run unknown = sinew("simulate " + kArm26Optimize + " --final-time 0.1 --controls " + quoted(table));
  CHECK(unknown.exitCode == 1);
  CHECK(countLines(unknown.err) == 1);
  CHECK(unknown.err.find(table.filename().string()) != std::string::npos);
  CHECK(unknown.err.find("column 'biceps'") != std::string::npos);
  CHECK(unknown.err.find("TRIlong, TRIlat") != std::string::npos);
  CHECK(unknown.out.empty());
  fs::remove(table);
  fs::remove(xml);

  const Run both = sinew("simulate " + kArm26Optimize + " --final-time 0.1 --controls c.sto --excitation 0.5");
  CHECK(both.exitCode == 2);
  const Run noMuscles = sinew(
      "simulate " + quoted(kModels / "opensim-core/Applications/Forward/tests/resources/pendulum.osim") +
      " --final-time 0.1 --excitation 0.5");
  CHECK(noMuscles.exitCode == 1);
  CHECK(noMuscles.err.find("has no muscles") != std::string::npos);
}

TEST_CASE("sinew command: muscles --csv gives a row per muscle and spanned coordinate") {
  const std::vector<MuscleRow> rows = musclesCsv("");
  for (const std::string m : kArm26Muscles) {
    CAPTURE(m);
    const auto count = std::count_if(rows.begin(), rows.end(), [&](const MuscleRow& r) { return r.muscle == m; });
    // TRIlong and the biceps heads cross the shoulder and the elbow; the others the elbow only.
    CHECK(count == (m == "TRIlong" || m == "BIClong" || m == "BICshort" ? 2 : 1));
    CHECK_NOTHROW(rowOf(rows, m, "r_elbow_flex"));
  }
  CHECK(rows.size() == 9);
  for (const MuscleRow& r : rows) {
    CAPTURE(r.muscle);
    CHECK(std::abs(r.momentArm) > 1e-12);
    CHECK(r.force > 0);
    CHECK(r.fiberLength > 0);
    CHECK(r.pathLength == doctest::Approx(r.tendonLength + r.fiberLength * std::cos(r.pennationAngle)).epsilon(1e-9));
  }
  // At a flexed elbow the flexors have positive moment arms about r_elbow_flex, the
  // triceps negative (at full extension BRA's path crosses to the extensor side).
  const std::vector<MuscleRow> flexed = musclesCsv("--set r_elbow_flex=1");
  CHECK(rowOf(flexed, "BRA", "r_elbow_flex").momentArm > 0);
  CHECK(rowOf(flexed, "BICshort", "r_elbow_flex").momentArm > 0);
  CHECK(rowOf(flexed, "TRIlat", "r_elbow_flex").momentArm < 0);
}

TEST_CASE("sinew command: muscles' moment arms are -dL/dq of the path lengths it prints") {
  const double h = 1e-5;
  for (const std::string coordinate : {"r_elbow_flex", "r_shoulder_elev"}) {
    CAPTURE(coordinate);
    const std::string base = coordinate == "r_elbow_flex" ? "--set r_shoulder_elev=0.3 " : "--set r_elbow_flex=1.1 ";
    auto at = [&](double q) {
      std::ostringstream option;
      option.precision(17);
      option << base << "--set " << coordinate << "=" << q;
      return musclesCsv(option.str());
    };
    const double q = 0.9;
    const std::vector<MuscleRow> middle = at(q), plus = at(q + h), minus = at(q - h);
    for (const MuscleRow& r : middle) {
      if (r.coordinate != coordinate) continue;
      CAPTURE(r.muscle);
      const double difference =
          -(rowOf(plus, r.muscle, coordinate).pathLength - rowOf(minus, r.muscle, coordinate).pathLength) / (2 * h);
      CHECK(r.momentArm == doctest::Approx(difference).epsilon(1e-6).scale(1e-4));
    }
  }
}

TEST_CASE("sinew command: muscles' force follows --activation, and its errors name the coordinate or say no muscles") {
  const std::vector<MuscleRow> full = musclesCsv("--set r_elbow_flex=1");
  const std::vector<MuscleRow> low = musclesCsv("--set r_elbow_flex=1 --activation 0.2");
  REQUIRE(full.size() == low.size());
  for (size_t i = 0; i < full.size(); ++i) {
    CAPTURE(full[i].muscle);
    CHECK(full[i].pathLength == low[i].pathLength);
    CHECK(low[i].force < 0.5 * full[i].force);
  }

  const Run text = sinew("muscles " + kArm26Optimize);
  REQUIRE(text.exitCode == 0);
  CHECK(text.out.find("at activation 1") != std::string::npos);
  CHECK(text.out.find("moment arm about r_elbow_flex") != std::string::npos);
  CHECK(text.out.find("r_shoulder_elev = -1.5708 rad") != std::string::npos);

  const Run unknown = sinew("muscles " + kArm26Optimize + " --set knee=0.5");
  CHECK(unknown.exitCode == 1);
  CHECK(countLines(unknown.err) == 1);
  CHECK(unknown.err.find("no coordinate 'knee'") != std::string::npos);
  CHECK(unknown.err.find("its coordinates: r_shoulder_elev, r_elbow_flex") != std::string::npos);
  CHECK(unknown.out.empty());

  const Run none = sinew(
      "muscles " + quoted(kModels / "opensim-core/Applications/Forward/tests/resources/pendulum.osim"));
  CHECK(none.exitCode == 1);
  CHECK(none.err.find("pendulum.osim") != std::string::npos);
  CHECK(none.err.find("has no muscles") != std::string::npos);
  CHECK(none.out.empty());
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


TEST_CASE("sinew command: simulate reproduces OpenSim 4.5.2's complete tug-of-war (contact, constraint, muscles)") {
  // The model as OpenSim 4.5.2 printed it, with blockMesh.obj beside it; accuracy 1e-6, 3 s.
  const fs::path states = fs::temp_directory_path() / ("sinew_command_tug_" + std::to_string(::getpid()) + ".sto");
  fs::remove(states);
  const Run run = sinew("simulate " + quoted(kModels / "opensim-4.5.2-runs/tugOfWar_acc1e-6_model.osim") +
                        " --final-time 3 --accuracy 1e-6 --states " + quoted(states));
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  const Table ours = readSto(states);
  fs::remove(states);
  const Table reference =
      readSto(fs::path(SINEW_TEST_DATA_DIR) / "references/opensim-4.5.2-runs/tugOfWar_acc1e-6_states.sto");
  REQUIRE(ours.labels.size() == reference.labels.size());
  REQUIRE(std::abs(ours.times.back() - 3.0) < 1e-12);
  // RMS over OpenSim's rows of Sinew's run interpolated there, per state column.
  double largestRms = 0;
  std::string worstLabel;
  for (size_t c = 0; c < ours.labels.size(); ++c) {
    const std::string& label = ours.labels[c];
    CAPTURE(label);
    const int expected = reference.column(label);
    REQUIRE(expected >= 0);
    double sum = 0;
    for (size_t k = 0; k < reference.times.size(); ++k) {
      const double d = ours.interpolate(static_cast<int>(c), reference.times[k]) - reference.rows[k][size_t(expected)];
      sum += d * d;
    }
    const double rms = std::sqrt(sum / static_cast<double>(reference.times.size()));
    CHECK(rms < 1e-2);
    if (rms > largestRms) largestRms = rms, worstLabel = label;
  }
  MESSAGE("largest RMS difference " << largestRms << " (" << worstLabel << "); rows: Sinew " << ours.times.size()
                                    << ", OpenSim " << reference.times.size());
  // The same integrator and the same contact forces: the step counts agree.
  const long steps = static_cast<long>(ours.times.size()) - 1, openSimSteps = static_cast<long>(reference.times.size()) - 1;
  CHECK(std::abs(steps - openSimSteps) <= openSimSteps / 50);
}

}  // namespace
