// Every hostile raw-C plugin (tests/test_plugins/hostile) through all three commands that load
// plugins, `plugins`, `apply` and `run`, via the real binary: each command ends within its
// limits, with the exit code for the case and a message naming the plugin and the reason, and
// the good plugins' listing, estimates and results are byte-identical to those of the same
// command without the bad library.
#include "runner/cli_run.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace estbench {
namespace {

using testing::read_text;
using testing::ScratchDir;
using testing::shell_quoted;

const std::filesystem::path kHostile = ESTBENCH_HOSTILE_PLUGIN_DIR;
const std::filesystem::path kPlugins = ESTBENCH_PLUGIN_DIR;
const std::filesystem::path kFixtures = std::filesystem::path(ESTBENCH_SOURCE_DIR) / "tests" / "fixtures" / "matrix";

struct Result {
    int exit_code = -1;
    std::string out;  // stdout
    std::string err;  // stderr
    double wall_s = 0.0;
};

// Runs `estbench <arguments>` in `dir` with a scan cache of the test's own.
Result estbench(const ScratchDir& dir, const std::string& arguments) {
    const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string command = "cd " + shell_quoted(dir.path()) + " && ESTBENCH_SCAN_CACHE=" +
                                shell_quoted(dir / "scan-cache") + " '" ESTBENCH_CLI "' " + arguments +
                                " > " + shell_quoted(out) + " 2> " + shell_quoted(err);
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());
    Result r;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
}

std::string dir_of(const std::string& name) { return " --plugin-dir " + shell_quoted(kHostile / name); }

bool contains(const std::string& text, const std::string& words) { return text.find(words) != std::string::npos; }

// stdout lines that do not mention `file`.
std::string lines_without(const std::string& text, const std::string& file) {
    std::istringstream in(text);
    std::string kept;
    for (std::string line; std::getline(in, line);)
        if (!contains(line, file)) kept += line + "\n";
    return kept;
}

// ---- plugins ----------------------------------------------------------------------------

struct LoadCase {
    const char* name;
    const char* reason;
};

const LoadCase kLoadCases[] = {
    {"load_crash", "fails at load: the scanner process was killed by signal 11"},
    {"load_exit", "fails at load: the scanner process exited with status 0"},
    {"load_hang", "hangs at load"},
    {"unload_crash", "fails at unload: the scanner process was killed by signal 11"},
    {"duplicate_parameters", "two parameters are named 'gain'"},
};

TEST(HostilePlugins, PluginsListsEachLoadTimeMisbehaviourAsRefusedAndTheRestUnchanged) {
    ScratchDir dir;
    const Result clean = estbench(dir, "plugins");
    ASSERT_EQ(clean.exit_code, 0) << clean.err;
    for (const LoadCase& c : kLoadCases) {
        const Result r = estbench(dir, "plugins --scan-timeout 1" + dir_of(c.name));
        EXPECT_EQ(r.exit_code, 0) << c.name << ": " << r.err;
        EXPECT_LT(r.wall_s, 60.0) << c.name;  // a scan limit of 1 s, on a loaded machine
        const std::string file = (kHostile / c.name / (std::string(c.name) + ".so")).string();
        EXPECT_TRUE(contains(r.out, "refused  " + file + ": ")) << c.name << ": " << r.out;
        EXPECT_TRUE(contains(r.out, c.reason)) << c.name << ": " << r.out;
        EXPECT_TRUE(contains(r.err, "[warning] plugin file refused: " + file)) << c.name << ": " << r.err;
        EXPECT_EQ(lines_without(r.out, file), clean.out) << c.name;
    }
}

