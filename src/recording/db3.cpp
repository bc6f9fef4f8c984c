// rosbag2's sqlite3 storage: table topics (id, name, type, serialization_format, ...) and table
// messages (id, topic_id, timestamp, data), the payloads CDR-encoded.
#include <sqlite3.h>

#include <array>
#include <fstream>
#include <map>
#include <unordered_map>

#include "backend.hpp"

namespace navtune::recording {
namespace {

class Db3 final : public Backend {
 public:
  explicit Db3(const std::filesystem::path& path) : file_(path.string()) {
    check_size();
    // Read-only; a database left in WAL mode by a recorder that crashed still reads.
    if (sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      const std::string problem = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      db_ = nullptr;
      throw IoError(file_ + ": cannot open the sqlite3 database: " + problem);
    }
    try {
      load_topics();
      prepare(messages_, "SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id",
              "expected a rosbag2 table 'messages' (id, topic_id, timestamp, data)");
    } catch (...) {
      close();
      throw;
    }
  }

  ~Db3() override { close(); }

  const std::vector<TopicInfo>& topics() const override { return topics_; }

  bool next(RawMessage& out) override {
    if (done_) return false;
    const int rc = sqlite3_step(messages_);
    if (rc == SQLITE_DONE) {
      done_ = true;  // stepping on would start the query again
      return false;
    }
    if (rc != SQLITE_ROW) fail("cannot read table 'messages': " + std::string(sqlite3_errmsg(db_)));
    const auto id = sqlite3_column_int64(messages_, 0);
    const auto found = by_id_.find(id);
    if (found == by_id_.end()) fail("a message refers to topic id " + std::to_string(id) + ", not in table 'topics'");
    out.topic = found->second;
    out.time_ns = sqlite3_column_int64(messages_, 1);
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(messages_, 2));
    const int size = sqlite3_column_bytes(messages_, 2);
    out.data = Bytes{blob, blob ? static_cast<std::size_t>(size) : 0};
    return true;
  }

  void decode(std::size_t topic, Bytes data, Payload& out) override {
    decode_cdr(topics_[topic].decoded_as, data, out);
  }

  std::string current_file() const override { return file_; }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw RecordingError(file_, "", std::nullopt, problem); }

  // sqlite reads a database cut short without complaint as long as the pages it visits are
  // there; the header says how long the file is (when that field is valid and the database is
  // not in WAL mode, where pages may still be in the -wal file).
  void check_size() const {
    std::ifstream in(file_, std::ios::binary);
    std::array<unsigned char, 100> h{};
    if (!in.read(reinterpret_cast<char*>(h.data()), h.size())) {
      fail("truncated: " + std::to_string(in.gcount()) + " bytes, fewer than the 100 of a sqlite3 header");
    }
    const auto be32 = [&](std::size_t at) {
      return std::uint32_t{h[at]} << 24 | std::uint32_t{h[at + 1]} << 16 | std::uint32_t{h[at + 2]} << 8 | h[at + 3];
    };
    const std::uint32_t raw_page = std::uint32_t{h[16]} << 8 | h[17];
    const std::uint64_t page_size = raw_page == 1 ? 65536 : raw_page;
    const bool wal = h[18] == 2 || h[19] == 2;
    const bool size_valid = be32(24) == be32(92) && be32(28) != 0;
    if (wal || !size_valid || page_size < 512) return;
    const std::uint64_t expected = page_size * be32(28);
    const std::uint64_t actual = std::filesystem::file_size(file_);
    if (actual < expected) {
      fail("truncated: the sqlite3 header says " + std::to_string(be32(28)) + " pages of " + std::to_string(page_size) +
           " bytes (" + std::to_string(expected) + " bytes), the file has " + std::to_string(actual));
    }
  }

  void prepare(sqlite3_stmt*& stmt, const char* sql, const std::string& expected) {
    if (sqlite3_prepare_v2(db_, sql, -1, &stmt, nullptr) != SQLITE_OK) {
      fail(expected + " (sqlite: " + sqlite3_errmsg(db_) + ")");
    }
  }

  void load_topics() {
    sqlite3_stmt* stmt = nullptr;
    prepare(stmt, "SELECT id, name, type, serialization_format FROM topics ORDER BY id",
            "expected a rosbag2 table 'topics' (id, name, type, serialization_format)");
    std::map<std::pair<std::string, std::string>, std::size_t> by_key;
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
      auto text = [&](int col) {
        const auto* s = sqlite3_column_text(stmt, col);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
      };
      TopicInfo t;
      t.name = text(1);
      t.type = normalise_type(text(2));
      t.serialization = text(3);
      if (t.serialization == "cdr") t.decoded_as = message_type_of(t.type);
      auto [it, inserted] = by_key.try_emplace({t.name, t.type}, topics_.size());
      if (inserted) topics_.push_back(t);
      by_id_[sqlite3_column_int64(stmt, 0)] = it->second;
    }
    if (rc != SQLITE_DONE) {
      const std::string problem = sqlite3_errmsg(db_);
      sqlite3_finalize(stmt);
      fail("cannot read table 'topics': " + problem);
    }
    sqlite3_finalize(stmt);

    prepare(stmt, "SELECT topic_id, COUNT(*) FROM messages GROUP BY topic_id",
            "expected a rosbag2 table 'messages' (id, topic_id, timestamp, data)");
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
      const auto id = sqlite3_column_int64(stmt, 0);
      const auto found = by_id_.find(id);
      if (found == by_id_.end()) {
        sqlite3_finalize(stmt);
        fail("messages refer to topic id " + std::to_string(id) + ", not in table 'topics'");
      }
      topics_[found->second].message_count += static_cast<std::uint64_t>(sqlite3_column_int64(stmt, 1));
    }
    if (rc != SQLITE_DONE) {
      const std::string problem = sqlite3_errmsg(db_);
      sqlite3_finalize(stmt);
      fail("cannot count the messages: " + problem);
    }
    sqlite3_finalize(stmt);
  }

  void close() {
    if (messages_) sqlite3_finalize(messages_);
    messages_ = nullptr;
    if (db_) sqlite3_close(db_);
    db_ = nullptr;
  }

  std::string file_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* messages_ = nullptr;
  bool done_ = false;
  std::vector<TopicInfo> topics_;
  std::unordered_map<sqlite3_int64, std::size_t> by_id_;
};

}  // namespace

std::unique_ptr<Backend> open_db3(const std::filesystem::path& file) { return std::make_unique<Db3>(file); }

}  // namespace navtune::recording
