// The stamp model: the time a sample is stamped with, apart from the instant it was taken.
// A ROS driver stamps a joint state when it reads the encoder (with its clock's error), or a
// node stamps it when the message arrives (after a transport delay, behind messages that
// were held up and then arrive in a bunch). The estimator is given the stamps; the scoring
// compares its estimates with the truth at the true instants (sample_instants.hpp).
#pragma once

#include "sensor/burst_process.hpp"
#include "sensor/portable_random.hpp"

#include <cstdint>
#include <vector>

namespace estbench {

enum class StampSource {
    sample,   // the stamp is the sampling instant (plus error_bound_s)
    receipt,  // the stamp is the arrival time: instant + delay (plus error_bound_s)
};

struct StampModel {
    StampSource at = StampSource::sample;
    double error_bound_s = 0.0;   // every stamp + uniform(-e, e): clock and stamping error
    double delay_s = 0.0;         // receipt only: constant transport delay
    double delay_spread_s = 0.0;  // receipt only: extra transport delay, uniform on [0, r]
    // receipt only: at a message outside a bunch, a hold-up starts with this probability; it
    // holds a geometric number of messages (mean bunch_mean_messages >= 1), which all arrive
    // with the first message after it.
    double bunch_probability = 0.0;
    double bunch_mean_messages = 1.0;
    // Stamps are made strictly increasing (the estimator interface requires it): a stamp not
    // after its predecessor by this much is moved to predecessor + this. ROS stamps have ns
    // resolution; 1 us is the spacing of messages read one after another from a socket.
    double min_spacing_s = 1e-6;

    // Whether stamps can differ from the sampling instants.
    bool active() const {
        return at == StampSource::receipt || error_bound_s > 0.0;
    }
};

// The random draws of one sampling instant, taken for every nominal instant (dropped ones
// too) so that switching the stamp model on changes no other effect's numbers.
struct StampDraws {
    double error_unit = 0.0;   // uniform(-1, 1)
    double spread_unit = 0.0;  // uniform[0, 1)
    bool held = false;         // the message is held in a bunch
};

// Draws StampDraws instant by instant from the seed's stamp streams.
class StampDrawer {
public:
    StampDrawer(const StampModel& model, std::uint64_t seed);
    StampDraws next();

private:
    StampModel model_;
    PortableRandom error_, spread_;
    BurstProcess bunch_;  // held messages: bursts as the drops' (burst_process.hpp)
};

// The stamps of the kept samples, taken at `instants_s` (strictly increasing) with their draws.
std::vector<double> stamp_times(const StampModel& model, const std::vector<double>& instants_s,
                                const std::vector<StampDraws>& draws);

}  // namespace estbench
