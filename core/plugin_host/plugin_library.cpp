#include "plugin_host/plugin_library.hpp"

#include <boost/dll/shared_library.hpp>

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
    return {};
}

PluginInfo copy_info(const estbench_descriptor& d, const std::filesystem::path& file) {
    PluginInfo info;
    info.id = d.id;
    info.version = d.version;
    info.description = text_or_empty(d.description);
    info.is_causal = d.is_causal != 0;
    info.reports_variance = d.reports_variance != 0;
    info.warmup_samples = d.warmup_samples;
    for (std::uint32_t i = 0; i < d.parameter_count; ++i) {
        const estbench_parameter_info& p = d.parameters[i];
        info.parameters.push_back({p.name, text_or_empty(p.unit), p.default_value, p.min_value,
                                   p.max_value, text_or_empty(p.documentation)});
    }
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
