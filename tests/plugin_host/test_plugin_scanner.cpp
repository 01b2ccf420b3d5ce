// The plugin scanner: every hostile load-time behaviour (crash, hang, exit at load, crash at
// unload) ends only the scanner process and gives a refusal with the reason; a good library is
// described exactly as loading it in-process describes it; results are cached by path, size,
// mtime and SHA-256, and a changed file is scanned again.
#include "plugin_host/plugin_library.hpp"
#include "plugin_host/plugin_scanner.hpp"
#include "plugin_host/scan_cache.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

namespace estbench {
namespace {

using estbench::testing::ScratchDir;

const std::filesystem::path kHostile = ESTBENCH_HOSTILE_PLUGIN_DIR;
const std::filesystem::path kPlugins = ESTBENCH_PLUGIN_DIR;

std::filesystem::path hostile(const std::string& name) { return kHostile / name / (name + ".so"); }

ScanOptions options_in(const ScratchDir& dir, double timeout_s = 5.0) {
    ScanOptions options;
    options.timeout_s = timeout_s;
    options.cache_dir = dir / "cache";
    return options;
}

void expect_refused(const std::string& name, const std::string& words, double timeout_s = 5.0) {
    ScratchDir dir;
    const ScanResult result = scan_plugin(hostile(name), options_in(dir, timeout_s));
    EXPECT_FALSE(result.passed) << name;
    EXPECT_NE(result.reason.find(words), std::string::npos) << name << ": " << result.reason;
    EXPECT_EQ(result.sha256.size(), 64u) << name;
}

TEST(PluginScanner, RefusesALibraryThatCrashesAtLoad) {
    expect_refused("load_crash", "fails at load: the scanner process was killed by signal 11");
}

TEST(PluginScanner, RefusesALibraryThatExitsAtLoad) {
    expect_refused("load_exit", "fails at load: the scanner process exited with status 0");
}

TEST(PluginScanner, RefusesALibraryThatHangsAtLoadAtTheScanLimit) {
    const auto start = std::chrono::steady_clock::now();
    expect_refused("load_hang", "hangs at load", 1.0);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
}

TEST(PluginScanner, RefusesALibraryThatCrashesAtUnload) {
    expect_refused("unload_crash", "fails at unload: the scanner process was killed by signal 11");
}

TEST(PluginScanner, RefusesDuplicateParameterNames) {
    expect_refused("duplicate_parameters", "two parameters are named 'gain'");
}

TEST(PluginScanner, DescribesAGoodLibraryAsLoadingItDoes) {
    ScratchDir dir;
    const auto file = kPlugins / "kalman.so";
    const ScanResult result = scan_plugin(file, options_in(dir));
    ASSERT_TRUE(result.passed) << result.reason;
    auto opened = PluginLibrary::open(file);
    const auto& library = std::get<std::shared_ptr<const PluginLibrary>>(opened);
    EXPECT_EQ(plugin_info_text(result.info), plugin_info_text(library->info()));
    EXPECT_EQ(result.info.file, file);
    EXPECT_EQ(result.info.sha256, result.sha256);
    const auto parsed = parse_plugin_info_text(plugin_info_text(result.info));
    ASSERT_TRUE(parsed);
    EXPECT_EQ(plugin_info_text(*parsed), plugin_info_text(result.info));
}

TEST(PluginScanner, CachesResultsUntilTheFileChanges) {
    ScratchDir dir;
    const auto copy = dir / "load_crash.so";
    std::filesystem::copy_file(hostile("load_crash"), copy);
    const ScanOptions options = options_in(dir);
    const ScanResult first = scan_plugin(copy, options);
    EXPECT_FALSE(first.passed);
    EXPECT_FALSE(first.from_cache);
    const ScanResult second = scan_plugin(copy, options);
    EXPECT_TRUE(second.from_cache);
    EXPECT_FALSE(second.passed);
    EXPECT_NE(second.reason.find("fails at load"), std::string::npos) << second.reason;
    EXPECT_NE(second.reason.find("(cached scan result)"), std::string::npos) << second.reason;

    // Another library at the same path: size, mtime and hash differ, so it is scanned again.
    std::filesystem::remove(copy);
    std::filesystem::copy_file(kPlugins / "finite_difference.so", copy);
    const ScanResult replaced = scan_plugin(copy, options);
    EXPECT_FALSE(replaced.from_cache);
    EXPECT_TRUE(replaced.passed) << replaced.reason;
    EXPECT_EQ(replaced.info.id, "finite_difference");
    EXPECT_TRUE(scan_plugin(copy, options).from_cache);
}

TEST(PluginScanner, ARefusalAtTheTimeLimitIsRescannedWithALongerLimit) {
    ScratchDir dir;
    const ScanResult first = scan_plugin(hostile("load_hang"), options_in(dir, 0.5));
    ASSERT_FALSE(first.passed);
    EXPECT_TRUE(scan_plugin(hostile("load_hang"), options_in(dir, 0.5)).from_cache);
    EXPECT_FALSE(scan_plugin(hostile("load_hang"), options_in(dir, 0.8)).from_cache);
}

TEST(PluginScanner, ACorruptCacheEntryIsIgnored) {
    ScratchDir dir;
    const ScanOptions options = options_in(dir);
    const auto file = kPlugins / "finite_difference.so";
    ASSERT_TRUE(scan_plugin(file, options).passed);
    for (const auto& entry : std::filesystem::directory_iterator(*options.cache_dir))
        std::ofstream(entry.path(), std::ios::trunc) << "garbage\n";
    const ScanResult again = scan_plugin(file, options);
    EXPECT_TRUE(again.passed);
    EXPECT_FALSE(again.from_cache);
}

}  // namespace
}  // namespace estbench