TEST(HostilePlugins, ADuplicateOfAShippedIdIsNamedWithBothFilesAndAChoiceResolvesIt) {
    ScratchDir dir;
    const std::string fake = (kHostile / "fake_kalman" / "fake_kalman.so").string();
    const std::string shipped = (kPlugins / "kalman.so").string();
    const Result r = estbench(dir, "plugins" + dir_of("fake_kalman"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "refused  " + fake + ": duplicate id 'kalman': 2 libraries give it (" +
                                    fake + ", " + shipped + "); pick one with --plugin kalman=PATH"))
        << r.out;
    EXPECT_FALSE(contains(r.out, "\nkalman  ")) << r.out;
    const Result chosen = estbench(dir, "plugins" + dir_of("fake_kalman") + " --plugin kalman=" + shipped);
    EXPECT_EQ(chosen.exit_code, 0) << chosen.err;
    EXPECT_TRUE(contains(chosen.out, "\nkalman  ") && contains(chosen.out, "  (" + shipped + ")")) << chosen.out;
    EXPECT_TRUE(contains(chosen.out, "refused  " + fake + ": not used")) << chosen.out;
}

// ---- apply ------------------------------------------------------------------------------

std::string small_log() {
    std::ostringstream out;
    out << "t,q1,q2\n";
    for (int k = 0; k < 40; ++k) out << k / 64.0 << "," << 0.5 + k / 64.0 << "," << -(k / 32.0) << "\n";
    return out.str();
}

struct ApplyCase {
    const char* what;
    std::string arguments;  // plugin and options
    int exit_code;
    std::vector<std::string> words;  // in stderr
};

TEST(HostilePlugins, ApplyEndsEachUpdateMisbehaviourWithItsStatusAndExitCode) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", small_log());
    const std::string io = " -i " + shell_quoted(log) + " -o " + shell_quoted(dir / "est.csv");
    const std::string m = "misbehaves" + dir_of("misbehaves");
    const std::string who = "plugin 'misbehaves' (" + (kHostile / "misbehaves" / "misbehaves.so").string() + ")";
    const ApplyCase cases[] = {
        {"segfault", m + " --set mode=1", 3, {who, "crashed", "killed by signal 11"}},
        {"abort", m + " --set mode=2", 3, {who, "crashed", "killed by signal 6"}},
        {"hang", m + " --set mode=3 --timeout 1", 4, {who, "timeout", "--timeout 1 s"}},
        {"cpu", m + " --set mode=3 --cpu-limit 1 --timeout 300", 3, {who, "cpu_time_exceeded", "--cpu-limit 1 s"}},
        {"exit(0)", m + " --set mode=4", 3, {who, "crashed", "exited with status 0 before it sent a result"}},
        {"runaway", m + " --set mode=5 --memory-limit 1024", 3, {who, "out_of_memory", "--memory-limit 1024 MiB"}},
        {"1e300", m + " --set mode=8", 3, {"invalid_output", "velocity of joint 1 is 1.0000000000000001e+300, beyond the physical bound 1000000"}},
        {"escaping exception", "throws_across_abi" + dir_of("throws_across_abi"), 3,
         {"plugin 'throws_across_abi'", "let a C++ exception escape its update function"}},
        {"null instance", "null_instance" + dir_of("null_instance"), 3,
         {"plugin 'null_instance' reported success from create but gave no instance (NULL)"}},
        {"unterminated error", "unterminated_error" + dir_of("unterminated_error"), 3,
         {"plugin 'unterminated_error' failed at t = 0 s: " + std::string(1023, 'x') + "; nothing written"}},
    };
    for (const ApplyCase& c : cases) {
        const Result r = estbench(dir, "apply " + c.arguments + io);
        EXPECT_EQ(r.exit_code, c.exit_code) << c.what << ": " << r.err;
        for (const std::string& words : c.words) EXPECT_TRUE(contains(r.err, words)) << c.what << ": " << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir / "est.csv")) << c.what;
        EXPECT_LT(r.wall_s, 300.0) << c.what;  // generous: the limits themselves are tested above
    }
}

