#include "robot/urdf_reader.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

namespace estbench::robot_detail {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, int line, const std::string& what) {
    std::ostringstream message;
    message << path.string();
    if (line > 0) message << ':' << line;
    message << ": " << what;
    throw RobotDescriptionError(message.str());
}

// urdfdom reports its parse errors through console_bridge; collect them for our error message.
class CollectingHandler : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
            if (!messages.empty()) messages += "; ";
            messages += text;
        }
    }
    std::string messages;
};

std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, 0, "cannot open the URDF file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Line of every <link name=...> and <joint name=...> element directly under <robot>.
struct ElementLines {
    std::map<std::string, int> links, joints;
};

const char* link_attribute(const TiXmlElement& joint, const char* child_element) {
    const TiXmlElement* element = joint.FirstChildElement(child_element);
    return element ? element->Attribute("link") : nullptr;
}

// Joints whose parent -> child links form a loop are refused here, before urdfdom sees them:
// urdfdom links every child to its parent with shared_ptrs before it checks the tree, so a loop
// is a ring that never frees, whether it then accepts the model or rejects it (LeakSanitizer,
// fuzz_urdf). Depth-first search from the links in name order, their joints in document order.
void refuse_joint_loops(const std::filesystem::path& path, const TiXmlElement& robot) {
    struct Edge {
        std::string joint, child;
        int line;
    };
    std::map<std::string, std::vector<Edge>> children_of;  // parent link -> its joints
    for (const TiXmlElement* e = robot.FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
        const char* name = e->Attribute("name");
        const char* parent = link_attribute(*e, "parent");
        const char* child = link_attribute(*e, "child");
        if (name && parent && child) children_of[parent].push_back({name, child, e->Row()});
    }
    enum class Mark { unseen, on_path, done };
    std::map<std::string, Mark> mark;
    struct Step {
        std::string link;
        std::size_t next_edge;
    };
    std::vector<Step> stack;  // the current path from a start link; iterative, a chain may be long
    const std::vector<Edge> no_edges;
    const auto edges_of = [&](const std::string& link) -> const std::vector<Edge>& {
        const auto found = children_of.find(link);
        return found == children_of.end() ? no_edges : found->second;
    };
    for (const auto& [first, first_edges] : children_of) {
        if (mark[first] != Mark::unseen) continue;
        mark[first] = Mark::on_path;
        stack.push_back({first, 0});
        while (!stack.empty()) {
            Step& step = stack.back();
            const std::vector<Edge>& edges = edges_of(step.link);
            if (step.next_edge == edges.size()) {
                mark[step.link] = Mark::done;
                stack.pop_back();
                continue;
            }
            const Edge& edge = edges[step.next_edge++];
            Mark& child = mark[edge.child];
            if (child == Mark::on_path) {
                std::string loop;
                auto on_loop = std::find_if(stack.begin(), stack.end(), [&](const Step& s) { return s.link == edge.child; });
                for (; on_loop != stack.end(); ++on_loop) loop += "'" + on_loop->link + "' -> ";
                fail(path, edge.line,
                     "the joints go round a loop: joint '" + edge.joint + "' makes link '" + edge.child +
                         "' a child of its own descendant (links " + loop + "'" + edge.child +
                         "'); a URDF is a tree");
            }
            if (child == Mark::unseen) {
                child = Mark::on_path;
                stack.push_back({edge.child, 0});
            }
        }
    }
}

ElementLines scan_lines(const std::filesystem::path& path, const std::string& xml) {
    TiXmlDocument document;
    document.Parse(xml.c_str());
    if (document.Error())
        fail(path, document.ErrorRow(), std::string("not well-formed XML: ") + document.ErrorDesc());
    const TiXmlElement* robot = document.FirstChildElement("robot");
    if (!robot) fail(path, 0, "no <robot> element");
    refuse_joint_loops(path, *robot);
    ElementLines lines;
    for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const char* name = e->Attribute("name");
        if (!name) continue;
        if (e->ValueStr() == "link") lines.links.emplace(name, e->Row());
        if (e->ValueStr() == "joint") lines.joints.emplace(name, e->Row());
    }
    return lines;
}

