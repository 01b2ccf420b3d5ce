#include "runner/truth_cache.hpp"

#include "hashing/sha256.hpp"
#include "report/atomic_file.hpp"
#include "report/number_text.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>

namespace estbench {

namespace {

constexpr char kMagic[8] = {'E', 'B', 'T', 'R', 'U', 'T', 'H', '1'};
constexpr std::uint32_t kFormatVersion = 1;

template <class T>
void put(std::string& out, const T& value) {
    out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <class T>
bool get(std::ifstream& in, T& value) {
    return static_cast<bool>(in.read(reinterpret_cast<char*>(&value), sizeof value));
}

bool get_doubles(std::ifstream& in, std::vector<double>& values, std::uint64_t count) {
    values.resize(count);
    return count == 0 ||
           static_cast<bool>(in.read(reinterpret_cast<char*>(values.data()),
                                     static_cast<std::streamsize>(count * sizeof(double))));
}

}  // namespace

std::string truth_code_version() { return ESTBENCH_TRUTH_CODE_SHA256; }

std::filesystem::path truth_cache_file(const std::filesystem::path& cache_dir,
                                       const std::string& scenario_content_hash,
                                       double truth_rate_hz) {
    const std::string key = "estbench-truth-cache-v" + std::to_string(kFormatVersion) + "\n" +
                            scenario_content_hash + "\n" + number_text(truth_rate_hz) + "\n" +
                            truth_code_version() + "\n";
    return cache_dir / ("truth-" + sha256_hex(key).substr(0, 16) + ".bin");
}

void save_truth(const std::filesystem::path& file, const KinematicSeries& truth) {
    std::string bytes(kMagic, sizeof kMagic);
    put(bytes, kFormatVersion);
    const std::uint64_t joints = truth.joint_count();
    const std::uint64_t samples = truth.sample_count();
    put(bytes, joints);
    put(bytes, samples);
    for (const std::string& name : truth.joint_names) {
        put(bytes, static_cast<std::uint32_t>(name.size()));
        bytes += name;
    }
    auto put_doubles = [&bytes](const std::vector<double>& values) {
        bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
    };
    put_doubles(truth.time_s);
    put_doubles(truth.position_rad.data);
    put_doubles(truth.velocity_rad_s.data);
    put_doubles(truth.acceleration_rad_s2.data);
    put(bytes, std::uint64_t{0xE57BE7C4});  // end marker: a truncated file is detected
    write_file_atomically(file, bytes);
}

std::optional<KinematicSeries> load_truth(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    char magic[sizeof kMagic];
    std::uint32_t version = 0;
    std::uint64_t joints = 0, samples = 0;
    if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0 ||
        !get(in, version) || version != kFormatVersion || !get(in, joints) || !get(in, samples) ||
        joints == 0 || joints > 1024 || samples > (std::uint64_t{1} << 34) / joints)
        return std::nullopt;
    KinematicSeries truth;
    for (std::uint64_t j = 0; j < joints; ++j) {
        std::uint32_t length = 0;
        if (!get(in, length) || length > 4096) return std::nullopt;
        std::string name(length, '\0');
        if (!in.read(name.data(), length)) return std::nullopt;
        truth.joint_names.push_back(std::move(name));
    }
    for (JointMatrix* m : {&truth.position_rad, &truth.velocity_rad_s, &truth.acceleration_rad_s2,
                           &truth.position_variance, &truth.velocity_variance,
                           &truth.acceleration_variance})
        m->joint_count = joints;
    std::uint64_t end_marker = 0;
    if (!get_doubles(in, truth.time_s, samples) ||
        !get_doubles(in, truth.position_rad.data, samples * joints) ||
        !get_doubles(in, truth.velocity_rad_s.data, samples * joints) ||
        !get_doubles(in, truth.acceleration_rad_s2.data, samples * joints) ||
        !get(in, end_marker) || end_marker != 0xE57BE7C4)
        return std::nullopt;
    return truth;
}

}  // namespace estbench
