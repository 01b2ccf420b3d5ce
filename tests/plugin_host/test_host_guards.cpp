// The host's guards at the C boundary, in-process, against raw-C plugins: an exception that
// escapes create or update is a PluginError naming the plugin, an OK create that gives a NULL
// instance is an error, and an error message without its NUL is cut at the buffer's end.
#include "plugin_host/estimator_instance.hpp"
#include "plugin_host/plugin_catalog.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

const std::filesystem::path kHostile = ESTBENCH_HOSTILE_PLUGIN_DIR;

std::shared_ptr<const PluginLibrary> load(const std::string& name) {
    const PluginCatalog catalog = PluginCatalog::discover({kHostile / name});
    auto library = catalog.find(name);
    EXPECT_TRUE(library) << name << ": " << catalog.why_missing(name);
    return library;
}

EstimatorSetup setup(std::vector<double> parameters) {
    return EstimatorSetup{2, 0.01, {}, std::move(parameters)};
}

std::string create_error(const std::shared_ptr<const PluginLibrary>& library, std::vector<double> parameters) {
    try {
        EstimatorInstance instance(library, setup(std::move(parameters)));
    } catch (const PluginError& e) {
        return e.what();
    }
    return "";
}

std::string update_error(EstimatorInstance& instance, int updates) {
    const double q[2] = {0.1, 0.2};
    try {
        for (int k = 0; k < updates; ++k) instance.update(0.01 * k, q);
    } catch (const PluginError& e) {
        return e.what();
    }
    return "";
}

TEST(HostGuards, AnExceptionEscapingCreateIsAPluginErrorNamingThePlugin) {
    const auto library = load("throws_across_abi");
    ASSERT_TRUE(library);
    EXPECT_EQ(create_error(library, {1.0}),
              "plugin 'throws_across_abi' let a C++ exception escape its create function (the C "
              "ABI forbids it): thrown out of create");
}

TEST(HostGuards, AnExceptionEscapingUpdateIsAPluginErrorNamingThePlugin) {
    const auto library = load("throws_across_abi");
    ASSERT_TRUE(library);
    EstimatorInstance instance(library, setup({0.0}));
    EXPECT_EQ(update_error(instance, 5),
              "plugin 'throws_across_abi' failed at t = 0.02 s: it let a C++ exception escape its "
              "update function (the C ABI forbids it): thrown out of update");
}

TEST(HostGuards, AnOkCreateWithANullInstanceIsAnError) {
    const auto library = load("null_instance");
    ASSERT_TRUE(library);
    EXPECT_EQ(create_error(library, {}),
              "plugin 'null_instance' reported success from create but gave no instance (NULL)");
}

TEST(HostGuards, AnUnterminatedErrorMessageIsCutAtTheBufferEnd) {
    const auto library = load("unterminated_error");
    ASSERT_TRUE(library);
    // The host's buffer is 1024 bytes; the plugin may write 1023, the last byte stays NUL.
    const std::string in_create = create_error(library, {1.0});
    EXPECT_EQ(in_create, "plugin 'unterminated_error' failed to create an estimator: " + std::string(1023, 'x'));
    EstimatorInstance instance(library, setup({0.0}));
    EXPECT_EQ(update_error(instance, 1),
              "plugin 'unterminated_error' failed at t = 0 s: " + std::string(1023, 'x'));
}

}  // namespace
}  // namespace estbench
