// The delay search's sweeps on a report grid (four estimates per vector step, AVX2 where the CPU
// has it, the x86-64 baseline otherwise) give the very sums of the plain formulation: for each
// estimate in order, the truth interval it falls in at the shift, IntervalData::apply of the
// Hermite weights, and the three running sums of add(). Bit for bit, with both instruction sets.
#include "scoring/scoring_truth.hpp"
#include "scoring/shifted_error.hpp"
#include "scoring/vector_isa.hpp"
#include "sensor/portable_random.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

namespace estbench {
namespace {

void expect_same(double a, double b, const char* what) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b))
        << what << ": " << a << " vs " << b;
}

// The plain formulation: one estimate at a time, truth interval i + m at fraction s.
ShiftedError reference(const ScoringTruth& truth, const std::vector<double>& times,
                       const std::vector<double>& values, const ShiftedSeries& series) {
    const TruthInterpolator& dense = truth.interpolator();
    const double h = dense.report_step_s();
    const double u = -series.tau_s / h;
    const double whole = std::floor(u);
    const auto m = static_cast<std::int64_t>(whole);
    const HermiteWeights w0 = hermite_weights(u - whole, h, series.derivative_order);
    const HermiteWeights w1 = hermite_weights(u - whole, h, series.derivative_order + 1);
    double squared = 0.0, slope = 0.0, curvature = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) {
        const auto report = static_cast<std::int64_t>(std::llround((times[k] - dense.start_s()) / h));
        const IntervalData data = truth.interval(series.joint, static_cast<std::size_t>(report + m));
        const double error = values[k] - data.apply(w0);
        const double rate = data.apply(w1);
        squared += error * error;
        slope += error * rate;
        curvature += rate * rate;
    }
    const double n = static_cast<double>(times.size());
    return {squared / n, 2.0 * slope / n, 2.0 * curvature / n};
}

// Estimates every `every`-th report (1: consecutive reports, vector loads; 10: gathered), at
// shifts of whole and fractional steps, counts that leave 0..3 estimates after the last quad.
TEST(ShiftedError, GridSweepsEqualThePlainSumsBitForBit) {
    const KinematicSeries series = testing::sine_truth(testing::six_sines(), 10000.0, 1.2);
    const ScoringTruth truth(series);
    PortableRandom random(5, 0);
    const bool avx2_before = allow_avx2(true);
    for (std::size_t every : {1u, 3u, 10u}) {
        for (std::size_t count : {1u, 4u, 257u, 1000u, 1003u}) {
            std::vector<double> times, values;
            for (std::size_t k = 0; k < count; ++k) {
                const std::size_t report = 1000 + k * every;
                if (report >= series.time_s.size() - 2) break;
                times.push_back(series.time_s[report]);
                values.push_back(1.0 + 0.3 * random.standard_normal());
            }
            const EstimateInstants instants{times.data(), times.size(), 1, true};
            for (double tau_s : {0.0, 0.0123, 0.00005, -0.00731}) {
                for (int order : {1, 2}) {
                    const ShiftedSeries one{{values.data(), 1}, 4, order, tau_s};
                    const ShiftedError expected = reference(truth, times, values, one);
                    for (bool avx2 : {false, true}) {
                        if (avx2 && !avx2_available()) continue;
                        allow_avx2(avx2);
                        const ShiftedError got = shifted_error(truth, instants, one, true);
                        expect_same(got.mean_squared, expected.mean_squared, "f");
                        expect_same(got.slope, expected.slope, "f'");
                        expect_same(got.curvature, expected.curvature, "f''");
                        const ShiftedError plain = shifted_error(truth, instants, one, false);
                        expect_same(plain.mean_squared, expected.mean_squared, "f alone");
                    }
                }
            }
        }
    }
    allow_avx2(avx2_before);
    std::cout << (avx2_available() ? "compared the AVX2 and the baseline sweeps\n"
                                          : "no AVX2 on this CPU: compared the baseline sweeps\n");
}

}  // namespace
}  // namespace estbench
