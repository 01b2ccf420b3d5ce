// Best-fit first-order adaptive windowing (Janabi-Sharifi, Hayward and Chen 2000).
//
// Velocity: the least-squares slope of the longest window i <= window_max that passes the band
// test; band_test picks which line is tested (foaw_common/bestfit_window.hpp documents both).
// Acceleration: the same best-fit applied to the velocity estimates
// (foaw_common/foaw_estimator.hpp). O(window^2) per sample at the cap.
#include "foaw_common/bestfit_window.hpp"
#include "foaw_common/foaw_estimator.hpp"

#include <estbench/estimator.hpp>

namespace {

using namespace estbench;

struct BestFitMethod {
    foaw::BandTest test = foaw::BandTest::least_squares_line;

    foaw::WindowChoice choose(const foaw::SeriesWindow& window, double band) const {
        return foaw::bestfit_choose(window, test, band);
    }
};

constexpr const char* kId = "foaw_bestfit";

class FoawBestFit final : public foaw::FoawEstimator<BestFitMethod> {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "Best-fit first-order adaptive windowing (Janabi-Sharifi 2000); acceleration by "
            "best-fit FOAW on the velocities";
        info.is_causal = true;
        info.reports_variance = false;
        info.warmup_samples = foaw::kWarmupSamples;
        info.parameters = foaw::common_parameters();
        info.parameters.push_back(
            {"band_test", "", 0.0, 0.0, 1.0,
             "0 = least-squares line, every sample of the window (Kikuuwe, iCub); 1 = line "
             "through y_k with the least-squares slope, j = 1..i-1 (Sinclair)"});
        return info;
    }

    explicit FoawBestFit(const Setup& setup)
        : FoawEstimator(setup, kId,
                        BestFitMethod{static_cast<foaw::BandTest>(
                            foaw::whole_parameter(setup, kId, "band_test"))}) {}
};

}  // namespace

ESTBENCH_PLUGIN(FoawBestFit)