TEST(HostilePlugins, ApplyFinishesWhenTheWorkerExitsAndWritesWhereAskedAfterAChdir) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", small_log());
    const std::string m = "misbehaves" + dir_of("misbehaves");
    const Result good = estbench(dir, "apply " + m + " --set mode=0 -i log.csv -o good.csv");
    ASSERT_EQ(good.exit_code, 0) << good.err;
    // A worker that forks a child holding its pipe: done as soon as the worker exits.
    const Result forks = estbench(dir, "apply " + m + " --set mode=6 -i log.csv -o forks.csv");
    EXPECT_EQ(forks.exit_code, 0) << forks.err;
    EXPECT_LT(forks.wall_s, 60.0);  // not the hour its child sleeps
    EXPECT_EQ(read_text(dir / "forks.csv"), read_text(dir / "good.csv"));
    // A plugin that calls chdir("/"): the relative -o still means the folder apply started in.
    const Result moves = estbench(dir, "apply " + m + " --set mode=7 -i log.csv -o moved.csv");
    EXPECT_EQ(moves.exit_code, 0) << moves.err;
    EXPECT_EQ(read_text(dir / "moved.csv"), read_text(dir / "good.csv"));
}

TEST(HostilePlugins, ApplyWithALoadTimeMisbehaverBesideGivesTheSameEstimates) {
    ScratchDir dir;
    const auto log = dir.write("log.csv", small_log());
    const Result clean = estbench(dir, "apply finite_difference -i log.csv -o clean.csv");
    ASSERT_EQ(clean.exit_code, 0) << clean.err;
    for (const LoadCase& c : kLoadCases) {
        const Result r = estbench(dir, "apply finite_difference --scan-timeout 1" + dir_of(c.name) +
                                           " -i log.csv -o with.csv");
        EXPECT_EQ(r.exit_code, 0) << c.name << ": " << r.err;
        EXPECT_EQ(read_text(dir / "with.csv"), read_text(dir / "clean.csv")) << c.name;
        std::filesystem::remove(dir / "with.csv");
    }
    // A duplicate of the id asked for: an error naming both files, exit 2, unless chosen.
    const std::string shipped = (kPlugins / "kalman.so").string();
    const std::string kalman_io = " --noise-bound 0.01 -i log.csv -o ";
    const Result dup = estbench(dir, "apply kalman" + dir_of("fake_kalman") + kalman_io + "k.csv");
    EXPECT_EQ(dup.exit_code, 2) << dup.err;
    EXPECT_TRUE(contains(dup.err, "plugin id 'kalman' is given by 2 libraries: " +
                                      (kHostile / "fake_kalman" / "fake_kalman.so").string() + ", " + shipped))
        << dup.err;
    const Result chosen =
        estbench(dir, "apply kalman" + dir_of("fake_kalman") + " --plugin kalman=" + shipped + kalman_io + "k.csv");
    EXPECT_EQ(chosen.exit_code, 0) << chosen.err;
    const Result alone = estbench(dir, "apply kalman" + kalman_io + "k_alone.csv");
    ASSERT_EQ(alone.exit_code, 0) << alone.err;
    EXPECT_EQ(read_text(dir / "k.csv"), read_text(dir / "k_alone.csv"));
}

// ---- run --------------------------------------------------------------------------------

std::string matrix_text(const std::string& name, const std::string& estimators,
                        const std::string& limits = "  timeout_s: 3\n  memory_mib: 1024\n") {
    return "name: " + name + "\nscenarios: [" + (kFixtures / "short_toy.yaml").string() +
           "]\nrates_hz: [50]\ntruth_rate_hz: 1000\nsensors:\n  uniform:\n"
           "    noise: {kind: uniform, bound_rad: 0.01}\nseeds: [1]\nestimators:\n" + estimators +
           "limits:\n" + limits + "keep: none\n";
}

const char* kGood = "  - plugin: finite_difference\n  - plugin: kalman\n";

