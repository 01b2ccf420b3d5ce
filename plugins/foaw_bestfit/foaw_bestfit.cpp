// Best-fit first-order adaptive windowing (Janabi-Sharifi, Hayward and Chen 2000).
//
// Velocity: the least-squares slope of the longest window i <= window_max that passes the band
// test; band_test picks which line is tested (foaw_common/bestfit_window.hpp documents both).
// Acceleration: the same best-fit applied to the velocity estimates
// (foaw_common/foaw_estimator.hpp). By default the window test runs in O(window log window)
// per sample, with outputs identical to the plain O(window^2) algorithm, which algorithm=1
// selects.
#include "foaw_common/bestfit_window.hpp"
#include "foaw_common/foaw_estimator.hpp"

#include <estbench/estimator.hpp>

namespace {

using namespace estbench;

struct BestFitMethod {
    foaw::BandTest test = foaw::BandTest::least_squares_line;
    bool plain = false;  // the O(n^2) reference instead of the incremental algorithm
    mutable foaw::BestFitScratch scratch;  // the hulls' memory, reused from call to call

    foaw::WindowChoice choose(const foaw::SeriesWindow& window, double band) const {
        return plain ? foaw::bestfit_plain(window, test, band)
                     : foaw::bestfit_incremental(window, test, band, scratch);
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
        info.parameters.push_back(
            {"algorithm", "", 0.0, 0.0, 1.0,
             "0 = incremental O(window log window) hull queries; 1 = plain O(window^2) "
             "reference (identical outputs)"});
        return info;
    }

    explicit FoawBestFit(const Setup& setup)
        : FoawEstimator(setup, kId,
                        BestFitMethod{static_cast<foaw::BandTest>(
                                          foaw::whole_parameter(setup, kId, "band_test")),
                                      foaw::whole_parameter(setup, kId, "algorithm") == 1,
                                      {}}) {}
};

}  // namespace

ESTBENCH_PLUGIN(FoawBestFit)
