// rattle_bringup's bag writer against rosbag's reader: what BagWriter writes, rosbag::Bag reads back, message
// for message, over several chunks and connections. No master.
#include "rattle_bringup/bag_writer.h"

#include <diagnostic_msgs/KeyValue.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

namespace {

template <class M>
std::map<std::string, std::string> Connection(const std::string& callerid) {
  return {{"type", ros::message_traits::datatype<M>()},
          {"md5sum", ros::message_traits::md5sum<M>()},
          {"message_definition", ros::message_traits::definition<M>()},
          {"callerid", callerid},
          {"latching", "0"},
          {"topic", "/ignored"}};
}

template <class M>
void Put(rattle_bringup::BagWriter* bag, const std::string& topic, const ros::Time& t, const M& msg,
         const std::map<std::string, std::string>& connection) {
  const std::uint32_t n = ros::serialization::serializationLength(msg);
  ros::serialization::OStream out(bag->Reserve(n), n);
  ros::serialization::serialize(out, msg);
  bag->Write(topic, t, connection);
}

std::string TempPath(const char* name) { return "/tmp/rattle_bag_writer_test_" + std::to_string(getpid()) + name; }

}  // namespace

TEST(BagWriter, RosbagReadsEveryMessageBackAcrossChunks) {
  const std::string path = TempPath("_chunks.bag");
  constexpr int kWrenches = 30000;  // ~3 MB of wrenches: several 768 KiB chunks
  {
    rattle_bringup::BagWriter bag;
    bag.Open(path);
    const auto wrench_connection = Connection<geometry_msgs::WrenchStamped>("/sim_manager");
    for (int i = 0; i < kWrenches; ++i) {
      geometry_msgs::WrenchStamped w;
      w.header.seq = i;
      w.header.stamp = ros::Time(1.0 + 0.016 * i);
      w.wrench.force.x = 0.5 * i;
      w.wrench.torque.z = -1e-3 * i;
      Put(&bag, "/sim/applied_wrench", ros::Time(1.0 + 0.016 * i), w, wrench_connection);
      if (i % 1000 == 0) {
        diagnostic_msgs::KeyValue s;
        s.key = "status";
        s.value = std::to_string(i);
        // Two publishers of one topic: two connections, as rosbag records them.
        Put(&bag, "/rattle/status", ros::Time(1.0 + 0.016 * i), s,
            Connection<diagnostic_msgs::KeyValue>(i % 2000 == 0 ? "/planner" : "/control"));
      }
    }
    bag.Close();
    bag.Close();  // idempotent
  }

  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View wrenches(bag, rosbag::TopicQuery("/sim/applied_wrench"));
  ASSERT_EQ(wrenches.size(), static_cast<std::uint32_t>(kWrenches));
  int i = 0;
  for (const rosbag::MessageInstance& m : wrenches) {
    EXPECT_EQ(m.getDataType(), "geometry_msgs/WrenchStamped");
    EXPECT_EQ(m.getTime(), ros::Time(1.0 + 0.016 * i));
    const auto w = m.instantiate<geometry_msgs::WrenchStamped>();
    ASSERT_TRUE(w != nullptr);
    EXPECT_EQ(w->header.seq, static_cast<std::uint32_t>(i));
    EXPECT_DOUBLE_EQ(w->wrench.force.x, 0.5 * i);
    EXPECT_DOUBLE_EQ(w->wrench.torque.z, -1e-3 * i);
    ++i;
  }
  EXPECT_EQ(i, kWrenches);
  rosbag::View statuses(bag, rosbag::TopicQuery("/rattle/status"));
  EXPECT_EQ(statuses.size(), 30u);
  EXPECT_EQ(statuses.getConnections().size(), 2u);  // /planner and /control
  int k = 0;
  for (const rosbag::MessageInstance& m : statuses) {
    EXPECT_EQ(m.instantiate<diagnostic_msgs::KeyValue>()->value, std::to_string(1000 * k));
    EXPECT_EQ(m.getCallerId(), k % 2 == 0 ? "/planner" : "/control");
    EXPECT_EQ(m.getTopic(), "/rattle/status");  // the bag's topic, not the connection header's
    ++k;
  }
  rosbag::View all(bag);
  EXPECT_EQ(all.size(), static_cast<std::uint32_t>(kWrenches + 30));
  bag.close();
  std::remove(path.c_str());
}

TEST(BagWriter, TimeZeroIsRefused) {
  const std::string path = TempPath("_zero.bag");
  rattle_bringup::BagWriter bag;
  bag.Open(path);
  geometry_msgs::WrenchStamped w;
  EXPECT_THROW(Put(&bag, "/w", ros::Time(0), w, Connection<geometry_msgs::WrenchStamped>("/a")), std::runtime_error);
  Put(&bag, "/w", ros::TIME_MIN, w, Connection<geometry_msgs::WrenchStamped>("/a"));
  bag.Close();
  rosbag::Bag read(path, rosbag::bagmode::Read);
  EXPECT_EQ(rosbag::View(read).size(), 1u);
  read.close();
  std::remove(path.c_str());
}

TEST(BagWriter, EmptyBagIsReadable) {
  const std::string path = TempPath("_empty.bag");
  {
    rattle_bringup::BagWriter bag;
    bag.Open(path);
  }  // closed by the destructor
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  EXPECT_EQ(rosbag::View(bag).size(), 0u);
  bag.close();
  std::remove(path.c_str());
}

TEST(BagWriter, UnwritablePathIsNamed) {
  rattle_bringup::BagWriter bag;
  try {
    bag.Open("/nonexistent_rattle_dir/run.bag.active");
    FAIL() << "opened a bag in a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_rattle_dir/run.bag.active"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(bag.is_open());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
