// End-fit first-order adaptive windowing (Janabi-Sharifi, Hayward and Chen 2000).
//
// Velocity: the slope of the longest window i <= window_max whose line through y_k and y_{k-i}
// passes within the band d of every sample in between (see foaw_common/endfit_window.hpp for
// the pinned conventions). Acceleration: the same end-fit applied to the velocity estimates
// (foaw_common/foaw_estimator.hpp). By default the window test runs in O(window) per sample,
// with outputs identical to the plain O(window^2) algorithm, which algorithm=1 selects.
#include "foaw_common/endfit_window.hpp"
#include "foaw_common/foaw_estimator.hpp"

#include <estbench/estimator.hpp>

namespace {

using namespace estbench;

struct EndFitMethod {
    bool plain = false;  // the O(n^2) reference instead of the incremental algorithm

    foaw::WindowChoice choose(const foaw::SeriesWindow& window, double band) const {
        return plain ? foaw::endfit_plain(window, band) : foaw::endfit_incremental(window, band);
    }
};

constexpr const char* kId = "foaw_endfit";

class FoawEndFit final : public foaw::FoawEstimator<EndFitMethod> {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "End-fit first-order adaptive windowing (Janabi-Sharifi 2000); acceleration by "
            "end-fit FOAW on the velocities";
        info.is_causal = true;
        info.reports_variance = false;
        info.warmup_samples = foaw::kWarmupSamples;
        info.parameters = foaw::common_parameters();
        info.parameters.push_back(
            {"algorithm", "", 0.0, 0.0, 1.0,
             "0 = incremental O(window) slope-interval intersection; 1 = plain O(window^2) "
             "reference (identical outputs)"});
        return info;
    }

    explicit FoawEndFit(const Setup& setup)
        : FoawEstimator(setup, kId, EndFitMethod{foaw::whole_parameter(setup, kId, "algorithm") == 1}) {}
};

}  // namespace

ESTBENCH_PLUGIN(FoawEndFit)
