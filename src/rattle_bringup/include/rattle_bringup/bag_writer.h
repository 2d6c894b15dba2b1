#pragma once
// Writes a ROS bag (format 2.0, uncompressed chunks) from serialized messages, a chunk at a time.
//
// rosbag::Bag writes every message with two fseeko(SEEK_END) calls, each of which flushes the FILE and
// costs a write, an lseek and often a read: five system calls a message. A deterministic run records
// ~15 messages per navigation update from inside the manager that runs everything, and those calls were a
// fifth of the manager's time. This writer keeps the open chunk in memory and writes it, with its index
// records, when it reaches the chunk size rosbag uses (768 KiB); the bag's connection and chunk index goes
// at the end, and the file header is rewritten then, as rosbag does. The result is read by rosbag
// (Python and C++) like any bag; the layout is the one of http://wiki.ros.org/Bags/Format/2.0.
#include <ros/time.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rattle_bringup {

class BagWriter {
 public:
  BagWriter() = default;
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;
  ~BagWriter() {
    try {
      Close();
    } catch (const std::exception&) {  // a destructor does not throw: Close() reports to an owner who asks
    }
  }

  // Creates `path` (std::runtime_error naming it when it cannot).
  void Open(const std::string& path);
  bool is_open() const { return file_ != nullptr; }
  // The buffer to serialize the next message into (resized to `size` bytes), then Write() it.
  std::uint8_t* Reserve(std::uint32_t size);
  // Appends the message last serialized into Reserve()'s buffer on `topic` at `time`; `connection` is its
  // connection header (type, md5sum, message_definition, callerid, latching: the topic field is replaced).
  // std::runtime_error when the file cannot be written or `time` is before ros::TIME_MIN.
  void Write(const std::string& topic, const ros::Time& time, const std::map<std::string, std::string>& connection);
  // Writes the open chunk and the index, and closes the file. Idempotent; std::runtime_error on a write error.
  void Close();

 private:
  struct Connection {
    std::uint32_t id;
    std::string topic;
    std::vector<std::uint8_t> header;  // its connection header fields, encoded
  };
  struct IndexEntry {
    ros::Time time;
    std::uint32_t offset;  // of the message's record in the chunk's data
  };
  struct ChunkInfo {
    std::uint64_t position;
    ros::Time start, end;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> counts;  // (connection, messages)
  };

  std::uint32_t ConnectionId(const std::string& topic, const std::map<std::string, std::string>& fields);
  void WriteChunk();
  void Finish();  // Close()'s work
  void WriteFileHeader(std::uint64_t index_position);
  void Put(const std::vector<std::uint8_t>& bytes);
  void Put(const void* data, std::size_t n);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::uint64_t position_ = 0;         // bytes written so far
  std::vector<std::uint8_t> message_;  // Reserve()'s buffer
  std::vector<std::uint8_t> chunk_;    // the open chunk's records
  ros::Time chunk_start_, chunk_end_;
  std::map<std::uint32_t, std::vector<IndexEntry>> chunk_index_;  // per connection, in the open chunk
  std::vector<Connection> connections_;
  std::map<std::string, std::uint32_t> connection_ids_;  // topic + encoded header -> id
  std::vector<ChunkInfo> chunks_;
};

}  // namespace rattle_bringup