// urdfdom names the element it rejects in brackets ("Joint [elbow] is missing ..."): the line
// of the first bracketed name that is a link or joint, or 0.
int line_named_in(const std::string& message, const ElementLines& lines) {
    for (std::size_t open = message.find('['); open != std::string::npos; open = message.find('[', open + 1)) {
        const std::size_t close = message.find(']', open);
        if (close == std::string::npos) break;
        const std::string name = message.substr(open + 1, close - open - 1);
        if (const auto joint = lines.joints.find(name); joint != lines.joints.end()) return joint->second;
        if (const auto link = lines.links.find(name); link != lines.links.end()) return link->second;
    }
    return 0;
}

std::array<double, 3> to_array(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

std::array<double, 3> rpy_of(const urdf::Rotation& rotation) {
    std::array<double, 3> rpy{};
    rotation.getRPY(rpy[0], rpy[1], rpy[2]);
    return rpy;
}

LinkDescription describe_link(const std::filesystem::path& path, int line, const urdf::Link& link) {
    LinkDescription out;
    out.name = link.name;
    if (!link.inertial) return out;
    const urdf::Inertial& inertial = *link.inertial;
    const std::string where = "link '" + link.name + "' <inertial>: ";
    if (!std::isfinite(inertial.mass) || inertial.mass < 0.0)
        fail(path, line, where + "mass must be a finite number >= 0");
    out.mass_kg = inertial.mass;
    out.com_m = to_array(inertial.origin.position);

    // URDF gives the inertia in the inertial frame (rotated by the <origin> rpy); we keep it in
    // the link frame: I_link = R I_inertial R^T.
    Eigen::Matrix3d inertia;
    inertia << inertial.ixx, inertial.ixy, inertial.ixz,  //
        inertial.ixy, inertial.iyy, inertial.iyz,         //
        inertial.ixz, inertial.iyz, inertial.izz;
    if (!inertia.allFinite()) fail(path, line, where + "inertia values must be finite");
    const urdf::Rotation& r = inertial.origin.rotation;
    const Eigen::Matrix3d rotation = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    const Eigen::Matrix3d in_link = rotation * inertia * rotation.transpose();

    // A rigid body's inertia about its COM is positive semi-definite and its principal moments
    // satisfy the triangle inequality; anything else cannot be simulated.
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(in_link).eigenvalues();
    const double scale = std::max(1e-30, moments.cwiseAbs().maxCoeff());
    const double slack = 1e-9 * scale;
    if (moments.minCoeff() < -slack ||
        moments[0] + moments[1] < moments[2] - slack)
        fail(path, line, where + "inertia is not physical (it must be positive semi-definite and its "
                                 "principal moments must satisfy the triangle inequality)");
    out.inertia_kg_m2 = {in_link(0, 0), in_link(1, 1), in_link(2, 2),
                         in_link(0, 1), in_link(0, 2), in_link(1, 2)};
    return out;
}

UrdfJoint describe_joint(const std::filesystem::path& path, int line, const urdf::Joint& joint) {
    UrdfJoint out;
    out.name = joint.name;
    out.line = line;
    out.parent_link = joint.parent_link_name;
    out.child_link = joint.child_link_name;
    out.origin_xyz_m = to_array(joint.parent_to_joint_origin_transform.position);
    out.origin_rpy_rad = rpy_of(joint.parent_to_joint_origin_transform.rotation);
    out.has_mimic = static_cast<bool>(joint.mimic);
    switch (joint.type) {
        case urdf::Joint::FIXED: out.type = UrdfJointType::fixed; out.type_name = "fixed"; break;
        case urdf::Joint::REVOLUTE: out.type = UrdfJointType::revolute; out.type_name = "revolute"; break;
        case urdf::Joint::CONTINUOUS: out.type = UrdfJointType::continuous; out.type_name = "continuous"; break;
        case urdf::Joint::PRISMATIC: out.type_name = "prismatic"; break;
        case urdf::Joint::FLOATING: out.type_name = "floating"; break;
        case urdf::Joint::PLANAR: out.type_name = "planar"; break;
        default: out.type_name = "unknown"; break;
    }
    if (out.type == UrdfJointType::revolute || out.type == UrdfJointType::continuous) {
        const urdf::Vector3& a = joint.axis;
        const double norm = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
        if (!std::isfinite(norm) || norm < 1e-12)
            fail(path, line, "joint '" + joint.name + "' <axis>: expected a non-zero axis");
        out.axis = {a.x / norm, a.y / norm, a.z / norm};
    }
    if (joint.limits) {
        out.velocity_limit_rad_s = joint.limits->velocity;
        out.effort_limit_nm = joint.limits->effort;
        if (!(out.velocity_limit_rad_s >= 0.0) || !(out.effort_limit_nm >= 0.0))
            fail(path, line, "joint '" + joint.name + "' <limit>: velocity and effort must be >= 0");
        if (out.type == UrdfJointType::revolute) {
            out.lower_rad = joint.limits->lower;
            out.upper_rad = joint.limits->upper;
            if (!(*out.lower_rad < *out.upper_rad))
                fail(path, line, "joint '" + joint.name + "' <limit>: expected lower < upper");
        }
    }
    return out;
}

}  // namespace

