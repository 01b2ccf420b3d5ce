// `estbench apply` with each estimator added beside the paper's four (the causal savitzky_golay,
// alpha_beta_gamma, butterworth_difference, levant_differentiator; the Kalman family's kalman_cv,
// kalman_cj, kalman_adaptive; the whole-log kalman_rts and savitzky_golay_centred), through the
// real binary, on the shipped example
// logs (plain and rostopic CSV) and on a rostopic log with dropped messages
// (tests/fixtures/input/rostopic_gap.csv): exit 0, one finite estimate row per sample with the
// documented header; on the gapped log, whose joints are ramps, Savitzky-Golay's velocities are
// the exact slopes across the gap.
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace estbench {
namespace {

using testing::read_text;
using testing::ScratchDir;

const std::vector<std::string> kCausalEstimators = {"savitzky_golay", "alpha_beta_gamma",
                                                    "butterworth_difference", "levant_differentiator"};

int run_cli(const ScratchDir& dir, const std::string& arguments, std::string& output) {
    const auto file = dir / "cli-output.txt";
    const std::string command = "'" ESTBENCH_CLI "' " + arguments + " > '" + file.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    output = read_text(file);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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

std::size_t data_lines(const std::filesystem::path& log) {
    std::istringstream in(read_text(log));
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) ++lines;
    return lines - 1;  // the header
}

// Estimators that report variances, and the whole-log ones, beside the causal four above.
const std::vector<std::pair<std::string, bool>> kOtherNewEstimators = {  // id, reports variances
    {"kalman_cv", true},   {"kalman_cj", true}, {"kalman_adaptive", true},
    {"kalman_rts", true},  {"savitzky_golay_centred", false}};

std::string header_for(std::size_t joints, bool variances = false) {
    std::string header = "t";
    for (const char* prefix : {"q", "qd", "qdd"})
        for (std::size_t j = 1; j <= joints; ++j) header += "," + std::string(prefix) + std::to_string(j);
    if (variances)
        for (const char* prefix : {"qd", "qdd"})
            for (std::size_t j = 1; j <= joints; ++j)
                header += "," + std::string(prefix) + std::to_string(j) + "_var";
    return header;
}

Csv apply(const std::string& id, const std::filesystem::path& log, const ScratchDir& dir) {
    const auto out = dir / (id + "-" + log.stem().string() + ".csv");
    std::string output;
    const int code = run_cli(dir,
                             "apply " + id + " -i '" + log.string() + "' -o '" + out.string() +
                                 "' --noise-bound 0.026 --plugin-dir '" ESTBENCH_PLUGIN_DIR "'",
                             output);
    EXPECT_EQ(code, 0) << id << " on " << log << ":\n" << output;
    return read_csv(out);
}

TEST(ApplyCausalEstimators, EachRunsOnTheExampleLogsAndALogWithGaps) {
    const ScratchDir dir;
    const std::filesystem::path source(ESTBENCH_SOURCE_DIR);
    const std::vector<std::pair<std::filesystem::path, std::size_t>> logs = {
        {source / "examples/logs/wave_plain.csv", 6},
        {source / "examples/logs/wave_rostopic.csv", 6},
        {source / "tests/fixtures/input/rostopic_gap.csv", 2}};
    for (const std::string& id : kCausalEstimators)
        for (const auto& [log, joints] : logs) {
            const Csv csv = apply(id, log, dir);
            EXPECT_EQ(csv.header, header_for(joints)) << id << " " << log;
            ASSERT_EQ(csv.rows.size(), data_lines(log)) << id << " " << log;
            for (const auto& row : csv.rows) {
                ASSERT_EQ(row.size(), 1 + 3 * joints) << id;
                for (double value : row) ASSERT_TRUE(std::isfinite(value)) << id << " " << log;
            }
        }
}

TEST(ApplyCausalEstimators, TheOtherNewEstimatorsRunOnTheSameLogs) {
    const ScratchDir dir;
    const std::filesystem::path source(ESTBENCH_SOURCE_DIR);
    const std::vector<std::pair<std::filesystem::path, std::size_t>> logs = {
        {source / "examples/logs/wave_plain.csv", 6},
        {source / "examples/logs/wave_rostopic.csv", 6},
        {source / "tests/fixtures/input/rostopic_gap.csv", 2}};
    for (const auto& [id, variances] : kOtherNewEstimators)
        for (const auto& [log, joints] : logs) {
            const Csv csv = apply(id, log, dir);
            EXPECT_EQ(csv.header, header_for(joints, variances)) << id << " " << log;
            ASSERT_EQ(csv.rows.size(), data_lines(log)) << id << " " << log;
            for (const auto& row : csv.rows) {
                ASSERT_EQ(row.size(), 1 + (variances ? 5 : 3) * joints) << id;
                for (double value : row) ASSERT_TRUE(std::isfinite(value)) << id << " " << log;
            }
        }
}

// rostopic_gap.csv: joint 1 is 0.5 + t, joint 2 is -1 - 2t (times from the header stamps), with
// two messages dropped between the second and third rows. A least-squares polynomial is exact on
// ramps at any times: velocities 1 and -2 from the second row on, across the gap.
TEST(ApplyCausalEstimators, SavitzkyGolayIsExactOnTheRampsOfTheGappedRostopicLog) {
    const ScratchDir dir;
    const Csv csv = apply("savitzky_golay",
                          std::filesystem::path(ESTBENCH_SOURCE_DIR) / "tests/fixtures/input/rostopic_gap.csv",
                          dir);
    ASSERT_EQ(csv.rows.size(), 4u);
    for (std::size_t k = 1; k < csv.rows.size(); ++k) {
        EXPECT_NEAR(csv.rows[k][3], 1.0, 1e-9) << k;
        EXPECT_NEAR(csv.rows[k][4], -2.0, 1e-9) << k;
    }
}

}  // namespace
}  // namespace estbench
