// `rostopic echo -p /joint_states` logs (sensor_msgs/JointState as CSV):
//   %time,field.header.seq,field.header.stamp,field.header.frame_id,field.name0,..,
//   field.position0,..,field.velocity0,..,field.effort0,..
// %time is when rostopic received the message and field.header.stamp when it was measured,
// both integer nanoseconds since the epoch; the stamp is the measurement time used here.
// A jump in field.header.seq is a dropped message: the next sample carries missed_samples =
// jump - 1. Velocity and effort columns may be absent or empty and are not read.
#include "input/csv_fields.hpp"
#include "input/log_readers.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>

namespace estbench {

namespace {

constexpr const char* kTimeColumn = "%time";
constexpr const char* kSeqColumn = "field.header.seq";
constexpr const char* kStampColumn = "field.header.stamp";

// Column positions (0-based) of one array field: field.<name>0, field.<name>1, ...
struct ArrayColumns {
    std::string prefix;
    std::vector<std::size_t> columns;
};

struct Layout {
    std::size_t seq = 0;
    std::size_t stamp = 0;
    ArrayColumns names{"field.name", {}};
    ArrayColumns positions{"field.position", {}};
    ArrayColumns velocities{"field.velocity", {}};
    ArrayColumns efforts{"field.effort", {}};
};

// "field.position12" with prefix "field.position" -> 12.
std::optional<std::size_t> array_index(const std::string& column, const std::string& prefix) {
    if (column.size() <= prefix.size() || column.compare(0, prefix.size(), prefix) != 0)
        return std::nullopt;
    std::size_t index = 0;
    for (std::size_t i = prefix.size(); i < column.size(); ++i) {
        if (column[i] < '0' || column[i] > '9' || index > 100000) return std::nullopt;
        index = index * 10 + static_cast<std::size_t>(column[i] - '0');
    }
    return index;
}

void collect_array(const CsvRows& rows, const std::vector<std::string>& header,
                   ArrayColumns& array) {
    std::map<std::size_t, std::size_t> found;  // array index -> column
    for (std::size_t c = 0; c < header.size(); ++c)
        if (auto index = array_index(header[c], array.prefix)) found[*index] = c;
    for (std::size_t k = 0; k < found.size(); ++k) {
        if (!found.count(k))
            rows.fail(0, "", "missing column '" + array.prefix + std::to_string(k) + "': " +
                                 array.prefix + "0.." + array.prefix +
                                 std::to_string(found.rbegin()->first) + " must all be present");
        array.columns.push_back(found[k]);
    }
}

Layout read_layout(const CsvRows& rows, const std::vector<std::string>& header) {
    std::map<std::string, std::size_t> column_of;
    for (std::size_t c = 0; c < header.size(); ++c)
        if (!column_of.emplace(header[c], c).second)
            rows.fail(c + 1, header[c], "column '" + header[c] + "' appears twice in the header");
    if (header.front() != kTimeColumn)
        rows.fail(1, header.front(), std::string("expected the column '") + kTimeColumn +
                                         "' first, as `rostopic echo -p` writes it");
    Layout layout;
    for (auto [name, slot] : {std::pair{kSeqColumn, &layout.seq}, std::pair{kStampColumn, &layout.stamp}}) {
        auto it = column_of.find(name);
        if (it == column_of.end())
            rows.fail(0, "", std::string("missing column '") + name +
                                 "': expected a `rostopic echo -p /joint_states` header");
        *slot = it->second;
    }
    for (ArrayColumns* array :
         {&layout.names, &layout.positions, &layout.velocities, &layout.efforts})
        collect_array(rows, header, *array);
    const std::size_t joints = layout.positions.columns.size();
    if (joints == 0)
        rows.fail(0, "", "missing column 'field.position0': a joint_states log needs positions");
    for (const ArrayColumns* array : {&layout.names, &layout.velocities, &layout.efforts}) {
        const std::size_t n = array->columns.size();
        if (n != 0 && n != joints)
            rows.fail(0, "", "joint count mismatch: " + std::to_string(n) + " " + array->prefix +
                                 "K columns but " + std::to_string(joints) +
                                 " field.positionK columns");
    }
    return layout;
}

}  // namespace

LoadedLog read_rostopic_log(CsvRows& rows, const std::vector<std::string>& header) {
    const Layout layout = read_layout(rows, header);
    const std::size_t joints = layout.positions.columns.size();
    LoadedLog loaded;
    loaded.format = LogFormat::rostopic;
    PositionLog& log = loaded.log;
    log.position_rad.joint_count = joints;

    std::vector<std::string_view> fields;
    std::vector<double> q(joints);
    std::vector<std::string> first_names;  // as written in the first message
    std::int64_t previous_stamp_ns = 0;
    std::uint64_t previous_seq = 0;
    std::size_t previous_line = 0;
    auto fail = [&](std::size_t column, const std::string& problem) {
        rows.fail(column + 1, header[column], problem);
    };
    while (rows.next(fields)) {
        const bool first = log.time_s.empty();
        if (fields.size() != header.size())
            rows.fail(std::min(fields.size(), header.size()) + 1, "",
                      "expected " + std::to_string(header.size()) + " fields as in the header, got " +
                          std::to_string(fields.size()));
        if (auto receipt = parse_int64(fields[0], "ns"); std::holds_alternative<std::string>(receipt))
            fail(0, std::get<std::string>(receipt));
        const auto seq = parse_uint64(fields[layout.seq], "");
        if (const auto* problem = std::get_if<std::string>(&seq)) fail(layout.seq, *problem);
        const auto stamp = parse_int64(fields[layout.stamp], "ns");
        if (const auto* problem = std::get_if<std::string>(&stamp)) fail(layout.stamp, *problem);
        const std::int64_t stamp_ns = std::get<std::int64_t>(stamp);
        if (!first && stamp_ns <= previous_stamp_ns)
            fail(layout.stamp, "header stamp " + std::to_string(stamp_ns) + " ns is not after " +
                                   std::to_string(previous_stamp_ns) + " ns on line " +
                                   std::to_string(previous_line) +
                                   "; measurement times must strictly increase");
        std::int64_t since_origin_ns = 0;
        if (first) loaded.time_origin_ns = stamp_ns;
        if (__builtin_sub_overflow(stamp_ns, loaded.time_origin_ns, &since_origin_ns))
            fail(layout.stamp, "header stamp " + std::to_string(stamp_ns) +
                                   " ns is too far from the first stamp");

        for (std::size_t k = 0; k < layout.names.columns.size(); ++k) {
            const std::size_t column = layout.names.columns[k];
            if (first) {
                first_names.emplace_back(fields[column]);
            } else if (fields[column] != first_names[k]) {
                fail(column, "joint name '" + std::string(fields[column]) + "' differs from '" +
                                 first_names[k] +
                                 "' in the first message; every message must carry the same "
                                 "joints in the same order");
            }
        }
        for (std::size_t k = 0; k < joints; ++k) {
            const std::size_t column = layout.positions.columns[k];
            const auto value = parse_finite_double(fields[column], "rad");
            if (const auto* problem = std::get_if<std::string>(&value)) fail(column, *problem);
            q[k] = std::get<double>(value);
        }

        // A seq that does not increase by one is a gap only when it jumps forward; a repeat
        // or a reset (publisher restarted) says nothing about losses.
        std::uint32_t missed = 0;
        const std::uint64_t seq_value = std::get<std::uint64_t>(seq);
        if (!first && seq_value > previous_seq && seq_value - previous_seq > 1) {
            const std::uint64_t jump = seq_value - previous_seq - 1;
            missed = jump > std::numeric_limits<std::uint32_t>::max()
                         ? std::numeric_limits<std::uint32_t>::max()
                         : static_cast<std::uint32_t>(jump);
        }
        log.time_s.push_back(static_cast<double>(since_origin_ns) / 1e9);
        log.position_rad.append(q.data());
        log.missed_samples.push_back(missed);
        previous_stamp_ns = stamp_ns;
        previous_seq = seq_value;
        previous_line = rows.line();
    }
    log.joint_names = default_joint_names(joints);
    for (std::size_t k = 0; k < first_names.size(); ++k)
        if (!first_names[k].empty()) log.joint_names[k] = first_names[k];
    return loaded;
}

}  // namespace estbench
