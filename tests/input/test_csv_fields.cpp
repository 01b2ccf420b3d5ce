// Number parsing for CSV fields: exact values, and the sentence for each kind of bad text.
#include "input/csv_fields.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace estbench {
namespace {

template <class T>
T value(const FieldValue<T>& v) {
    EXPECT_TRUE(std::holds_alternative<T>(v)) << std::get<std::string>(v);
    return std::holds_alternative<T>(v) ? std::get<T>(v) : T{};
}

template <class T>
std::string problem(const FieldValue<T>& v) {
    return std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : "(a value)";
}

TEST(ParseFiniteDouble, ReadsDecimalsExactly) {
    EXPECT_EQ(value(parse_finite_double("0.1", "")), 0.1);
    EXPECT_EQ(value(parse_finite_double("+2.5", "")), 2.5);
    EXPECT_EQ(value(parse_finite_double("-1e-3", "")), -0.001);
    EXPECT_EQ(value(parse_finite_double("1.7976931348623157e308", "")),
              std::numeric_limits<double>::max());
    EXPECT_EQ(value(parse_finite_double("5e-324", "")), std::numeric_limits<double>::denorm_min());
}

TEST(ParseFiniteDouble, SaysWhatIsWrong) {
    EXPECT_EQ(problem(parse_finite_double("", "rad")), "expected a number (rad), the field is empty");
    EXPECT_EQ(problem(parse_finite_double("nan", "rad")), "expected a finite number (rad), got 'nan'");
    EXPECT_EQ(problem(parse_finite_double("-inf", "s")), "expected a finite number (s), got '-inf'");
    EXPECT_EQ(problem(parse_finite_double("1,5", "")), "expected a number, got '1,5'");
    EXPECT_EQ(problem(parse_finite_double("0x10", "")), "expected a number, got '0x10'");
    EXPECT_EQ(problem(parse_finite_double("+-1", "")), "expected a number, got '+-1'");
    EXPECT_EQ(problem(parse_finite_double("+", "")), "expected a number, got '+'");
    EXPECT_NE(problem(parse_finite_double("1e400", "")).find("out of the range"), std::string::npos);
    EXPECT_EQ(problem(parse_finite_double(std::string(60, '9') + "x", "")),
              "expected a number, got '" + std::string(40, '9') + "...'");
}

TEST(ParseIntegers, ReadNanosecondsAndSequenceNumbers) {
    EXPECT_EQ(value(parse_int64("1700000000123456789", "ns")), 1700000000123456789);
    EXPECT_EQ(value(parse_int64("-5", "ns")), -5);
    EXPECT_EQ(value(parse_int64("+5", "ns")), 5);
    EXPECT_EQ(value(parse_uint64("18446744073709551615", "")), 18446744073709551615u);
}

TEST(ParseIntegers, SayWhatIsWrong) {
    EXPECT_EQ(problem(parse_int64("1.0", "ns")), "expected an integer (ns), got '1.0'");
    EXPECT_EQ(problem(parse_int64("", "ns")), "expected an integer (ns), the field is empty");
    EXPECT_EQ(problem(parse_int64("9223372036854775808", "ns")),
              "expected an integer (ns), got '9223372036854775808', which is out of range");
    EXPECT_EQ(problem(parse_uint64("-1", "")), "expected a non-negative integer, got '-1'");
}

}  // namespace
}  // namespace estbench
