// ddslam_ros1_export IN OUT.bag [none|bz2|lz4]: the messages of a rosbag2 recording (or any bag
// OpenBag reads) whose types have a ROS 1 definition (LaserScan, Odometry, TFMessage, Imu,
// PointCloud2) written to a ROS 1 bag with the project's writer, each converted from CDR; other
// topics are named and left out. The ROS 1 bag tests hand its output to python3-rosbag.
#include <iostream>
#include <map>

#include "rosbag/bag_reader.hpp"
#include "rosbag/ros1_bag_writer.hpp"
#include "rosbag/ros1_message.hpp"

namespace {

// The ROS 1 type of a ROS 2 one: pkg/msg/Type -> pkg/Type.
std::string Ros1TypeName(const std::string& ros2_type) {
  const size_t at = ros2_type.find("/msg/");
  return at == std::string::npos ? ros2_type : ros2_type.substr(0, at) + "/" + ros2_type.substr(at + 5);
}

struct Exported {
  uint32_t connection;
  ddslam::rosbag::Ros1Definition definition;
  uint32_t seq = 0;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace ddslam::rosbag;
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: ddslam_ros1_export IN OUT.bag [none|bz2|lz4]\n";
    return 2;
  }
  try {
    auto in = OpenBag(argv[1]);
    Ros1BagWriter out(argv[2], argc == 4 ? argv[3] : "none");
    std::map<const BagTopic*, std::optional<Exported>> topics;
    size_t written = 0;
    while (auto m = in->Next()) {
      auto [it, added] = topics.try_emplace(m->topic);
      if (added) {
        const std::string type = Ros1TypeName(m->topic->type);
        const std::string text = Ros1DefinitionText(type);
        if (text.empty()) {
          std::cerr << "left out: " << m->topic->name << " (" << m->topic->type << ")\n";
          continue;
        }
        Ros1Definition d = Ros1Definition::Parse(type, text);
        const uint32_t id = out.AddConnection({m->topic->name, type, d.Md5(), text, m->topic->qos.transient_local});
        it->second = Exported{id, std::move(d)};
      }
      if (!it->second) continue;
      out.Write(it->second->connection, m->log_time_ns,
                CdrToRos1(it->second->definition, m->cdr.data(), m->cdr.size(), it->second->seq++));
      ++written;
    }
    out.Close();
    std::cout << "exported " << written << " messages" << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "ddslam_ros1_export: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
