// `estbench tune` end to end on the small fixture matrices (tests/fixtures/tuning/): the
// tables exist with a tuned-on-all, tuned-on-self, leave-one-scenario-out, other-sensor and
// neighbouring-rate row for every estimator and cell; training and held-out seeds never meet;
// a second tuning gives the same bytes (timing columns aside); a crashing plugin costs its own
// evaluations, not the tuning; a planted optimum declared by a plugin alone is found, and one
// outside a matrix's range is reached by widening the range (or named in at_bound without).
#include "runner/cli_run.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace estbench {
namespace {

namespace fs = std::filesystem;
using testing::column;
using testing::rows_without_timing;
using testing::run_cli;
using testing::ScratchDir;
using testing::shell_quoted;

const fs::path kTuningFixtures = fs::path(ESTBENCH_SOURCE_DIR) / "tests" / "fixtures" / "tuning";

std::string read_all(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::set<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::set<std::string> out;
    for (std::string w; in >> w;) out.insert(w);
    return out;
}

testing::CliResult tune(const std::string& matrix, const fs::path& out, const std::string& extra = "") {
    return run_cli("tune " + shell_quoted(kTuningFixtures / matrix) + " -o " + shell_quoted(out) + " --jobs 2 " +
                   extra);
}

class TuneFixture : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = new ScratchDir();
        first_ = tune("tuning_matrix.yaml", dir_->path() / "a");
        second_ = tune("tuning_matrix.yaml", dir_->path() / "b");
    }
    static void TearDownTestSuite() { delete dir_; }
    static ScratchDir* dir_;
    static testing::CliResult first_, second_;
};
ScratchDir* TuneFixture::dir_ = nullptr;
testing::CliResult TuneFixture::first_, TuneFixture::second_;

TEST_F(TuneFixture, WritesTheTables) {
    ASSERT_EQ(first_.exit_status, 0) << first_.output;
    for (const char* f : {"tuned_leaderboard.csv", "robustness.csv", "tuning/history.csv"})
        EXPECT_TRUE(fs::exists(dir_->path() / "a" / f)) << f;
}

TEST_F(TuneFixture, EveryEstimatorAndCellHasEveryProtocol) {
    ASSERT_EQ(first_.exit_status, 0) << first_.output;
    const auto rows = rows_without_timing(dir_->path() / "a" / "tuned_leaderboard.csv");
    std::map<std::string, std::set<std::string>> protocols;
    const std::size_t scenario = column(rows, "scenario"), rate = column(rows, "rate_hz"),
                      sensor = column(rows, "sensor"), estimator = column(rows, "estimator"),
                      protocol = column(rows, "protocol"), runs = column(rows, "runs"),
                      failed = column(rows, "failed"), vel = column(rows, "vel_rmse_mean"),
                      ci = column(rows, "vel_rmse_ci95"), params = column(rows, "params"),
                      trained = column(rows, "trained_on"), objective = column(rows, "objective");
    std::map<std::string, std::string> all_params;  // "rate sensor estimator" -> tuned_all params
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto& row = rows[r];
        protocols[row[scenario] + " " + row[rate] + " " + row[sensor] + " " + row[estimator]].insert(row[protocol]);
        EXPECT_EQ(row[runs], "3") << "three held-out seeds";
        EXPECT_EQ(row[failed], "0");
        EXPECT_FALSE(row[vel].empty());
        EXPECT_FALSE(row[ci].empty());
        if (row[estimator] == "kalman") {
            EXPECT_NE(row[params].find("q="), std::string::npos);
        }
        if (row[protocol] == "tuned_all") all_params[row[rate] + " " + row[sensor] + " " + row[estimator]] = row[params];
    }
    EXPECT_EQ(protocols.size(), 2u * 2u * 2u * 3u);  // scenarios x rates x sensors x estimators
    for (const auto& [key, set] : protocols)
        EXPECT_EQ(set, (std::set<std::string>{"tuned_all", "tuned_self", "loso", "lo_sensor", "lo_rate"})) << key;
    // A transfer row carries its source cell's tuned_all parameters and names that cell.
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto& row = rows[r];
        if (row[protocol] == "lo_sensor") {
            const std::string other = row[sensor] == "uniform" ? "encoder" : "uniform";
            EXPECT_EQ(row[objective], "lo_sensor:" + other);
            EXPECT_EQ(row[params], all_params[row[rate] + " " + other + " " + row[estimator]]);
            EXPECT_EQ(row[trained].rfind(row[rate] + " Hz " + other + ": ", 0), 0u) << row[trained];
        } else if (row[protocol] == "lo_rate") {
            const std::string other = row[rate] == "50" ? "250" : "50";
            EXPECT_EQ(row[objective], "lo_rate:" + other);
            EXPECT_EQ(row[params], all_params[other + " " + row[sensor] + " " + row[estimator]]);
        }
    }
}