TEST(HostilePlugins, RunRecordsEveryMisbehaviourAndTheGoodResultsAreUnchanged) {
    ScratchDir dir;
    std::string bad;
    for (int mode = 1; mode <= 8; ++mode)
        if (mode != 5)  // the runaway allocation has a test of its own (a longer time limit)
        bad += "  - plugin: misbehaves\n    parameters: {mode: " + std::to_string(mode) + "}\n";
    bad += "  - plugin: throws_across_abi\n  - plugin: null_instance\n  - plugin: unterminated_error\n";
    std::string dirs;
    for (const char* name : {"misbehaves", "throws_across_abi", "null_instance", "unterminated_error",
                             "load_crash", "load_exit", "load_hang", "unload_crash", "duplicate_parameters"})
        dirs += dir_of(name);
    const auto matrix = dir.write("hostile.yaml", matrix_text("hostile", kGood + bad));
    const Result r = estbench(dir, "run hostile.yaml -o out -j 2 --scan-timeout 1 --cache-dir cache" + dirs);
    ASSERT_EQ(r.exit_code, 2) << r.err;  // finished; the hostile runs failed
    EXPECT_LT(r.wall_s, 300.0);
    for (const char* name : {"load_crash", "load_exit", "load_hang", "unload_crash", "duplicate_parameters"})
        EXPECT_TRUE(contains(r.err, "[warning] plugin file refused: " +
                                        (kHostile / name / (std::string(name) + ".so")).string()))
            << name << ": " << r.err;

    const auto rows = testing::rows_without_timing(dir / "out" / "runs.csv");
    const std::size_t estimator = testing::column(rows, "estimator"), params = testing::column(rows, "params"),
                      status = testing::column(rows, "status"), message = testing::column(rows, "message");
    struct Expected {
        std::string config, status, words;
    };
    const Expected expected[] = {
        {"misbehaves mode=1;at_sample=6", "crashed", "killed by signal 11"},
        {"misbehaves mode=2;at_sample=6", "crashed", "killed by signal 6"},
        {"misbehaves mode=3;at_sample=6", "timeout", "limits.timeout_s = 3 s"},
        {"misbehaves mode=4;at_sample=6", "crashed", "exited with status 0 before it sent a result"},
        {"misbehaves mode=6;at_sample=6", "ok", ""},
        {"misbehaves mode=7;at_sample=6", "ok", ""},
        {"misbehaves mode=8;at_sample=6", "invalid_output", "beyond the physical bound 1000000"},
        {"throws_across_abi in_create=0", "error", "let a C++ exception escape its update function"},
        {"null_instance ", "error", "gave no instance (NULL)"},
        {"unterminated_error in_create=0", "error", std::string(1023, 'x')},
    };
    for (const Expected& e : expected) {
        bool found = false;
        for (std::size_t i = 1; i < rows.size(); ++i) {
            if (rows[i][estimator] + " " + rows[i][params] != e.config) continue;
            found = true;
            EXPECT_EQ(rows[i][status], e.status) << e.config << ": " << rows[i][message];
            EXPECT_TRUE(contains(rows[i][message], e.words)) << e.config << ": " << rows[i][message];
        }
        EXPECT_TRUE(found) << e.config;
    }

    // The good configurations alone, without any bad library, give the same rows.
    dir.write("clean.yaml", matrix_text("clean", kGood));
    const Result clean = estbench(dir, "run clean.yaml -o clean --cache-dir cache");
    ASSERT_EQ(clean.exit_code, 0) << clean.err;
    auto good_rows = rows;
    std::erase_if(good_rows, [&](const std::vector<std::string>& row) {
        return row[estimator] != "estimator" && row[estimator] != "finite_difference" && row[estimator] != "kalman";
    });
    EXPECT_EQ(good_rows, testing::rows_without_timing(dir / "clean" / "runs.csv"));
}

