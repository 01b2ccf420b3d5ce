// `estbench apply PLUGIN -i LOG.csv -o ESTIMATES.csv`: runs one estimator over a recorded log
// of joint positions and writes its position, velocity and acceleration estimates. The
// estimator runs in a worker process with a time limit, a memory limit and an optional CPU
// limit, as `run`'s do; the parent writes the output (atomically) only after the worker has
// exited with a valid result. Exit codes: 0 written, 2 bad input (options, log, plugin id or
// parameters), 3 the plugin failed (error, crash, invalid output, memory or CPU limit),
// 4 the plugin hit the time limit, 1 anything else (e.g. the output cannot be written).
#include "cli/commands.hpp"
#include "estimation/run_estimator.hpp"
#include "input/log_timing.hpp"
#include "input/read_position_log.hpp"
#include "plugin_host/parameter_values.hpp"
#include "plugin_host/plugin_catalog.hpp"
#include "report/estimates_csv.hpp"
#include "report/number_text.hpp"
#include "results/run_status.hpp"
#include "runner/child_process.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <optional>
#include <sstream>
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
    LogReadOptions bag;  // --topic, --joints, --receipt-time: ROS 1 bags only
    double timeout_s = 600.0;
    double memory_limit_mib = 8192.0;
    double cpu_time_limit_s = 0.0;  // 0: none
    PluginFolderOption folders;
    // Which of the optional numbers were given.
    CLI::Option* noise_bound_option = nullptr;
    CLI::Option* noise_std_option = nullptr;
    CLI::Option* quantization_option = nullptr;
    CLI::Option* period_option = nullptr;
};

// Exit codes (documented in --help and docs/cli.md).
constexpr int kExitBadInput = 2;
constexpr int kExitPluginFailed = 3;
constexpr int kExitTimeout = 4;

// A mistake in what the user gave: exit code 2.
class BadInput : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

void require(bool condition, const std::string& message) {
    if (!condition) throw BadInput(message);
}

