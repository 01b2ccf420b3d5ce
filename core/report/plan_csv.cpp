#include "report/plan_csv.hpp"

#include "report/atomic_file.hpp"
#include "report/csv_text.hpp"
#include "report/number_text.hpp"

namespace estbench {

std::string plan_csv_text(const std::vector<PlannedRun>& plan) {
    std::string text;
    for (const char* name : kPlanColumns) text += std::string(text.empty() ? "" : ",") + name;
    text += '\n';
    for (const PlannedRun& run : plan) {
        text += std::to_string(run.index) + ',' + run.run_id + ',' + std::to_string(run.cell) + ',';
        append_csv_text(text, run.estimator);
        text += ',';
        append_csv_text(text, run.plugin_version);
        text += ',';
        append_csv_text(text, run.params);
        text += run.causal ? ",true," : ",false,";
        append_csv_text(text, run.scenario);
        text += ',';
        append_number(text, run.rate_hz);
        text += ',';
        append_csv_text(text, run.sensor);
        text += ',' + std::to_string(run.seed) + ',' + std::to_string(run.joint_count);
        text += run.keep_estimates ? ",true\n" : ",false\n";
    }
    return text;
}

void write_plan_csv(const std::filesystem::path& file, const std::vector<PlannedRun>& plan) {
    write_file_atomically(file, plan_csv_text(plan));
}

}  // namespace estbench