const UrdfJoint* UrdfTree::parent_joint_of(const std::string& link) const {
    for (const UrdfJoint& joint : joints)
        if (joint.child_link == link) return &joint;
    return nullptr;
}

int UrdfTree::line_of_link(const std::string& link) const {
    for (std::size_t i = 0; i < links.size(); ++i)
        if (links[i].name == link) return link_lines[i];
    return 0;
}

UrdfTree read_urdf_tree(const std::filesystem::path& path) {
    const std::string xml = read_file(path);
    const ElementLines lines = scan_lines(path, xml);

    urdf::ModelInterfaceSharedPtr model;
    {
        // console_bridge's handler is process-wide.
        static std::mutex handler_mutex;
        std::lock_guard<std::mutex> lock(handler_mutex);
        CollectingHandler handler;
        console_bridge::useOutputHandler(&handler);
        model = urdf::parseURDF(xml);
        console_bridge::restorePreviousOutputHandler();
        if (!model)
            fail(path, line_named_in(handler.messages, lines),
                 "not a valid URDF: " +
                     (handler.messages.empty() ? std::string("urdfdom rejected it") : handler.messages));
    }

    // Loops were refused above; should urdfdom still link a ring of shared_ptrs among the links'
    // children, clearing the child lists when this function ends, whichever way, breaks it.
    struct BreakChildRings {
        const urdf::ModelInterfaceSharedPtr& model;
        ~BreakChildRings() {
            for (const auto& [name, link] : model->links_) {
                link->child_links.clear();
                link->child_joints.clear();
            }
        }
    } break_child_rings{model};

    UrdfTree tree;
    tree.path = path;
    tree.robot_name = model->getName();
    tree.root_link = model->getRoot()->name;
    const auto line_of = [](const std::map<std::string, int>& map, const std::string& name) {
        const auto found = map.find(name);
        return found == map.end() ? 0 : found->second;
    };
    // Sorted by name (urdfdom keeps maps) so that the result does not depend on hashing.
    for (const auto& [name, link] : model->links_) {
        const int line = line_of(lines.links, name);
        tree.links.push_back(describe_link(path, line, *link));
        tree.link_lines.push_back(line);
    }
    for (const auto& [name, joint] : model->joints_)
        tree.joints.push_back(describe_joint(path, line_of(lines.joints, name), *joint));
    return tree;
}

}  // namespace estbench::robot_detail
