#include "rattle_bringup/bag_writer.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rattle_bringup {

namespace {

constexpr char kVersion[] = "#ROSBAG V2.0\n";
constexpr std::size_t kFileHeaderLength = 4096;  // rosbag pads the file header record's header to this
constexpr std::size_t kChunkThreshold = 768 * 1024;
constexpr std::uint8_t kOpMessage = 0x02, kOpFileHeader = 0x03, kOpIndex = 0x04, kOpChunk = 0x05, kOpChunkInfo = 0x06,
                       kOpConnection = 0x07;

// A record header: fields "name=value", each after its 4-byte length.
class Header {
 public:
  Header& Field(const std::string& name, const void* value, std::size_t n) {
    const std::uint32_t len = static_cast<std::uint32_t>(name.size() + 1 + n);
    Append(&len, 4);
    Append(name.data(), name.size());
    bytes_.push_back('=');
    Append(value, n);
    return *this;
  }
  Header& Field(const std::string& name, const std::string& value) { return Field(name, value.data(), value.size()); }
  Header& U8(const std::string& name, std::uint8_t v) { return Field(name, &v, 1); }
  Header& U32(const std::string& name, std::uint32_t v) { return Field(name, &v, 4); }
  Header& U64(const std::string& name, std::uint64_t v) { return Field(name, &v, 8); }
  Header& Time(const std::string& name, const ros::Time& t) {
    const std::uint32_t v[2] = {t.sec, t.nsec};
    return Field(name, v, 8);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void Append(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    bytes_.insert(bytes_.end(), b, b + n);
  }
  std::vector<std::uint8_t> bytes_;
};

void Append(std::vector<std::uint8_t>* out, const void* p, std::size_t n) {
  const auto* b = static_cast<const std::uint8_t*>(p);
  out->insert(out->end(), b, b + n);
}

void AppendU32(std::vector<std::uint8_t>* out, std::uint32_t v) { Append(out, &v, 4); }

// A record: header length, header, data length, data.
void AppendRecord(std::vector<std::uint8_t>* out, const Header& header, const void* data, std::size_t n) {
  AppendU32(out, static_cast<std::uint32_t>(header.bytes().size()));
  Append(out, header.bytes().data(), header.bytes().size());
  AppendU32(out, static_cast<std::uint32_t>(n));
  Append(out, data, n);
}

}  // namespace

void BagWriter::Open(const std::string& path) {
  Close();
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot create bag " + path + ": " + std::strerror(errno));
  path_ = path;
  position_ = 0;
  connections_.clear();
  connection_ids_.clear();
  chunks_.clear();
  chunk_.clear();
  chunk_index_.clear();
  chunk_.reserve(kChunkThreshold + 64 * 1024);
  Put(kVersion, sizeof(kVersion) - 1);
  WriteFileHeader(0);  // rewritten by Close with the index's position
}

std::uint8_t* BagWriter::Reserve(std::uint32_t size) {
  message_.resize(size);
  return message_.data();
}

std::uint32_t BagWriter::ConnectionId(const std::string& topic, const std::map<std::string, std::string>& fields) {
  const auto get = [&](const char* name) {
    const auto it = fields.find(name);
    return it == fields.end() ? std::string() : it->second;
  };
  std::string key = topic;
  for (const char* name : {"type", "md5sum", "callerid", "latching"}) key += '\n' + get(name);
  const auto found = connection_ids_.find(key);
  if (found != connection_ids_.end()) return found->second;
  Connection c;
  c.id = static_cast<std::uint32_t>(connections_.size());
  c.topic = topic;
  Header h;
  for (const auto& f : fields) h.Field(f.first, f.first == "topic" ? topic : f.second);
  if (fields.find("topic") == fields.end()) h.Field("topic", topic);
  c.header = h.bytes();
  connections_.push_back(c);
  connection_ids_.emplace(key, c.id);
  // rosbag writes a connection's record into the chunk where it first appears (for reindexing), and again
  // in the index at the end.
  Header record;
  record.U8("op", kOpConnection).U32("conn", c.id).Field("topic", topic);
  AppendRecord(&chunk_, record, c.header.data(), c.header.size());
  return c.id;
}

void BagWriter::Write(const std::string& topic, const ros::Time& time,
                      const std::map<std::string, std::string>& connection) {
  if (!file_) return;
  // rosbag's readers skip a message stamped 0 ("invalid time"), so it cannot be written (as rosbag::Bag).
  if (time < ros::TIME_MIN) throw std::runtime_error("bag time must be at least ros::TIME_MIN (1 ns)");
  const std::uint32_t id = ConnectionId(topic, connection);
  if (chunk_index_.empty()) {
    chunk_start_ = chunk_end_ = time;
  } else {
    if (time < chunk_start_) chunk_start_ = time;
    if (time > chunk_end_) chunk_end_ = time;
  }
  chunk_index_[id].push_back(IndexEntry{time, static_cast<std::uint32_t>(chunk_.size())});
  Header h;
  h.U8("op", kOpMessage).U32("conn", id).Time("time", time);
  AppendRecord(&chunk_, h, message_.data(), message_.size());
  if (chunk_.size() > kChunkThreshold) WriteChunk();
}

void BagWriter::WriteChunk() {
  if (chunk_.empty()) return;
  ChunkInfo info;
  info.position = position_;
  info.start = chunk_start_;
  info.end = chunk_end_;
  Header h;
  h.Field("compression", "none").U8("op", kOpChunk).U32("size", static_cast<std::uint32_t>(chunk_.size()));
  std::vector<std::uint8_t> out;
  AppendU32(&out, static_cast<std::uint32_t>(h.bytes().size()));
  Append(&out, h.bytes().data(), h.bytes().size());
  AppendU32(&out, static_cast<std::uint32_t>(chunk_.size()));
  Put(out);
  Put(chunk_);
  out.clear();
  for (const auto& c : chunk_index_) {
    Header ih;
    ih.U8("op", kOpIndex).U32("ver", 1).U32("conn", c.first).U32("count", static_cast<std::uint32_t>(c.second.size()));
    std::vector<std::uint8_t> data;
    data.reserve(12 * c.second.size());
    for (const IndexEntry& e : c.second) {
      AppendU32(&data, e.time.sec);
      AppendU32(&data, e.time.nsec);
      AppendU32(&data, e.offset);
    }
    AppendRecord(&out, ih, data.data(), data.size());
    info.counts.emplace_back(c.first, static_cast<std::uint32_t>(c.second.size()));
  }
  Put(out);
  chunks_.push_back(info);
  chunk_.clear();
  chunk_index_.clear();
}

void BagWriter::WriteFileHeader(std::uint64_t index_position) {
  Header h;
  h.U32("chunk_count", static_cast<std::uint32_t>(chunks_.size()))
      .U32("conn_count", static_cast<std::uint32_t>(connections_.size()))
      .U64("index_pos", index_position)
      .U8("op", kOpFileHeader);
  const std::size_t header_len = h.bytes().size();
  const std::size_t padding = header_len < kFileHeaderLength ? kFileHeaderLength - header_len : 0;
  std::vector<std::uint8_t> out;
  AppendRecord(&out, h, std::string(padding, ' ').data(), padding);
  Put(out);
}

void BagWriter::Close() {
  if (!file_) return;
  try {
    Finish();
  } catch (const std::exception&) {
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
}

void BagWriter::Finish() {
  WriteChunk();
  const std::uint64_t index_position = position_;
  std::vector<std::uint8_t> out;
  for (const Connection& c : connections_) {
    Header h;
    h.U8("op", kOpConnection).U32("conn", c.id).Field("topic", c.topic);
    AppendRecord(&out, h, c.header.data(), c.header.size());
  }
  for (const ChunkInfo& info : chunks_) {
    Header h;
    h.U8("op", kOpChunkInfo)
        .U32("ver", 1)
        .U64("chunk_pos", info.position)
        .Time("start_time", info.start)
        .Time("end_time", info.end)
        .U32("count", static_cast<std::uint32_t>(info.counts.size()));
    std::vector<std::uint8_t> data;
    for (const auto& n : info.counts) {
      AppendU32(&data, n.first);
      AppendU32(&data, n.second);
    }
    AppendRecord(&out, h, data.data(), data.size());
  }
  Put(out);
  const bool seeked = std::fseek(file_, static_cast<long>(sizeof(kVersion) - 1), SEEK_SET) == 0;
  if (seeked) WriteFileHeader(index_position);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!seeked || !closed) throw std::runtime_error("cannot finish bag " + path_ + ": " + std::strerror(errno));
}

void BagWriter::Put(const std::vector<std::uint8_t>& bytes) { Put(bytes.data(), bytes.size()); }

void BagWriter::Put(const void* data, std::size_t n) {
  if (n == 0) return;
  if (std::fwrite(data, 1, n, file_) != n) {
    throw std::runtime_error("cannot write bag " + path_ + ": " + std::strerror(errno));
  }
  position_ += n;
}

}  // namespace rattle_bringup
