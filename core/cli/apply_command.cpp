// `estbench apply PLUGIN -i LOG.csv -o ESTIMATES.csv`: runs one estimator over a recorded log
// of joint positions and writes its position, velocity and acceleration estimates.
#include "cli/commands.hpp"
#include "estimation/run_estimator.hpp"
#include "input/log_timing.hpp"
#include "input/read_position_log.hpp"
#include "plugin_host/parameter_values.hpp"
#include "plugin_host/plugin_catalog.hpp"
#include "report/estimates_csv.hpp"
#include "report/number_text.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

namespace estbench::cli {

namespace {

struct ApplyOptions {
    std::string plugin;
    std::filesystem::path input;
    std::filesystem::path output;
    std::vector<std::string> settings;  // NAME=VALUE
    double noise_bound_rad = 0.0;
    double noise_std_rad = 0.0;
    std::string noise_kind = "unknown";
    double quantization_step_rad = 0.0;
    double period_s = 0.0;
    std::string format = "auto";
    PluginFolderOption folders;
    // Which of the optional numbers were given.
    CLI::Option* noise_bound_option = nullptr;
    CLI::Option* noise_std_option = nullptr;
    CLI::Option* quantization_option = nullptr;
    CLI::Option* period_option = nullptr;
};

void require(bool condition, const std::string& message) {
    if (!condition) throw std::runtime_error(message);
}

// The plugin the user named, or an error listing the ids that exist (and why a file of that
// name was refused, if one was).
std::shared_ptr<const PluginLibrary> find_plugin(const PluginCatalog& catalog,
                                                 const std::string& id,
                                                 const std::vector<std::filesystem::path>& folders) {
    if (auto plugin = catalog.find(id)) return plugin;
    std::string message = "unknown plugin '" + id + "'; known plugins: " + catalog.id_list();
    for (const auto& refused : catalog.refused())
        if (refused.file.stem() == id)
            message += "; " + refused.file.string() + " was refused: " + refused.reason;
    message += " (searched:";
    for (const auto& folder : folders) message += " " + folder.string();
    throw std::runtime_error(message + ")");
}

SensorDescription sensor_from(const ApplyOptions& o) {
    SensorDescription sensor;
    if (*o.noise_bound_option) {
        require(std::isfinite(o.noise_bound_rad) && o.noise_bound_rad >= 0.0,
                "--noise-bound must be a finite number of radians >= 0, got " +
                    number_text(o.noise_bound_rad));
        sensor.noise_bound_rad = o.noise_bound_rad;
    }
    if (*o.noise_std_option) {
        require(std::isfinite(o.noise_std_rad) && o.noise_std_rad >= 0.0,
                "--noise-std must be a finite number of radians >= 0, got " +
                    number_text(o.noise_std_rad));
        sensor.noise_std_rad = o.noise_std_rad;
    }
    // ABI 1.1: the noise's kind, and its standard deviation where the kind fixes it.
    if (o.noise_kind == "none") {
        require(!sensor.noise_std_rad || *sensor.noise_std_rad == 0.0,
                "--noise-kind none means no noise; it contradicts --noise-std " +
                    number_text(o.noise_std_rad));
        sensor.noise_kind = ESTBENCH_NOISE_NONE;
        sensor.noise_std_rad = 0.0;
    } else if (o.noise_kind == "uniform") {
        require(sensor.noise_bound_rad.has_value(),
                "--noise-kind uniform needs --noise-bound D (the noise is uniform on [-D, D])");
        require(!sensor.noise_std_rad.has_value(),
                "--noise-kind uniform takes its standard deviation from --noise-bound "
                "(D / sqrt(3)); leave out --noise-std");
        sensor.noise_kind = ESTBENCH_NOISE_UNIFORM;
        sensor.noise_std_rad = *sensor.noise_bound_rad / std::sqrt(3.0);
    } else if (o.noise_kind == "gaussian") {
        require(sensor.noise_std_rad.has_value(),
                "--noise-kind gaussian needs --noise-std SIGMA (its standard deviation)");
        sensor.noise_kind = ESTBENCH_NOISE_GAUSSIAN;
        if (!sensor.noise_bound_rad) sensor.noise_bound_rad = 3.0 * *sensor.noise_std_rad;
    }
    if (*o.quantization_option) {
        require(std::isfinite(o.quantization_step_rad) && o.quantization_step_rad >= 0.0,
                "--quantization-step must be a finite number of radians >= 0, got " +
                    number_text(o.quantization_step_rad));
        sensor.quantization_step_rad = o.quantization_step_rad;
    }
    return sensor;
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code error;
    return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error);
}

int run_apply(const ApplyOptions& o) {
    const SensorDescription sensor = sensor_from(o);
    if (*o.period_option)
        require(std::isfinite(o.period_s) && o.period_s > 0.0,
                "--period must be a finite number of seconds > 0, got " + number_text(o.period_s));
    require(!same_file(o.input, o.output),
            "the output file " + o.output.string() + " is the input log; choose another -o");
    std::map<std::string, double> settings;
    for (const auto& text : o.settings) parse_parameter_setting(text, settings);

    const auto folders = plugin_search_path(o.folders.folders);
    const PluginCatalog catalog = PluginCatalog::discover(folders);
    const auto plugin = find_plugin(catalog, o.plugin, folders);
    const std::vector<double> values = resolve_parameters(plugin->info(), settings);

    const LoadedLog loaded = read_position_log(o.input, *parse_log_format(o.format));
    const PositionLog& log = loaded.log;
    double period_s = o.period_s;
    if (!*o.period_option) {
        const auto median = median_time_step_s(log);
        require(median.has_value(), o.input.string() +
                                        ": a log of one sample has no time step; pass --period S");
        period_s = *median;
    }
    spdlog::info("{}: {} samples x {} joints ({} format){}, nominal period {} s{}", o.input.string(),
                 log.sample_count(), log.joint_count(), log_format_name(loaded.format),
                 loaded.format == LogFormat::rostopic
                     ? ", times relative to the first header stamp " +
                           std::to_string(loaded.time_origin_ns) + " ns"
                     : std::string(),
                 number_text(period_s), *o.period_option ? "" : " (median step)");

    EstimatorSetup setup{log.joint_count(), period_s, sensor, values};
    EstimatorInstance instance(plugin, setup);  // fresh for this log
    const EstimationRun run = run_estimator(instance, log);
    if (run.failure) {
        spdlog::error("{}; nothing written to {}", run.failure->message, o.output.string());
        return 1;
    }
    write_estimates_csv(o.output, run.estimates);
    spdlog::info("{} {} ({}) -> {}", plugin->info().id, plugin->info().version,
                 format_parameters(plugin->info(), values).empty()
                     ? std::string("no parameters")
                     : format_parameters(plugin->info(), values),
                 o.output.string());
    return 0;
}

}  // namespace

