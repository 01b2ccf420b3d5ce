// `estbench apply` end to end, through the real binary: logs in both formats are written into
// a scratch folder, the estimates file is read back and compared with the exact answers of
// finite differences on ramps and parabolas (times and values are exact binary fractions, so
// "exact" means bit for bit); and every user error gives a message and a non-zero exit.
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace estbench {
namespace {

using testing::read_text;
using testing::ScratchDir;

const std::string kTestPlugins = ESTBENCH_TEST_PLUGIN_DIR;

struct CliResult {
    int exit_code = -1;
    std::string output;  // stdout and stderr together
};

CliResult run_cli(const ScratchDir& dir, const std::string& arguments,
                  const std::string& environment = "") {
    const auto output = dir / "cli-output.txt";
    const std::string command = environment + " '" ESTBENCH_CLI "' " + arguments + " > '" +
                                output.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(output)};
}

struct Csv {
    std::string header;
    std::vector<std::vector<double>> rows;
};

Csv read_csv(const std::filesystem::path& file) {
    std::istringstream in(read_text(file));
    Csv csv;
    std::getline(in, csv.header);
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');)
            row.push_back(std::strtod(field.c_str(), nullptr));
        csv.rows.push_back(row);
    }
    return csv;
}

std::string q(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// Three joints: a ramp of slope 1, a ramp of slope -2, and the parabola 3 t^2.
double joint_position(std::size_t j, double t) {
    return j == 0 ? 0.5 + t : j == 1 ? -2.0 * t : 3.0 * t * t;
}

// Finite differences' exact answers for joint_position, for samples at `times`.
void expect_finite_difference_answers(const Csv& csv, const std::vector<double>& times) {
    ASSERT_EQ(csv.header, "t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3");
    ASSERT_EQ(csv.rows.size(), times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
        const auto& row = csv.rows[k];
        ASSERT_EQ(row.size(), 10u);
        const double t = times[k];
        EXPECT_EQ(row[0], t);
        for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(row[1 + j], joint_position(j, t)) << k;
        if (k == 0) continue;
        EXPECT_EQ(row[4], 1.0) << k;
        EXPECT_EQ(row[5], -2.0) << k;
        EXPECT_EQ(row[6], 3.0 * (t + times[k - 1])) << k;  // backward difference of 3 t^2
        if (k == 1) continue;
        EXPECT_EQ(row[7], 0.0) << k;
        EXPECT_EQ(row[8], 0.0) << k;
        EXPECT_EQ(row[9], 6.0) << k;  // three-point second derivative, exact for any steps
    }
}

std::string plain_log(const std::vector<double>& times) {
    std::ostringstream out;
    out.precision(17);
    out << "t,q1,q2,q3\n";
    for (double t : times)
        out << t << "," << joint_position(0, t) << "," << joint_position(1, t) << ","
            << joint_position(2, t) << "\n";
    return out.str();
}

TEST(ApplyCommand, PlainLogGivesTheExactFiniteDifferenceAnswers) {
    ScratchDir dir;
    std::vector<double> times;
    for (int k = 0; k < 41; ++k) times.push_back(k / 16.0);
    const auto log = dir.write("log.csv", plain_log(times));
    const CliResult r =
        run_cli(dir, "apply finite_difference -i " + q(log) + " -o " + q(dir / "est.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("41 samples x 3 joints (plain format), nominal period 0.0625 s"),
              std::string::npos)
        << r.output;
    expect_finite_difference_answers(read_csv(dir / "est.csv"), times);
}

TEST(ApplyCommand, RostopicLogWithDroppedMessagesGivesTheExactAnswers) {
    ScratchDir dir;
    // Messages every 1953125 ns (1/512 s); seq 3, 4 and 10 were dropped.
    const std::int64_t origin_ns = 1700000000000000000;
    std::ostringstream out;
    out.precision(17);
    out << "%time,field.header.seq,field.header.stamp,field.header.frame_id,field.name0,"
           "field.name1,field.name2,field.position0,field.position1,field.position2,"
           "field.velocity0,field.velocity1,field.velocity2,field.effort0,field.effort1,"
           "field.effort2\n";
    std::vector<double> times;
    for (int k = 0; k < 24; ++k) {
        if (k == 3 || k == 4 || k == 10) continue;
        const std::int64_t stamp_ns = origin_ns + k * 1953125;
        const double t = k / 512.0;
        times.push_back(t);
        out << stamp_ns + 700000 << "," << 100 + k << "," << stamp_ns << ",base,j1,j2,j3,"
            << joint_position(0, t) << "," << joint_position(1, t) << "," << joint_position(2, t)
            << ",0,0,0,1.5,1.5,1.5\n";
    }
    const auto log = dir.write("joint_states.csv", out.str());
    const CliResult r =
        run_cli(dir, "apply finite_difference -i " + q(log) + " -o " + q(dir / "est.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("(rostopic format), times relative to the first header stamp "
                            "1700000000000000000 ns"),
              std::string::npos)
        << r.output;
    expect_finite_difference_answers(read_csv(dir / "est.csv"), times);
}

TEST(ApplyCommand, ParametersSensorAndPeriodReachThePluginAndVariancesAreWritten) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", "t,q1,q2\n0,1,-1\n0.25,2,-2\n0.75,3,-3\n");
    const CliResult r = run_cli(dir, "apply setup_echo --plugin-dir '" + kTestPlugins + "' -i " +
                                         q(log) + " -o " + q(dir / "est.csv") +
                                         " --set gain=4 --set offset=0.5 --noise-bound 0.25"
                                         " --quantization-step 0.125 --period 0.5");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("setup_echo 1.0.0 (gain=4;offset=0.5)"), std::string::npos)
        << r.output;
    EXPECT_EQ(read_text(dir / "est.csv"),
              "t,q1,q2,qd1,qd2,qdd1,qdd2,qd1_var,qd2_var,qdd1_var,qdd2_var\n"
              "0,1,-1,4,-4,0.5,0.5,0.25,0.25,0.625,0.625\n"
              "0.25,2,-2,8,-8,0.5,0.5,0.25,0.25,0.625,0.625\n"
              "0.75,3,-3,12,-12,0.5,0.5,0.25,0.25,0.625,0.625\n");
}