// The plugin the user named, or an error listing the ids that exist (and why a file of that
// name was refused, if one was).
std::shared_ptr<const PluginLibrary> find_plugin(const PluginCatalog& catalog,
                                                 const std::string& id,
                                                 const std::vector<std::filesystem::path>& folders) {
    if (auto plugin = catalog.find(id)) return plugin;
    if (catalog.conflicts().count(id)) throw BadInput(catalog.why_missing(id));
    std::string message = "unknown plugin '" + id + "'; known plugins: " + catalog.id_list();
    for (const auto& refused : catalog.refused())
        if (refused.file.stem() == id)
            message += "; " + refused.file.string() + " was refused: " + refused.reason;
    message += " (searched:";
    for (const auto& folder : folders) message += " " + folder.string();
    throw BadInput(message + ")");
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

// The worker's report: "STATUS <status> <samples>\n", then for ok the estimates as raw
// doubles (time, q, qd, qdd, then the variances present), else the message.
constexpr const char* kStatusWord = "STATUS ";

void append_doubles(std::string& out, const std::vector<double>& values) {
    out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
}

int apply_in_worker(const std::shared_ptr<const PluginLibrary>& plugin, const EstimatorSetup& setup,
                    const PositionLog& log, int fd) {
    RunStatus status = RunStatus::ok;
    std::string body;
    try {
        EstimatorInstance instance(plugin, setup);  // fresh for this log
        const EstimationRun run = run_estimator(instance, log);
        if (run.failure) {
            status = run.failure->kind == RunFailureKind::invalid_output ? RunStatus::invalid_output
                                                                         : RunStatus::error;
            body = run.failure->message;
        } else {
            const KinematicSeries& e = run.estimates;
            append_doubles(body, e.time_s);
            for (const JointMatrix* m : {&e.position_rad, &e.velocity_rad_s, &e.acceleration_rad_s2,
                                         &e.position_variance, &e.velocity_variance,
                                         &e.acceleration_variance})
                append_doubles(body, m->data);
        }
    } catch (const PluginError& e) {
        status = RunStatus::error;
        body = e.what();
    }
    const std::string head = std::string(kStatusWord) + std::string(run_status_name(status)) + " " +
                             std::to_string(log.sample_count()) + "\n";
    return write_all(fd, head + body) ? 0 : 74;
}

// The estimates from an ok report, or nullopt if it is malformed.
std::optional<KinematicSeries> estimates_from(const std::string& body, const PositionLog& log,
                                              bool variances) {
    const std::size_t n = log.joint_count(), samples = log.sample_count();
    const std::size_t blocks = variances ? 6 : 3;
    if (body.size() != (samples + blocks * samples * n) * sizeof(double)) return std::nullopt;
    KinematicSeries e;
    e.joint_names = log.joint_names;
    const char* at = body.data();
    auto take = [&](std::vector<double>& values, std::size_t count) {
        values.resize(count);
        std::memcpy(values.data(), at, count * sizeof(double));
        at += count * sizeof(double);
    };
    take(e.time_s, samples);
    std::size_t b = 0;
    for (JointMatrix* m : {&e.position_rad, &e.velocity_rad_s, &e.acceleration_rad_s2,
                           &e.position_variance, &e.velocity_variance, &e.acceleration_variance}) {
        m->joint_count = n;
        if (b++ < blocks) take(m->data, samples * n);
    }
    return e;
}

std::string mib(std::uint64_t bytes) { return std::to_string((bytes + (1u << 19)) >> 20) + " MiB"; }

int run_apply(const ApplyOptions& o) {
    const SensorDescription sensor = sensor_from(o);
    if (*o.period_option)
        require(std::isfinite(o.period_s) && o.period_s > 0.0,
                "--period must be a finite number of seconds > 0, got " + number_text(o.period_s));
    // Absolute before any plugin code runs: a plugin that calls chdir() cannot move them.
    const std::filesystem::path input = std::filesystem::absolute(o.input);
    const std::filesystem::path output = std::filesystem::absolute(o.output);
    require(!same_file(input, output),
            "the output file " + output.string() + " is the input log; choose another -o");
    std::map<std::string, double> settings;
    try {
        for (const auto& text : o.settings) parse_parameter_setting(text, settings);
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }

    const auto folders = plugin_search_path(o.folders.folders);
    PluginCatalog catalog;
    try {
        catalog = PluginCatalog::discover(folders, catalog_options(o.folders));
    } catch (const PluginChoiceError& e) {
        throw BadInput(e.what());
    }
    const auto plugin = find_plugin(catalog, o.plugin, folders);
    std::vector<double> values;
    try {
        values = resolve_parameters(plugin->info(), settings);
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }

    LoadedLog loaded;
    try {
        loaded = read_position_log(input, *parse_log_format(o.format), o.bag);
    } catch (const std::exception& e) {
        throw BadInput(e.what());
    }
    require(loaded.format == LogFormat::rosbag ||
                (o.bag.topic.empty() && o.bag.joints.empty() && !o.bag.receipt_time),
            "--topic, --joints and --receipt-time apply to ROS 1 bags; " + input.string() +
                " is a " + std::string(log_format_name(loaded.format)) + " log");
    const PositionLog& log = loaded.log;
    double period_s = o.period_s;
    if (!*o.period_option) {
        const auto median = median_time_step_s(log);
        require(median.has_value(), input.string() +
                                        ": a log of one sample has no time step; pass --period S");
        period_s = *median;
    }
    spdlog::info("{}: {} samples x {} joints ({} format){}, nominal period {} s{}", input.string(),
                 log.sample_count(), log.joint_count(), log_format_name(loaded.format),
                 loaded.format == LogFormat::rostopic || loaded.format == LogFormat::rosbag
                     ? (loaded.topic.empty() ? std::string() : " from " + loaded.topic) +
                           ", times relative to the first " +
                           (o.bag.receipt_time ? "record time " : "header stamp ") +
                           std::to_string(loaded.time_origin_ns) + " ns"
                     : std::string(),
                 number_text(period_s), *o.period_option ? "" : " (median step)");

    const EstimatorSetup setup{log.joint_count(), period_s, sensor, values};
    ChildLimits limits;
    limits.memory_bytes = static_cast<std::uint64_t>(o.memory_limit_mib * 1024.0 * 1024.0);
    if (o.cpu_time_limit_s > 0.0) limits.cpu_time_s = o.cpu_time_limit_s;
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(o.timeout_s));
    ChildOutcome outcome;
    {
        ChildProcess worker = ChildProcess::start(
            [&](int fd) { return apply_in_worker(plugin, setup, log, fd); }, {}, limits);
        outcome = worker.wait(deadline);
    }
    const std::string who = "plugin '" + plugin->info().id + "' (" + plugin->info().file.string() + ")";
    const std::string nothing = "; nothing written to " + output.string();
    if (outcome.kind == ChildOutcome::Kind::timed_out) {
        spdlog::error("{}: timeout: no result within --timeout {} s; the worker process was killed{}",
                      who, number_text(o.timeout_s), nothing);
        return kExitTimeout;
    }
    RunStatus status = RunStatus::crashed;
    std::string message, body;
    const std::string& out = outcome.output;
    const auto newline = out.find('\n');
    if (outcome.succeeded() && out.rfind(kStatusWord, 0) == 0 && newline != std::string::npos) {
        std::istringstream head(out.substr(7, newline - 7));
        std::string name;
        std::size_t samples = 0;
        if (head >> name >> samples && parse_run_status(name) && samples == log.sample_count()) {
            status = *parse_run_status(name);
            body = out.substr(newline + 1);
            if (status != RunStatus::ok) message = body;
        }
    }
    if (status == RunStatus::crashed)
        message = "the worker process " + outcome.describe() + " before it sent a result";
    if (status != RunStatus::ok && outcome.exceeded_cpu_time(limits)) {
        status = RunStatus::cpu_time_exceeded;
        message = "used " + number_text(outcome.cpu_time_s) + " s of CPU time, more than --cpu-limit " +
                  number_text(*limits.cpu_time_s) + " s; the worker process " + outcome.describe();
    } else if (status != RunStatus::ok && outcome.reached_memory_limit(limits)) {
        status = RunStatus::out_of_memory;
        message = "reached --memory-limit " + mib(*limits.memory_bytes) + " (peak resident " +
                  mib(outcome.max_resident_bytes) + "); then " + message;
    }
    std::optional<KinematicSeries> estimates;
    if (status == RunStatus::ok) {
        estimates = estimates_from(body, log, plugin->info().reports_variance);
        if (!estimates) {
            status = RunStatus::crashed;
            message = "the worker process sent a malformed result";
        }
    }
    if (status != RunStatus::ok) {
        spdlog::error("{}: {}: {}{}", who, run_status_name(status), message, nothing);
        return kExitPluginFailed;
    }
    write_estimates_csv(output, *estimates);
    spdlog::info("{} {} ({}) -> {}", plugin->info().id, plugin->info().version,
                 format_parameters(plugin->info(), values).empty()
                     ? std::string("no parameters")
                     : format_parameters(plugin->info(), values),
                 output.string());
    return 0;
}

