// PluginCatalog::discover and plugin_search_path: what is found where, what is refused, and
// that a library stays loaded exactly as long as something made from it lives.
#include "plugin_host/estimator_instance.hpp"
#include "plugin_host/plugin_catalog.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <optional>

namespace estbench {
namespace {

using estbench::testing::ScratchDir;

const std::filesystem::path kTestPlugins = ESTBENCH_TEST_PLUGIN_DIR;
const std::filesystem::path kPlugins = ESTBENCH_PLUGIN_DIR;

std::optional<std::string> refusal_of(const PluginCatalog& catalog, const std::string& file_name) {
    for (const auto& refused : catalog.refused())
        if (refused.file.filename() == file_name) return refused.reason;
    return std::nullopt;
}

// True when the dynamic loader has this file mapped (RTLD_NOLOAD never loads it).
bool is_loaded(const std::filesystem::path& file) {
    void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (handle == nullptr) return false;
    ::dlclose(handle);
    return true;
}

// Sets an environment variable for one test and restores it afterwards.
class ScopedEnvironment {
public:
    ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnvironment() {
        if (old_)
            ::setenv(name_, old_->c_str(), 1);
        else
            ::unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(PluginCatalog, ListsGoodTestPluginsAndRefusesEachBadOneWithItsReason) {
    const PluginCatalog catalog = PluginCatalog::discover({kTestPlugins});
    for (const char* id : {"constructor_throws", "update_throws", "setup_echo"})
        EXPECT_TRUE(catalog.find(id)) << id << " not found; found: " << catalog.id_list();
    EXPECT_FALSE(catalog.find("wrong_abi_major"));
    const auto expect_refused = [&](const char* file, const char* words) {
        const auto reason = refusal_of(catalog, file);
        ASSERT_TRUE(reason) << file << " was not refused";
        EXPECT_NE(reason->find(words), std::string::npos) << file << ": " << *reason;
    };
    expect_refused("no_entry_point.so", "not an estbench plugin");
    expect_refused("wrong_abi_major.so", "ABI 99.0");
    expect_refused("info_throws.so", "returned no descriptor");
    expect_refused("not_a_library.so", "invalid ELF header");
}

TEST(PluginCatalog, TwoLibrariesWithOneIdAreAConflictNamingBothAndNeitherIsLoaded) {
    ScratchDir dir;
    std::filesystem::copy_file(kPlugins / "finite_difference.so", dir / "a.so");
    std::filesystem::copy_file(kPlugins / "finite_difference.so", dir / "b.so");
    const PluginCatalog catalog = PluginCatalog::discover({dir.path()});
    EXPECT_TRUE(catalog.plugins().empty());
    EXPECT_FALSE(catalog.find("finite_difference"));
    for (const char* file : {"a.so", "b.so"}) {
        const auto reason = refusal_of(catalog, file);
        ASSERT_TRUE(reason) << file;
        EXPECT_NE(reason->find("duplicate id 'finite_difference'"), std::string::npos) << *reason;
        EXPECT_NE(reason->find((dir / "a.so").string()), std::string::npos) << *reason;
        EXPECT_NE(reason->find((dir / "b.so").string()), std::string::npos) << *reason;
        EXPECT_NE(reason->find("--plugin finite_difference=PATH"), std::string::npos) << *reason;
    }
    const std::string why = catalog.why_missing("finite_difference");
    EXPECT_NE(why.find("is given by 2 libraries: " + (dir / "a.so").string() + ", " +
                       (dir / "b.so").string()),
              std::string::npos)
        << why;
    EXPECT_EQ(catalog.conflicts().at("finite_difference").size(), 2u);
    EXPECT_FALSE(is_loaded(dir / "a.so"));
    EXPECT_FALSE(is_loaded(dir / "b.so"));
}

TEST(PluginCatalog, AChoiceResolvesAConflictAndTheOtherFileIsListedAsNotUsed) {
    ScratchDir dir;
    std::filesystem::copy_file(kPlugins / "finite_difference.so", dir / "a.so");
    std::filesystem::copy_file(kPlugins / "finite_difference.so", dir / "b.so");
    CatalogOptions options;
    options.chosen["finite_difference"] = dir / "b.so";
    const PluginCatalog catalog = PluginCatalog::discover({dir.path()}, options);
    ASSERT_TRUE(catalog.find("finite_difference"));
    EXPECT_EQ(catalog.find("finite_difference")->info().file, dir / "b.so");
    EXPECT_EQ(catalog.find("finite_difference")->info().sha256.size(), 64u);
    const auto reason = refusal_of(catalog, "a.so");
    ASSERT_TRUE(reason);
    EXPECT_NE(reason->find("not used"), std::string::npos) << *reason;
}

TEST(PluginCatalog, AnImpossibleChoiceIsAnError) {
    CatalogOptions wrong_id;
    wrong_id.chosen["kalman"] = kPlugins / "finite_difference.so";
    EXPECT_THROW(PluginCatalog::discover({kPlugins}, wrong_id), PluginChoiceError);
    CatalogOptions missing;
    missing.chosen["kalman"] = "/nonexistent/kalman.so";
    EXPECT_THROW(PluginCatalog::discover({kPlugins}, missing), PluginChoiceError);
    EXPECT_THROW(parse_plugin_choice("kalman"), PluginChoiceError);
    EXPECT_EQ(parse_plugin_choice("kalman=/x/k.so").second, "/x/k.so");
}

TEST(PluginCatalog, TheSameFolderTwiceIsNotADuplicateAndMissingFoldersAreSkipped) {
    const PluginCatalog catalog =
        PluginCatalog::discover({kPlugins, "/nonexistent/estbench/plugins", kPlugins});
    EXPECT_TRUE(catalog.find("finite_difference"));
    EXPECT_FALSE(refusal_of(catalog, "finite_difference.so"));
}

TEST(PluginCatalog, AUserLibraryWithAShippedIdDoesNotReplaceItSilently) {
    ScratchDir dir;
    std::filesystem::copy_file(kPlugins / "finite_difference.so", dir / "finite_difference.so");
    const PluginCatalog catalog = PluginCatalog::discover({dir.path(), kPlugins});
    EXPECT_FALSE(catalog.find("finite_difference"));
    EXPECT_TRUE(catalog.conflicts().count("finite_difference"));
    CatalogOptions options;
    options.chosen["finite_difference"] = dir / "finite_difference.so";
    const PluginCatalog chosen = PluginCatalog::discover({dir.path(), kPlugins}, options);
    ASSERT_TRUE(chosen.find("finite_difference"));
    EXPECT_EQ(chosen.find("finite_difference")->info().file, dir / "finite_difference.so");
}

TEST(PluginCatalog, ALibraryThatCrashesAtLoadIsRefusedAndNeverLoadedHere) {
    const std::filesystem::path hostile = ESTBENCH_HOSTILE_PLUGIN_DIR;
    const PluginCatalog catalog =
        PluginCatalog::discover({hostile / "load_crash", hostile / "load_exit", hostile / "unload_crash", kPlugins});
    EXPECT_TRUE(catalog.find("finite_difference"));
    EXPECT_TRUE(catalog.find("kalman"));
    for (const char* file : {"load_crash.so", "load_exit.so", "unload_crash.so"}) {
        EXPECT_TRUE(refusal_of(catalog, file)) << file;
        EXPECT_FALSE(is_loaded(hostile / std::filesystem::path(file).stem() / file)) << file;
    }
}

TEST(PluginCatalog, SearchPathIsCommandLineThenEnvironmentThenBuiltIn) {
    ScratchDir one;
    ScratchDir two;
    ScopedEnvironment environment(kPluginPathVariable,
                                  one.path().string() + "::" + two.path().string());
    const auto folders = plugin_search_path({"/from/command/line"});
    ASSERT_GE(folders.size(), 4u);
    EXPECT_EQ(folders[0], "/from/command/line");
    EXPECT_EQ(folders[1], one.path());
    EXPECT_EQ(folders[2], two.path());  // the empty entry between "::" is ignored
    EXPECT_EQ(folders[3].filename(), "plugins");
}

TEST(PluginCatalog, PluginsDroppedIntoAnEnvironmentFolderAreFound) {
    ScratchDir dir;
    std::filesystem::copy_file(kTestPlugins / "setup_echo.so", dir / "setup_echo.so");
    ScopedEnvironment environment(kPluginPathVariable, dir.path().string());
    const PluginCatalog catalog = PluginCatalog::discover(plugin_search_path({}));
    ASSERT_TRUE(catalog.find("setup_echo")) << catalog.id_list();
    EXPECT_EQ(catalog.find("setup_echo")->info().file, dir / "setup_echo.so");
}

TEST(PluginCatalog, IdListNamesEveryPluginOrSaysNone) {
    EXPECT_EQ(PluginCatalog::discover({}).id_list(), "(none)");
    ScratchDir dir;
    std::filesystem::copy_file(kPlugins / "finite_difference.so", dir / "a.so");
    std::filesystem::copy_file(kTestPlugins / "setup_echo.so", dir / "b.so");
    EXPECT_EQ(PluginCatalog::discover({dir.path()}).id_list(), "finite_difference, setup_echo");
}

TEST(PluginCatalog, ALibraryStaysLoadedWhileAnInstanceLivesAndUnloadsAfter) {
    ScratchDir dir;
    const auto file = dir / "finite_difference.so";
    std::filesystem::copy_file(kPlugins / "finite_difference.so", file);
    std::optional<EstimatorInstance> instance;
    {
        auto catalog = std::make_unique<PluginCatalog>(PluginCatalog::discover({dir.path()}));
        ASSERT_TRUE(catalog->find("finite_difference"));
        instance.emplace(catalog->find("finite_difference"), EstimatorSetup{1, 0.5, {}, {}});
        catalog.reset();  // the catalog and every library pointer it held are gone
    }
    EXPECT_TRUE(is_loaded(file));
    const double q0[] = {1.0};
    const double q1[] = {2.0};
    instance->update(0.0, q0);
    EXPECT_EQ(instance->update(0.5, q1).velocity_rad_s[0], 2.0);  // the plugin's code still runs
    instance.reset();
    // -fno-gnu-unique (estbench_add_plugin) lets dlclose really unload the library.
    EXPECT_FALSE(is_loaded(file));
}

TEST(PluginCatalog, AReplacedFileIsReloadedWithItsNewCode) {
    ScratchDir dir;
    const auto file = dir / "estimator.so";
    std::filesystem::copy_file(kPlugins / "finite_difference.so", file);
    EXPECT_TRUE(PluginCatalog::discover({dir.path()}).find("finite_difference"));
    std::filesystem::remove(file);
    std::filesystem::copy_file(kTestPlugins / "setup_echo.so", file);
    const PluginCatalog again = PluginCatalog::discover({dir.path()});
    EXPECT_TRUE(again.find("setup_echo")) << again.id_list();
    EXPECT_FALSE(again.find("finite_difference"));
}

}  // namespace
}  // namespace estbench