TEST_F(TuneFixture, RobustnessComparesTransfersWithTheCellsOwnTuning) {
    ASSERT_EQ(first_.exit_status, 0) << first_.output;
    const auto rows = rows_without_timing(dir_->path() / "a" / "robustness.csv");
    ASSERT_EQ(rows.size(), 1u + 2u * 2u * 2u * 3u);
    const std::size_t sources = column(rows, "lo_sensor_sources"), rate_sources = column(rows, "lo_rate_sources"),
                      all = column(rows, "all_vel_rmse"), worst = column(rows, "lo_sensor_worst_vel_rmse"),
                      loss = column(rows, "lo_sensor_worst_loss"), estimator = column(rows, "estimator");
    for (std::size_t r = 1; r < rows.size(); ++r) {
        EXPECT_EQ(rows[r][sources], "1");
        EXPECT_EQ(rows[r][rate_sources], "1");
        const double expected = std::stod(rows[r][worst]) / std::stod(rows[r][all]) - 1.0;
        EXPECT_NEAR(std::stod(rows[r][loss]), expected, 1e-9 * (1.0 + std::abs(expected)));
        // Nothing to tune: the other cells' parameters are this cell's, the loss is zero.
        if (rows[r][estimator] == "finite_difference") {
            EXPECT_EQ(std::stod(rows[r][loss]), 0.0);
        }
    }
}

TEST_F(TuneFixture, TrainingAndHeldOutSeedsNeverMeet) {
    ASSERT_EQ(first_.exit_status, 0) << first_.output;
    const auto rows = rows_without_timing(dir_->path() / "a" / "tuned_leaderboard.csv");
    const std::size_t training = column(rows, "training_seeds"), held = column(rows, "held_out_seeds");
    std::set<std::string> training_seeds;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto t = words(rows[r][training]), h = words(rows[r][held]);
        EXPECT_FALSE(t.empty());
        EXPECT_FALSE(h.empty());
        for (const auto& seed : h) EXPECT_EQ(t.count(seed), 0u) << "seed " << seed << " in row " << r;
        training_seeds.insert(t.begin(), t.end());
    }
    // And the scores themselves come from held-out seeds only: every held-out result file.
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir_->path() / "a" / "tuning" / "runs")) {
        const auto run = rows_without_timing(entry.path());
        const std::size_t seed = column(run, "seed");
        for (std::size_t r = 1; r < run.size(); ++r) EXPECT_EQ(training_seeds.count(run[r][seed]), 0u);
        ++files;
    }
    EXPECT_GT(files, 0u);
}

TEST_F(TuneFixture, ASecondTuningGivesTheSameResults) {
    ASSERT_EQ(first_.exit_status, 0) << first_.output;
    ASSERT_EQ(second_.exit_status, 0) << second_.output;
    EXPECT_EQ(read_all(dir_->path() / "a" / "tuning" / "history.csv"),
              read_all(dir_->path() / "b" / "tuning" / "history.csv"));
    EXPECT_EQ(read_all(dir_->path() / "a" / "robustness.csv"), read_all(dir_->path() / "b" / "robustness.csv"));
    EXPECT_EQ(rows_without_timing(dir_->path() / "a" / "tuned_leaderboard.csv"),
              rows_without_timing(dir_->path() / "b" / "tuned_leaderboard.csv"));
}