void register_apply_command(CLI::App& app, CommandAction& action) {
    auto o = std::make_shared<ApplyOptions>();
    CLI::App* command = app.add_subcommand(
        "apply", "Run one estimator over a log of joint positions and write its estimates");
    command->add_option("plugin", o->plugin, "Estimator plugin id (see `estbench plugins`)")
        ->required();
    command->add_option("-i,--input", o->input,
                        "Log: plain CSV t,q1..qN (s, rad) or `rostopic echo -p /joint_states` CSV")
        ->required();
    command->add_option("-o,--output", o->output,
                        "Estimates CSV: t,q1..qN,qd1..qdN,qdd1..qddN[,qd1_var..,qdd1_var..]")
        ->required();
    command->add_option("--set", o->settings, "Parameter value NAME=VALUE (repeatable)");
    o->noise_bound_option = command->add_option(
        "--noise-bound", o->noise_bound_rad, "Sensor noise bound d in rad (|noise| <= d)");
    o->noise_std_option = command->add_option(
        "--noise-std", o->noise_std_rad,
        "Standard deviation of the sensor noise in rad (required with --noise-kind gaussian)");
    command
        ->add_option("--noise-kind", o->noise_kind,
                     "Sensor noise: unknown (default), none, uniform (on +-noise-bound; std = "
                     "bound/sqrt(3)) or gaussian (std = --noise-std; bound 3 std unless given)")
        ->check(CLI::IsMember({"unknown", "none", "uniform", "gaussian"}));
    o->quantization_option = command->add_option("--quantization-step", o->quantization_step_rad,
                                                 "Encoder quantization step in rad");
    o->period_option = command->add_option(
        "--period", o->period_s, "Nominal sample period in s (default: the log's median step)");
    command->add_option("--format", o->format, "Log format (default: from the header)")
        ->check(CLI::IsMember({"auto", "plain", "rostopic"}));
    add_plugin_folder_option(*command, o->folders);
    command->callback([&action, o] { action = [o] { return run_apply(*o); }; });
}

}  // namespace estbench::cli
