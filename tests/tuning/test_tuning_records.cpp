// The worker's report lines read back exactly (a replayed value is the measured value, bit
// for bit), and text that is not a report line is not taken for one.
#include "tuning/tuning_records.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

std::string without_newline(std::string s) {
    s.pop_back();
    return s;
}

TEST(TuningRecords, MeasurementsRoundTripExactly) {
    const Measurement m{41, 2, {false, 0.1 + 0.2, "seed 3: update failed\tat sample 5\nbadly"}};
    const auto parsed = parse_report_line(without_newline(measurement_line(m)));
    ASSERT_TRUE(parsed);
    EXPECT_EQ(parsed->kind, "M");
    EXPECT_EQ(parsed->measurement.index, 41u);
    EXPECT_EQ(parsed->measurement.scenario, 2u);
    EXPECT_FALSE(parsed->measurement.value.ok);
    EXPECT_EQ(parsed->measurement.value.value, 0.1 + 0.2);
    EXPECT_EQ(parsed->measurement.value.note, "seed 3: update failed at sample 5 badly");
}

TEST(TuningRecords, HistoryAndChosenRoundTrip) {
    const HistoryRecord r{"loso:chirp", "local", 17, "q=0.0123;r=0", 1.0 / 3.0, "a=0.1;b=0.2", ""};
    const auto h = parse_report_line(without_newline(history_line(r)));
    ASSERT_TRUE(h);
    EXPECT_EQ(h->history.objective, r.objective);
    EXPECT_EQ(h->history.phase, r.phase);
    EXPECT_EQ(h->history.evaluation, 17u);
    EXPECT_EQ(h->history.params, r.params);
    EXPECT_EQ(h->history.value, r.value);
    EXPECT_EQ(h->history.per_scenario, r.per_scenario);
    const ChosenConfiguration c{"all", {0.0123456789012345, 16, 1e-300}, "q=0.0123456789012345", 2.5, 36,
                                "q=log[1e-08,1e+08]", "q=high (the declared limit)"};
    const auto p = parse_report_line(without_newline(chosen_line(c)));
    ASSERT_TRUE(p);
    EXPECT_EQ(p->chosen.parameter_values, c.parameter_values);
    EXPECT_EQ(p->chosen.evaluations, 36u);
    EXPECT_EQ(p->chosen.training_value, 2.5);
    EXPECT_EQ(p->chosen.search_space, c.search_space);
    EXPECT_EQ(p->chosen.at_bound, c.at_bound);
}

TEST(TuningRecords, OtherTextIsNotALine) {
    EXPECT_FALSE(parse_report_line("terminate called after throwing an instance of 'x'"));
    EXPECT_FALSE(parse_report_line("M\t1\t2"));
    EXPECT_FALSE(parse_report_line("M\tx\t2\tok\t1\t"));
    EXPECT_TRUE(parse_report_line("END"));
    const auto b = parse_report_line(without_newline(begin_measurement_line(3, 1)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->kind, "B");
    EXPECT_EQ(b->measurement.index, 3u);
}

}  // namespace
}  // namespace estbench