TEST_F(TuneFixture, TheHistoryHoldsEveryEvaluationWithinTheBudget) {
    ASSERT_EQ(first_.exit_status, 0) << first_.output;
    const auto rows = rows_without_timing(dir_->path() / "a" / "tuning" / "history.csv");
    // Per objective and search (the first, then each widening): at most the budget.
    std::map<std::string, std::size_t> evaluations;
    std::set<std::string> objectives;
    const std::size_t rate = column(rows, "rate_hz"), sensor = column(rows, "sensor"),
                      estimator = column(rows, "estimator"), objective = column(rows, "objective"),
                      phase = column(rows, "phase");
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const std::string key = rows[r][rate] + rows[r][sensor] + rows[r][estimator] + " " + rows[r][objective];
        const std::string& p = rows[r][phase];
        const std::string search = p.rfind("widened", 0) == 0 ? p.substr(0, p.find('_')) : "first";
        EXPECT_TRUE(search == "first" || search == "widened1" || search == "widened2") << p;
        ++evaluations[key + " " + search];
        objectives.insert(key);
    }
    for (const auto& [key, n] : evaluations) {
        if (key.find("finite_difference") != std::string::npos) EXPECT_EQ(n, 1u) << key;  // nothing to tune
        else EXPECT_LE(n, 8u + 4u) << key;  // budget: 8 global + 4 local
    }
    EXPECT_EQ(objectives.size(), 2u * 2u * 3u * (1u + 2u + 2u));  // cells x estimators x objectives
}

TEST(TuneCommand, ACrashingPluginCostsItsEvaluationsNotTheTuning) {
    ScratchDir dir;
    const auto result = tune("crashing_matrix.yaml", dir.path(), "--plugin-dir " + shell_quoted(ESTBENCH_TEST_PLUGIN_DIR));
    ASSERT_EQ(result.exit_status, 0) << result.output;
    const auto rows = rows_without_timing(dir.path() / "tuned_leaderboard.csv");
    const std::size_t estimator = column(rows, "estimator"), runs = column(rows, "runs"),
                      failed = column(rows, "failed"), note = column(rows, "note"), vel = column(rows, "vel_rmse_mean");
    std::size_t crash_rows = 0, kalman_rows = 0;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        if (rows[r][estimator] == "crashes") {
            ++crash_rows;
            EXPECT_EQ(rows[r][runs], "2");
            EXPECT_EQ(rows[r][failed], "2");
            EXPECT_NE(rows[r][note].find("signal"), std::string::npos) << rows[r][note];
        } else {
            ++kalman_rows;
            EXPECT_EQ(rows[r][failed], "0");
            EXPECT_FALSE(rows[r][vel].empty());
        }
    }
    EXPECT_EQ(crash_rows, 2u * 3u);  // 2 scenarios x 3 protocols
    EXPECT_EQ(kalman_rows, 2u * 3u);
    const std::string history = read_all(dir.path() / "tuning" / "history.csv");
    EXPECT_NE(history.find("the tuning worker process was killed by signal"), std::string::npos);
}

TEST(TuneCommand, FindsAPlantedOptimumDeclaredByThePlugin) {
    ScratchDir dir;
    const auto result = tune("planted_matrix.yaml", dir.path(), "--plugin-dir " + shell_quoted(ESTBENCH_TEST_PLUGIN_DIR));
    ASSERT_EQ(result.exit_status, 0) << result.output;
    const auto rows = rows_without_timing(dir.path() / "tuned_leaderboard.csv");
    const std::size_t params = column(rows, "params"), space = column(rows, "search_space");
    ASSERT_GT(rows.size(), 1u);
    for (std::size_t r = 1; r < rows.size(); ++r) {
        EXPECT_EQ(rows[r][space], "gain=linear[0,4]");
        ASSERT_EQ(rows[r][params].rfind("gain=", 0), 0u);
        const double gain = std::stod(rows[r][params].substr(5));
        EXPECT_NEAR(gain, 1.0, 0.05) << rows[r][params];
    }
}

// The planted matrix with gain searched on [0.1, 0.5] only (the optimum, about 1, outside).
fs::path narrow_planted_matrix(const ScratchDir& dir, const std::string& widen_bounds) {
    std::string text = read_all(kTuningFixtures / "planted_matrix.yaml");
    for (const char* scenario : {"../matrix/short_toy.yaml", "short_fast.yaml"}) {
        const auto at = text.find(scenario);
        text.replace(at, std::string(scenario).size(), (kTuningFixtures / scenario).lexically_normal().string());
    }
    text += "  widen_bounds: " + widen_bounds + "\n"
            "  estimators:\n"
            "    scaled_difference:\n"
            "      search: {gain: {low: 0.1, high: 0.5, scale: linear}}\n";
    return dir.write("narrow_" + widen_bounds + ".yaml", text);
}

