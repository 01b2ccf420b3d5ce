// Where scoring starts for one run: estimates before this time are not scored. The matrix's
// scoring.warmup_s is an absolute time; an ABI 1.1 plugin's warmup_s counts from the log's
// first sample. Both apply (and the plugin's warmup_samples on top, in ScoringOptions).
#pragma once

#include <algorithm>

namespace estbench {

inline double scoring_start_s(double matrix_warmup_s, double first_sample_time_s,
                              double plugin_warmup_s) {
    if (!(plugin_warmup_s > 0.0)) return matrix_warmup_s;
    return std::max(matrix_warmup_s, first_sample_time_s + plugin_warmup_s);
}

}  // namespace estbench