int run_apply_reporting(const ApplyOptions& o) {
    try {
        return run_apply(o);
    } catch (const BadInput& e) {
        spdlog::error("{}", e.what());
        return kExitBadInput;
    }
}

}  // namespace

void register_apply_command(CLI::App& app, CommandAction& action) {
    auto o = std::make_shared<ApplyOptions>();
    CLI::App* command = app.add_subcommand(
        "apply", "Run one estimator over a log of joint positions and write its estimates");
    command->add_option("plugin", o->plugin, "Estimator plugin id (see `estbench plugins`)")
        ->required();
    command->add_option("-i,--input", o->input,
                        "Log: plain CSV t,q1..qN (s, rad), `rostopic echo -p /joint_states` CSV, "
                        "or a ROS 1 bag")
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
        ->check(CLI::IsMember({"auto", "plain", "rostopic", "rosbag"}));
    command->add_option("--topic", o->bag.topic,
                        "ROS bag: the sensor_msgs/JointState topic (default: the bag's one)");
    command->add_option("--joints", o->bag.joints,
                        "ROS bag: joints by name, comma-separated (default: all, in the first "
                        "message's order)")
        ->delimiter(',');
    command->add_flag("--receipt-time", o->bag.receipt_time,
                      "ROS bag: sample times from when the bag recorded each message, not from "
                      "the header stamps");
    command->add_option("--timeout", o->timeout_s,
                        "Wall-clock limit of the estimator's worker process, s (default 600)")
        ->check(CLI::PositiveNumber);
    command->add_option("--memory-limit", o->memory_limit_mib,
                        "Address-space limit of the worker process, MiB (default 8192)")
        ->check(CLI::PositiveNumber);
    command->add_option("--cpu-limit", o->cpu_time_limit_s,
                        "CPU-time limit of the worker process, s (default: none)")
        ->check(CLI::PositiveNumber);
    command->footer(
        "Exit codes: 0 estimates written; 2 bad input (an option, the log, the plugin id or a "
        "parameter); 3 the plugin failed (error, crash, invalid output, memory or CPU limit); "
        "4 the plugin hit --timeout; 1 anything else (e.g. the output cannot be written).");
    add_plugin_folder_option(*command, o->folders);
    command->callback([&action, o] { action = [o] { return run_apply_reporting(*o); }; });
}

}  // namespace estbench::cli