TEST(TuneCommand, AChoiceAtAnEndOfItsRangeWidensItUntilTheOptimumIsInside) {
    ScratchDir dir;
    const auto result = run_cli("tune " + shell_quoted(narrow_planted_matrix(dir, "2")) + " -o " +
                                shell_quoted(dir.path() / "out") + " --plugin-dir " + shell_quoted(ESTBENCH_TEST_PLUGIN_DIR));
    ASSERT_EQ(result.exit_status, 0) << result.output;
    const auto rows = rows_without_timing(dir.path() / "out" / "tuned_leaderboard.csv");
    const std::size_t params = column(rows, "params"), space = column(rows, "search_space"),
                      at_bound = column(rows, "at_bound"), protocol = column(rows, "protocol");
    ASSERT_GT(rows.size(), 1u);
    for (std::size_t r = 1; r < rows.size(); ++r) {
        if (rows[r][protocol] != "tuned_all") continue;
        // [0.1, 0.5] -> [0.1, 0.9] -> [0.1, 1.7] (each widening adds the range's span): the
        // optimum is inside after two.
        EXPECT_EQ(rows[r][space].rfind("gain=linear[0.1,1.7", 0), 0u) << rows[r][space];
        EXPECT_EQ(rows[r][at_bound], "");
        EXPECT_NEAR(std::stod(rows[r][params].substr(5)), 1.0, 0.05) << rows[r][params];
    }
    const std::string history = read_all(dir.path() / "out" / "tuning" / "history.csv");
    EXPECT_NE(history.find("widened2_global"), std::string::npos);
}

TEST(TuneCommand, WithoutWideningAPinnedChoiceIsNamedInAtBound) {
    ScratchDir dir;
    const auto result = run_cli("tune " + shell_quoted(narrow_planted_matrix(dir, "0")) + " -o " +
                                shell_quoted(dir.path() / "out") + " --plugin-dir " + shell_quoted(ESTBENCH_TEST_PLUGIN_DIR));
    ASSERT_EQ(result.exit_status, 0) << result.output;
    EXPECT_NE(result.output.find("at an end of their search range"), std::string::npos) << result.output;
    const auto rows = rows_without_timing(dir.path() / "out" / "tuned_leaderboard.csv");
    const std::size_t params = column(rows, "params"), at_bound = column(rows, "at_bound");
    for (std::size_t r = 1; r < rows.size(); ++r) {
        EXPECT_EQ(rows[r][at_bound], "gain=high (not widened: widen_bounds is 0)");
        EXPECT_NEAR(std::stod(rows[r][params].substr(5)), 0.5, 0.005) << rows[r][params];
    }
}

TEST(TuneCommand, OverlappingSeedsStopBeforeAnythingRuns) {
    ScratchDir dir;
    const std::string matrix = read_all(kTuningFixtures / "tuning_matrix.yaml");
    const std::string bad = matrix.substr(0, matrix.find("  training_seeds:")) + "  training_seeds: [1, 101]\n  held_out_seeds: [1, 2, 3]\n" +
                            matrix.substr(matrix.find("  objective:"));
    std::string moved = bad;
    for (const char* scenario : {"../matrix/short_toy.yaml", "short_fast.yaml"}) {
        const auto at = moved.find(scenario);
        moved.replace(at, std::string(scenario).size(), (kTuningFixtures / scenario).lexically_normal().string());
    }
    const auto file = dir.write("bad.yaml", moved);
    const auto result = run_cli("tune " + shell_quoted(file) + " -o " + shell_quoted(dir.path() / "out"));
    EXPECT_NE(result.exit_status, 0);
    EXPECT_NE(result.output.find("seed 1 is both a training seed and a held-out seed"), std::string::npos)
        << result.output;
    EXPECT_FALSE(fs::exists(dir.path() / "out" / "tuned_leaderboard.csv"));
}

}  // namespace
}  // namespace estbench
