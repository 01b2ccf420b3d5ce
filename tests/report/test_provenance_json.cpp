// provenance.json: valid JSON (read back with Boost.PropertyTree), every field present,
// texts escaped, the host-dependent columns named.
#include "report/provenance_json.hpp"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <gtest/gtest.h>

#include <sstream>

namespace estbench {
namespace {

TEST(ProvenanceJson, ReadsBackWithEveryField) {
    Provenance p;
    p.estbench_version = "0.1.0";
    p.git_commit = "abc123";
    p.git_state = "clean";
    p.command_line = "estbench run 'my matrix.yaml' -o \"out\"\t";
    p.date_utc = "2026-11-01T12:00:00Z";
    p.host_name = "box";
    p.host_cpu = "AMD EPYC";
    p.host_logical_cpus = 2;
    p.compiler = "GCC 12.2.0";
    p.build_type = "Release";
    p.matrix_file = "scenarios/default_matrix.yaml";
    p.matrix_sha256 = std::string(64, 'f');
    p.shard = "2/4";
    p.jobs = 2;
    p.truth_rate_hz = 10000;
    p.plugins = {{"kalman", "1.0.0", "/x/kalman.so", std::string(64, '1')}};
    p.scenarios = {{"toy", "scenarios/toy.yaml", std::string(64, '2')},
                   {"heavy", "scenarios/heavy.yaml", std::string(64, '3'), true}};
    p.runs_by_status = {{"ok", 10}, {"crashed", 1}};
    p.runs_planned = 11;
    p.host_dependent_columns = {"ns_per_sample", "ns_p99", "ns_max"};
    p.merged_from = {"a", "b"};
    p.merged_provenance_json = {"{\"tool\": \"estbench\"}", "null"};

    std::istringstream in(provenance_json_text(p));
    boost::property_tree::ptree tree;
    ASSERT_NO_THROW(boost::property_tree::read_json(in, tree));
    EXPECT_EQ(tree.get<std::string>("command_line"), p.command_line);
    EXPECT_EQ(tree.get<std::string>("git_commit"), "abc123");
    EXPECT_EQ(tree.get<std::string>("host.cpu"), "AMD EPYC");
    EXPECT_EQ(tree.get<int>("host.logical_cpus"), 2);
    EXPECT_EQ(tree.get<std::string>("matrix.sha256"), p.matrix_sha256);
    EXPECT_EQ(tree.get<std::string>("matrix.shard"), "2/4");
    EXPECT_EQ(tree.get<double>("matrix.truth_rate_hz"), 10000);
    EXPECT_EQ(tree.get_child("plugins").front().second.get<std::string>("sha256"), std::string(64, '1'));
    EXPECT_FALSE(tree.get_child("scenarios").front().second.get<bool>("allow_unrealistic"));
    EXPECT_TRUE(tree.get_child("scenarios").back().second.get<bool>("allow_unrealistic"));
    EXPECT_EQ(tree.get<int>("runs.ok"), 10);
    EXPECT_EQ(tree.get<int>("runs.planned"), 11);
    EXPECT_EQ(tree.get_child("timing.host_dependent_columns").size(), 3u);
    EXPECT_NE(tree.get<std::string>("timing.note").find("host"), std::string::npos);
    EXPECT_EQ(tree.get<double>("timing.clock_overhead_ns_per_update"), 0.0);
    EXPECT_EQ(tree.get_child("merged_provenance").front().second.get<std::string>("tool"), "estbench");
}

}  // namespace
}  // namespace estbench
