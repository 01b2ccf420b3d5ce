#include "plugin_host/plugin_scanner.hpp"

#include "plugin_host/scan_cache.hpp"
#include "runner/child_process.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <sstream>
#include <vector>

#include <unistd.h>

namespace estbench {

namespace {

// Fields are tab-separated; tabs, newlines and backslashes inside them are escaped.
std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\\') out += "\\\\";
        else if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else out += c;
    }
    return out;
}

std::string unescaped(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\\' || i + 1 == text.size()) {
            out += text[i];
            continue;
        }
        const char next = text[++i];
        out += next == 'n' ? '\n' : next == 't' ? '\t' : next;
    }
    return out;
}

std::vector<std::string> fields_of(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t begin = 0;
    while (true) {
        const auto tab = line.find('\t', begin);
        fields.push_back(unescaped(line.substr(begin, tab - begin)));
        if (tab == std::string::npos) break;
        begin = tab + 1;
    }
    return fields;
}

std::string number(double value) {  // shortest text that reads back as the same double
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

bool read_number(const std::string& text, double& value) {
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

bool read_unsigned(const std::string& text, std::uint32_t& value) {
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

constexpr const char* kDescribed = "described";
constexpr const char* kUnloaded = "unloaded";
constexpr const char* kRefused = "refused\t";

// The scanner child: load, validate, describe, unload. Its stdout goes to stderr so that a
// library printing at load cannot corrupt a command's own output.
int scanner_body(const std::filesystem::path& file, int fd) {
    ::dup2(STDERR_FILENO, STDOUT_FILENO);
    {
        auto opened = PluginLibrary::open(file);
        if (auto* refused = std::get_if<RefusedPlugin>(&opened)) {
            write_all(fd, std::string(kRefused) + escaped(refused->reason) + "\n");
            return 0;
        }
        const auto library = std::get<std::shared_ptr<const PluginLibrary>>(std::move(opened));
        if (!write_all(fd, plugin_info_text(library->info()) + kDescribed + "\n")) return 74;
    }  // the library is unloaded here: its static destructors run
    return write_all(fd, std::string(kUnloaded) + "\n") ? 0 : 74;
}

bool has_line(const std::string& output, const std::string& line) {
    return output.rfind(line + "\n", 0) == 0 || output.find("\n" + line + "\n") != std::string::npos;
}

ScanResult scan_in_child(const std::filesystem::path& file, double timeout_s, bool& timed_out) {
    ScanResult result;
    timed_out = false;
    ChildOutcome outcome;
    try {
        ChildProcess child = ChildProcess::start([&file](int fd) { return scanner_body(file, fd); });
        const auto deadline = std::chrono::steady_clock::now() +
                              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(timeout_s));
        outcome = child.wait(deadline);
    } catch (const std::exception& e) {
        result.reason = std::string("could not start the plugin scanner process: ") + e.what();
        return result;
    }
    const std::string& out = outcome.output;
    const bool described = has_line(out, kDescribed);
    const std::string stage = described ? "unloading it (static destructors)" : "loading it (load-time code such as constructors)";
    if (outcome.kind == ChildOutcome::Kind::timed_out) {
        timed_out = true;
        result.reason = "hangs at " + std::string(described ? "unload" : "load") +
                        ": the scanner process did not finish " + stage + " within the scan limit of " +
                        number(timeout_s) + " s and was killed";
        return result;
    }
    if (const auto refused = out.find(kRefused); refused != std::string::npos && outcome.succeeded()) {
        const auto end = out.find('\n', refused);
        result.reason = unescaped(out.substr(refused + std::string(kRefused).size(),
                                             end - refused - std::string(kRefused).size()));
        return result;
    }
    if (!outcome.succeeded() || !has_line(out, kUnloaded)) {
        result.reason = std::string(described ? "fails at unload" : "fails at load") +
                        ": the scanner process " + outcome.describe() + " while " + stage;
        if (const auto failed = out.find("child failed: "); failed != std::string::npos)
            result.reason += " (" + out.substr(failed + 14, out.find('\n', failed) - failed - 14) + ")";
        return result;
    }
    auto info = parse_plugin_info_text(out.substr(0, out.find(std::string(kDescribed) + "\n")));
    if (!info) {
        result.reason = "the scanner process sent a description the host cannot read";
        return result;
    }
    info->file = file;
    result.passed = true;
    result.info = std::move(*info);
    return result;
}

}  // namespace

std::string plugin_info_text(const PluginInfo& info) {
    std::ostringstream out;
    out << "id\t" << escaped(info.id) << "\n"
        << "version\t" << escaped(info.version) << "\n"
        << "description\t" << escaped(info.description) << "\n"
        << "is_causal\t" << (info.is_causal ? 1 : 0) << "\n"
        << "reports_variance\t" << (info.reports_variance ? 1 : 0) << "\n"
        << "warmup_samples\t" << info.warmup_samples << "\n"
        << "abi\t" << info.abi_version_major << "\t" << info.abi_version_minor << "\n";
    for (const ParameterInfo& p : info.parameters)
        out << "parameter\t" << escaped(p.name) << "\t" << escaped(p.unit) << "\t"
            << number(p.default_value) << "\t" << number(p.min_value) << "\t"
            << number(p.max_value) << "\t" << escaped(p.documentation) << "\n";
    return out.str();
}

std::optional<PluginInfo> parse_plugin_info_text(const std::string& text) {
    PluginInfo info;
    std::istringstream in(text);
    bool has_id = false;
    for (std::string line; std::getline(in, line);) {
        const std::vector<std::string> f = fields_of(line);
        const std::string& key = f[0];
        if (key == "id" && f.size() == 2) {
            info.id = f[1];
            has_id = true;
        } else if (key == "version" && f.size() == 2) {
            info.version = f[1];
        } else if (key == "description" && f.size() == 2) {
            info.description = f[1];
        } else if (key == "is_causal" && f.size() == 2) {
            info.is_causal = f[1] == "1";
        } else if (key == "reports_variance" && f.size() == 2) {
            info.reports_variance = f[1] == "1";
        } else if (key == "warmup_samples" && f.size() == 2) {
            if (!read_unsigned(f[1], info.warmup_samples)) return std::nullopt;
        } else if (key == "abi" && f.size() == 3) {
            if (!read_unsigned(f[1], info.abi_version_major) ||
                !read_unsigned(f[2], info.abi_version_minor))
                return std::nullopt;
        } else if (key == "parameter" && f.size() == 7) {
            ParameterInfo p;
            p.name = f[1];
            p.unit = f[2];
            if (!read_number(f[3], p.default_value) || !read_number(f[4], p.min_value) ||
                !read_number(f[5], p.max_value))
                return std::nullopt;
            p.documentation = f[6];
            info.parameters.push_back(std::move(p));
        } else {
            return std::nullopt;
        }
    }
    if (!has_id) return std::nullopt;
    return info;
}

ScanResult scan_plugin(const std::filesystem::path& file, const ScanOptions& options) {
    const auto key = library_file_key(file);
    if (!key) {
        ScanResult result;
        result.reason = "cannot be read";
        return result;
    }
    const std::filesystem::path cache_dir = options.cache_dir ? *options.cache_dir : default_scan_cache_dir();
    if (!cache_dir.empty())
        if (auto cached = load_cached_scan(cache_dir, *key, options.timeout_s)) {
            cached->info.file = file;
            return *cached;
        }
    bool timed_out = false;
    ScanResult result = scan_in_child(file, options.timeout_s, timed_out);
    result.sha256 = key->sha256;
    if (result.passed) result.info.sha256 = key->sha256;
    if (!cache_dir.empty()) store_cached_scan(cache_dir, *key, result, timed_out, options.timeout_s);
    return result;
}

}  // namespace estbench