TEST(HostilePlugins, RunStopsARunawayAllocationAtTheMemoryLimit) {
    ScratchDir dir;
    dir.write("runaway.yaml", matrix_text("runaway", "  - plugin: misbehaves\n    parameters: {mode: 5}\n" +
                                                         std::string(kGood),
                                          "  timeout_s: 120\n"));
    // The matrix says nothing of memory: --memory-limit sets it (the default is 8192 MiB).
    const Result r = estbench(dir, "run runaway.yaml -o out --memory-limit 512" + dir_of("misbehaves"));
    ASSERT_EQ(r.exit_code, 2) << r.err;  // finished; the runaway run failed
    const auto rows = testing::rows_without_timing(dir / "out" / "runs.csv");
    const std::size_t estimator = testing::column(rows, "estimator"), status = testing::column(rows, "status"),
                      message = testing::column(rows, "message");
    for (std::size_t i = 1; i < rows.size(); ++i) {
        if (rows[i][estimator] != "misbehaves") {
            EXPECT_EQ(rows[i][status], "ok") << rows[i][estimator];
            continue;
        }
        EXPECT_EQ(rows[i][status], "out_of_memory") << rows[i][message];
        EXPECT_TRUE(contains(rows[i][message], "reached limits.memory_mib = 512 MiB (peak resident "))
            << rows[i][message];
    }
}

TEST(HostilePlugins, RunFailsBeforeAnyRunForAnUnknownOrDuplicatedId) {
    ScratchDir dir;
    dir.write("typo.yaml", matrix_text("typo", "  - plugin: finite_diference\n"));
    const Result typo = estbench(dir, "run typo.yaml -o typo");
    EXPECT_NE(typo.exit_code, 0);
    EXPECT_TRUE(contains(typo.err, "no plugin with id 'finite_diference' was found (found: ")) << typo.err;
    EXPECT_TRUE(contains(typo.err, "finite_difference")) << typo.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "typo" / "runs"));

    dir.write("dup.yaml", matrix_text("dup", kGood));
    const Result dup = estbench(dir, "run dup.yaml -o dup" + dir_of("fake_kalman"));
    EXPECT_NE(dup.exit_code, 0);
    EXPECT_TRUE(contains(dup.err, "plugin id 'kalman' is given by 2 libraries: " +
                                      (kHostile / "fake_kalman" / "fake_kalman.so").string()))
        << dup.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "dup" / "runs"));
}

TEST(HostilePlugins, TheRunIdCarriesTheLibrarysHash) {
    ScratchDir dir;
    const auto copy_dir = dir / "copy";
    std::filesystem::create_directories(copy_dir);
    dir.write("m.yaml", matrix_text("m", "  - plugin: finite_difference\n"));
    const Result shipped = estbench(dir, "run m.yaml -o a --cache-dir cache");
    ASSERT_EQ(shipped.exit_code, 0) << shipped.err;
    // The same id and version from a library with other bytes (here: the fake kalman's code
    // would not do; a copy of the shipped library with one appended byte).
    {
        std::filesystem::copy_file(kPlugins / "finite_difference.so", copy_dir / "finite_difference.so");
        std::ofstream(copy_dir / "finite_difference.so", std::ios::app | std::ios::binary) << '\n';
    }
    const Result other = estbench(dir, "run m.yaml -o b --cache-dir cache --plugin finite_difference=" +
                                           (copy_dir / "finite_difference.so").string());
    ASSERT_EQ(other.exit_code, 0) << other.err;
    auto run_files = [&](const char* folder) {
        std::set<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(dir / folder / "runs"))
            names.insert(entry.path().filename().string());
        return names;
    };
    const auto a = run_files("a"), b = run_files("b");
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_NE(*a.begin(), *b.begin());  // same id, version, params and cell; other bytes
    // Provenance carries the hash of the library that ran.
    const Result listing = estbench(dir, "plugins --plugin finite_difference=" +
                                             (copy_dir / "finite_difference.so").string());
    const auto at = listing.out.find("(" + (copy_dir / "finite_difference.so").string() + ")");
    ASSERT_NE(at, std::string::npos) << listing.out;
    const auto sha_at = listing.out.find("sha256 ", at);
    ASSERT_NE(sha_at, std::string::npos);
    const std::string sha = listing.out.substr(sha_at + 7, 64);
    EXPECT_TRUE(contains(read_text(dir / "b" / "provenance.json"), sha)) << sha;
    EXPECT_FALSE(contains(read_text(dir / "a" / "provenance.json"), sha));
}

}  // namespace
}  // namespace estbench