TEST(ApplyCommand, TheNominalPeriodDefaultsToTheMedianStep) {
    ScratchDir dir;
    // Steps 0.25, 0.25, 1 (a gap): median 0.25. setup_echo writes the period as acceleration.
    const auto log = dir.write("log.csv", "t,q1\n0,0\n0.25,0\n0.5,0\n1.5,0\n");
    const CliResult r = run_cli(dir, "apply setup_echo --plugin-dir '" + kTestPlugins + "' -i " +
                                         q(log) + " -o " + q(dir / "est.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("nominal period 0.25 s (median step)"), std::string::npos) << r.output;
    for (const auto& row : read_csv(dir / "est.csv").rows) EXPECT_EQ(row[3], 0.25);
}

TEST(ApplyCommand, APluginInEstbenchPluginPathIsFound) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", "t,q1\n0,1\n1,2\n");
    const CliResult r = run_cli(dir, "apply setup_echo -i " + q(log) + " -o " + q(dir / "est.csv"),
                                "ESTBENCH_PLUGIN_PATH='" + kTestPlugins + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(ApplyCommand, AOneSampleLogNeedsAnExplicitPeriod) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", "t,q1\n0,1\n");
    const std::string base = "apply finite_difference -i " + q(log) + " -o " + q(dir / "est.csv");
    const CliResult without = run_cli(dir, base);
    EXPECT_EQ(without.exit_code, 2);
    EXPECT_NE(without.output.find("a log of one sample has no time step; pass --period S"),
              std::string::npos)
        << without.output;
    const CliResult with = run_cli(dir, base + " --period 0.01");
    EXPECT_EQ(with.exit_code, 0) << with.output;
    EXPECT_EQ(read_text(dir / "est.csv"), "t,q1,qd1,qdd1\n0,1,0,0\n");
}

struct ErrorCase {
    const char* name;
    std::string arguments;  // after "apply"; LOG and OUT are replaced
    std::string words;      // expected in the output
    int exit_code = 2;      // 2 bad input, 3 plugin failure, 1 anything else
};

TEST(ApplyCommand, EachUserErrorGivesAClearMessageANonZeroExitAndNoOutputFile) {
    ScratchDir dir;
    const auto good = dir.write("good.csv", "t,q1,q2\n0,1,2\n0.5,1.5,2.5\n1,2,3\n");
    const auto bad = dir.write("bad.csv", "t,q1,q2\n0,1,2\n0.5,1.5,two\n");
    const auto back = dir.write("back.csv", "t,q1\n0,1\n1,1\n0.5,1\n");
    const auto out = dir / "est.csv";
    const std::string tp = " --plugin-dir '" + kTestPlugins + "'";
    const std::string io = " -i " + q(good) + " -o " + q(out);
    const ErrorCase cases[] = {
        {"unknown plugin", "no_such_estimator" + io + tp,
         "unknown plugin 'no_such_estimator'; known plugins: "},
        {"refused plugin", "wrong_abi_major" + io + tp,
         "wrong_abi_major.so was refused: built for estbench plugin ABI 99.0"},
        {"unknown parameter", "finite_difference" + io + " --set window=3",
         "plugin 'finite_difference' has no parameter 'window' (its parameters: none)"},
        {"value out of range", "setup_echo" + io + tp + " --set gain=11",
         "plugin 'setup_echo': parameter 'gain' = 11 is outside its range [0, 10] 1/s"},
        {"malformed setting", "setup_echo" + io + tp + " --set gain=fast",
         "parameter setting 'gain=fast': value 'fast' is not a finite number"},
        {"text in a position", "finite_difference -i " + q(bad) + " -o " + q(out),
         bad.string() + ": line 3, column 3 (q2): expected a number (rad), got 'two'"},
        {"time going back", "finite_difference -i " + q(back) + " -o " + q(out),
         back.string() + ": line 4, column 1 (t): time 0.5 s is not after 1 s on line 3"},
        {"missing log", "finite_difference -i " + q(dir / "absent.csv") + " -o " + q(out),
         "absent.csv: no such file"},
        {"wrong forced format", "finite_difference" + io + " --format rostopic",
         "line 1, column 1 (t): expected the column '%time' first"},
        {"negative noise bound", "finite_difference" + io + " --noise-bound -0.1",
         "--noise-bound must be a finite number of radians >= 0, got -0.1"},
        {"negative quantization", "finite_difference" + io + " --quantization-step -1",
         "--quantization-step must be a finite number of radians >= 0"},
        {"zero period", "finite_difference" + io + " --period 0",
         "--period must be a finite number of seconds > 0, got 0"},
        {"output is the input", "finite_difference -i " + q(good) + " -o " + q(good),
         "is the input log; choose another -o"},
        {"constructor throws", "constructor_throws" + io + tp,
         "plugin 'constructor_throws' failed to create an estimator: constructor_throws: "
         "deliberate failure in the constructor", 3},
        {"update throws", "update_throws" + io + tp,
         "plugin 'update_throws' failed at t = 1 s: update_throws: deliberate failure on the "
         "third sample; nothing written to", 3},
        {"uniform without bound", "setup_echo" + io + tp + " --noise-kind uniform",
         "--noise-kind uniform needs --noise-bound D"},
        {"uniform with a std", "setup_echo" + io + tp +
                                   " --noise-kind uniform --noise-bound 0.1 --noise-std 0.05",
         "leave out --noise-std"},
        {"gaussian without std", "setup_echo" + io + tp + " --noise-kind gaussian",
         "--noise-kind gaussian needs --noise-std SIGMA"},
        {"none with a std", "setup_echo" + io + tp + " --noise-kind none --noise-std 0.1",
         "--noise-kind none means no noise"},
        {"negative std", "setup_echo" + io + tp + " --noise-std -1",
         "--noise-std must be a finite number of radians >= 0, got -1"},
        {"output folder missing", "finite_difference -i " + q(good) + " -o " +
                                      q(dir / "missing" / "est.csv"),
         "cannot write '", 1},
    };
    for (const ErrorCase& c : cases) {
        const CliResult r = run_cli(dir, "apply " + c.arguments);
        EXPECT_EQ(r.exit_code, c.exit_code) << c.name << "\n" << r.output;
        EXPECT_NE(r.output.find(c.words), std::string::npos) << c.name << "\n" << r.output;
        EXPECT_FALSE(std::filesystem::exists(out)) << c.name;
    }
}

TEST(ApplyCommand, AnUnknownPluginListsTheKnownIdsAndTheFoldersSearched) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", "t,q1\n0,1\n1,2\n");
    const CliResult r = run_cli(dir, "apply no_such_estimator --plugin-dir '" + kTestPlugins +
                                         "' -i " + q(log) + " -o " + q(dir / "est.csv"));
    EXPECT_EQ(r.exit_code, 2);
    const auto known = r.output.find("known plugins: ");
    ASSERT_NE(known, std::string::npos) << r.output;
    const std::string list = r.output.substr(known, r.output.find(" (searched:") - known);
    EXPECT_NE(list.find("finite_difference"), std::string::npos) << r.output;
    EXPECT_NE(list.find("setup_echo"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(searched: " + kTestPlugins), std::string::npos) << r.output;
}

TEST(ApplyCommand, AFailedRunLeavesAnExistingOutputFileUntouched) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", "t,q1\n0,1\n1,2\n2,3\n");
    const auto out = dir.write("est.csv", "previous results\n");
    const CliResult r = run_cli(dir, "apply update_throws --plugin-dir '" + kTestPlugins +
                                         "' -i " + q(log) + " -o " + q(out));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_EQ(read_text(out), "previous results\n");
}

TEST(ApplyCommand, MissingRequiredOptionsAreUsageErrors) {
    ScratchDir dir;
    const CliResult r = run_cli(dir, "apply finite_difference -i log.csv");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("--output is required"), std::string::npos) << r.output;
    const CliResult format = run_cli(dir, "apply finite_difference -i a -o b --format xml");
    EXPECT_NE(format.exit_code, 0);
    EXPECT_NE(format.output.find("xml not in {auto,plain,rostopic,rosbag}"), std::string::npos)
        << format.output;
}

// ABI 1.1: --noise-kind and --noise-std reach the plugin (noise_echo writes the kind as its
// velocity and the standard deviation, -1 when unknown, as its acceleration).
TEST(ApplyCommand, TheNoiseKindAndStandardDeviationReachThePlugin) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", "t,q1\n0,1\n0.5,2\n");
    const std::string base = "apply noise_echo --plugin-dir '" + kTestPlugins + "' -i " +
                             q(log) + " -o " + q(dir / "est.csv");
    const auto second_row = [&](const std::string& options) {
        const CliResult r = run_cli(dir, base + options);
        EXPECT_EQ(r.exit_code, 0) << options << "\n" << r.output;
        const Csv csv = read_csv(dir / "est.csv");
        return csv.rows.size() == 2 ? csv.rows[1] : std::vector<double>{};
    };
    EXPECT_EQ(second_row(""), (std::vector<double>{0.5, 2, 0, -1}));  // unknown
    EXPECT_EQ(second_row(" --noise-bound 0.3"), (std::vector<double>{0.5, 2, 0, -1}));
    EXPECT_EQ(second_row(" --noise-std 0.25"), (std::vector<double>{0.5, 2, 0, 0.25}));
    EXPECT_EQ(second_row(" --noise-kind none"), (std::vector<double>{0.5, 2, 1, 0}));
    const std::vector<double> uniform = second_row(" --noise-kind uniform --noise-bound 0.3");
    ASSERT_EQ(uniform.size(), 4u);
    EXPECT_EQ(uniform[2], 2.0);
    EXPECT_NEAR(uniform[3], 0.3 / std::sqrt(3.0), 1e-15);
    EXPECT_EQ(second_row(" --noise-kind gaussian --noise-std 0.125"),
              (std::vector<double>{0.5, 2, 3, 0.125}));
}

// A whole-log estimator through apply: the same columns, exact on a parabola (order 2).
TEST(ApplyCommand, RunsAWholeLogEstimatorAndWritesTheSameColumns) {
    ScratchDir dir;
    std::ostringstream text;
    text.precision(17);
    text << "t,q1,q2\n";
    for (int k = 0; k < 50; ++k) {
        const double t = k / 32.0;
        text << t << "," << 3.0 * t * t << "," << 0.5 + t << "\n";
    }
    const auto log = dir.write("log.csv", text.str());
    const CliResult r = run_cli(dir, "apply savitzky_golay_centred -i " + q(log) + " -o " +
                                         q(dir / "est.csv") + " --set window_s=0.3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("savitzky_golay_centred 1.0.0 (window_s=0.3;order=2)"),
              std::string::npos)
        << r.output;
    const Csv csv = read_csv(dir / "est.csv");
    ASSERT_EQ(csv.header, "t,q1,q2,qd1,qd2,qdd1,qdd2");
    ASSERT_EQ(csv.rows.size(), 50u);
    for (const auto& row : csv.rows) {
        EXPECT_NEAR(row[3], 6.0 * row[0], 1e-9);
        EXPECT_NEAR(row[4], 1.0, 1e-9);
        EXPECT_NEAR(row[5], 6.0, 1e-6);
    }
}

TEST(ApplyCommand, RunsAWholeLogEstimatorOnTheShippedRostopicLogWithGaps) {
    ScratchDir dir;
    const CliResult r = run_cli(dir, "apply savitzky_golay_centred -i '" ESTBENCH_SOURCE_DIR
                                     "/examples/logs/wave_rostopic.csv' -o " +
                                         q(dir / "est.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Csv csv = read_csv(dir / "est.csv");
    EXPECT_EQ(csv.rows.size(), 298u);
}

}  // namespace
}  // namespace estbench
