#include "plugin_host/plugin_library.hpp"

#include <boost/dll/shared_library.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <exception>
#include <regex>
#include <set>

namespace estbench {

struct PluginLibrary::Handle {
    boost::dll::shared_library library;
};

namespace {

std::string text_or_empty(const char* s) { return s == nullptr ? std::string() : std::string(s); }

// True when a descriptor of d.struct_size bytes holds the field at `offset` of `size` bytes.
bool covers(const estbench_descriptor& d, std::size_t offset, std::size_t size) {
    return d.struct_size >= offset + size;
}
#define ESTBENCH_COVERS(d, field) \
    covers(d, offsetof(estbench_descriptor, field), sizeof(estbench_descriptor::field))

// The 1.1 fields, each absent (null) when struct_size does not cover it.
double warmup_s_of(const estbench_descriptor& d) {
    return ESTBENCH_COVERS(d, warmup_s) ? d.warmup_s : 0.0;
}
const estbench_tuning_range* tuning_of(const estbench_descriptor& d) {
    return ESTBENCH_COVERS(d, tuning) ? d.tuning : nullptr;
}
bool has_estimate_log(const estbench_descriptor& d) {
    return ESTBENCH_COVERS(d, estimate_log) && d.estimate_log != nullptr;
}

std::string number(double value) {  // shortest round-trip text
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

const char* scale_name(std::uint32_t scale) {
    switch (scale) {
        case ESTBENCH_TUNING_FIXED: return "fixed";
        case ESTBENCH_TUNING_LINEAR: return "linear";
        case ESTBENCH_TUNING_LOG: return "log";
        case ESTBENCH_TUNING_INTEGER: return "integer";
    }
    return "unknown";
}

// The ABI 1.1 fields' rules, as a reason string, or "" if all is well.
std::string check_descriptor_1_1(const estbench_descriptor& d) {
    const double warmup_s = warmup_s_of(d);
    if (!std::isfinite(warmup_s) || warmup_s < 0.0)
        return "warmup_s is " + number(warmup_s) + ", expected a finite number of seconds >= 0";
    if (const estbench_tuning_range* tuning = tuning_of(d)) {
        for (std::uint32_t i = 0; i < d.parameter_count; ++i) {
            const estbench_parameter_info& p = d.parameters[i];
            const estbench_tuning_range& t = tuning[i];
            const std::string where = "parameter '" + std::string(p.name) + "': ";
            if (t.scale > ESTBENCH_TUNING_INTEGER)
                return where + "unknown tuning scale " + std::to_string(t.scale) +
                       " (expected 0 fixed, 1 linear, 2 log or 3 integer)";
            if (t.scale == ESTBENCH_TUNING_FIXED) continue;
            const std::string range = std::string(scale_name(t.scale)) + " tuning range [" +
                                      number(t.low) + ", " + number(t.high) + "]";
            if (!(std::isfinite(t.low) && std::isfinite(t.high) && t.low <= t.high))
                return where + range + " is not a finite range with low <= high";
            if (t.scale == ESTBENCH_TUNING_LOG && !(t.low > 0.0))
                return where + range + " needs low > 0 (it is searched on log10 of the value)";
            if (t.low < p.min_value || t.high > p.max_value)
                return where + range + " is not inside its allowed range [" +
                       number(p.min_value) + ", " + number(p.max_value) + "]";
            if (t.scale == ESTBENCH_TUNING_INTEGER &&
                (std::floor(t.low) != t.low || std::floor(t.high) != t.high))
                return where + range + " needs integer ends";
        }
    }
    if (has_estimate_log(d) && d.is_causal != 0)
        return "it declares estimate_log (a whole-log estimator, which sees later samples) but "
               "says it is causal; a whole-log estimator must set is_causal = 0";
    return {};
}

// The dynamic loader's own words from Boost.DLL's exception text, "...load() failed (dlerror
// system message: <file>: invalid ELF header): Bad file descriptor", without the file name
// (the caller shows it) and without the misleading errno.
std::string loader_reason(const std::string& what, const std::filesystem::path& file) {
    const std::string marker = "dlerror system message: ";
    const auto begin = what.find(marker);
    const auto end = what.rfind(')');
    if (begin == std::string::npos || end == std::string::npos || end < begin) return what;
    std::string reason = what.substr(begin + marker.size(), end - begin - marker.size());
    const std::string file_prefix = file.string() + ": ";
    if (reason.compare(0, file_prefix.size(), file_prefix) == 0) reason.erase(0, file_prefix.size());
    return reason;
}

// A 1.0 descriptor ends with destroy; every later field is read only when struct_size covers it.
constexpr std::size_t kDescriptorSize_1_0 =
    offsetof(estbench_descriptor, destroy) + sizeof(estbench_descriptor::destroy);

// The descriptor fields that ABI 1.0 requires, as a reason string, or "" if all is well.
std::string check_descriptor(const estbench_descriptor& d) {
    static const std::regex identifier("[a-z0-9_]+");
    if (d.struct_size < kDescriptorSize_1_0)
        return "descriptor is " + std::to_string(d.struct_size) +
               " bytes, smaller than ABI 1.0 requires (" + std::to_string(kDescriptorSize_1_0) +
               ")";
    if (d.id == nullptr || !std::regex_match(d.id, identifier))
        return "descriptor id '" + text_or_empty(d.id) + "' is not of the form [a-z0-9_]+";
    if (d.version == nullptr || *d.version == '\0') return "descriptor has no version";
    if (d.create == nullptr || d.update == nullptr || d.destroy == nullptr)
        return "descriptor lacks a create, update or destroy function";
    if (d.parameter_count > 0 && d.parameters == nullptr)
        return "descriptor declares parameters but gives none";
    std::set<std::string> names;
    for (std::uint32_t i = 0; i < d.parameter_count; ++i) {
        const estbench_parameter_info& p = d.parameters[i];
        if (p.name == nullptr || !std::regex_match(p.name, identifier))
            return "parameter " + std::to_string(i) + " has no valid name";
        if (!names.insert(p.name).second)
            return "two parameters are named '" + std::string(p.name) +
                   "' (names must be unique: a setting could not say which one it sets)";
        if (!(p.min_value <= p.default_value && p.default_value <= p.max_value))
            return "parameter '" + std::string(p.name) + "' has a default outside its range";
    }
    return check_descriptor_1_1(d);
}

PluginInfo copy_info(const estbench_descriptor& d, const std::filesystem::path& file) {
    PluginInfo info;
    info.id = d.id;
    info.version = d.version;
    info.description = text_or_empty(d.description);
    info.is_causal = d.is_causal != 0;
    info.reports_variance = d.reports_variance != 0;
    info.warmup_samples = d.warmup_samples;
    const estbench_tuning_range* tuning = tuning_of(d);
    for (std::uint32_t i = 0; i < d.parameter_count; ++i) {
        const estbench_parameter_info& p = d.parameters[i];
        TuningRange range;
        if (tuning != nullptr)
            range = {static_cast<estbench_tuning_scale>(tuning[i].scale), tuning[i].low,
                     tuning[i].high};
        info.parameters.push_back({p.name, text_or_empty(p.unit), p.default_value, p.min_value,
                                   p.max_value, text_or_empty(p.documentation), range});
    }
    info.warmup_s = warmup_s_of(d);
    info.declares_tuning = tuning != nullptr && d.parameter_count > 0;
    info.is_log_estimator = has_estimate_log(d);
    info.abi_version_major = d.abi_version_major;
    info.abi_version_minor = d.abi_version_minor;
    info.file = file;
    return info;
}

}  // namespace

PluginLibrary::PluginLibrary(std::unique_ptr<Handle> handle, const estbench_descriptor* descriptor,
                             PluginInfo info)
    : handle_(std::move(handle)), descriptor_(descriptor), info_(std::move(info)) {}

PluginLibrary::~PluginLibrary() = default;

std::variant<std::shared_ptr<const PluginLibrary>, RefusedPlugin> PluginLibrary::open(
    const std::filesystem::path& file, const std::string& sha256) {
    auto handle = std::make_unique<Handle>();
    try {
        handle->library.load(boost::dll::fs::path(file.string()),
                             boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    } catch (const std::exception& e) {
        return RefusedPlugin{file, "cannot be loaded as a shared library: " +
                                       loader_reason(e.what(), file)};
    }
    if (!handle->library.has(ESTBENCH_ENTRY_POINT_NAME))
        return RefusedPlugin{file, std::string("not an estbench plugin: no exported symbol '") +
                                       ESTBENCH_ENTRY_POINT_NAME + "'"};
    auto entry = handle->library.get<const estbench_descriptor*()>(ESTBENCH_ENTRY_POINT_NAME);
    const estbench_descriptor* descriptor = entry();
    if (descriptor == nullptr)
        return RefusedPlugin{file, "entry point returned no descriptor (its info() failed)"};
    if (descriptor->abi_version_major != ESTBENCH_ABI_VERSION_MAJOR)
        return RefusedPlugin{file, "built for estbench plugin ABI " +
                                       std::to_string(descriptor->abi_version_major) + "." +
                                       std::to_string(descriptor->abi_version_minor) +
                                       ", but this host speaks ABI " +
                                       std::to_string(ESTBENCH_ABI_VERSION_MAJOR) + "." +
                                       std::to_string(ESTBENCH_ABI_VERSION_MINOR) +
                                       "; rebuild the plugin against this estbench"};
    if (std::string reason = check_descriptor(*descriptor); !reason.empty())
        return RefusedPlugin{file, "invalid descriptor: " + reason};
    PluginInfo info = copy_info(*descriptor, file);
    info.sha256 = sha256;
    return std::shared_ptr<const PluginLibrary>(
        new PluginLibrary(std::move(handle), descriptor, std::move(info)));
}

}  // namespace estbench
