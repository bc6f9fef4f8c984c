// MCAP files (https://mcap.dev/spec): the magic, then records (opcode u8, length u64, content),
// chunks of records compressed with zstd or lz4 (frame format) or not at all, the data end
// record, an optional summary section, the footer and the magic again. Opening reads every
// record (message indexes and the summary are not needed, and may be absent), checks the CRCs
// that are present (chunks, data section, summary), and keeps a small index of the messages;
// next() yields them in log-time order, decompressing each chunk again when it is reached.
#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <unordered_map>

#include "backend.hpp"
#include "mapped_file.hpp"
#include "navtune/core/limits.hpp"

namespace navtune::recording {
namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::uint64_t kMaxChunk = std::uint64_t{1} << 30;  // 1 GiB uncompressed
constexpr std::uint32_t kTopLevel = 0xffffffff;

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kDataEnd = 0x0f,
};

const char* opcode_name(std::uint8_t op) {
  static constexpr std::array<const char*, 16> names = {
      "reserved", "Header",         "Footer",         "Schema",     "Channel",          "Message",
      "Chunk",    "Message Index",  "Chunk Index",    "Attachment", "Attachment Index", "Statistics",
      "Metadata", "Metadata Index", "Summary Offset", "Data End"};
  return op < names.size() ? names[op] : "unknown";
}

// CRC-32 (ISO-HDLC, as zlib), slicing by 8.
class Crc32 {
 public:
  Crc32() {
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      table_[0][i] = c;
    }
    for (std::uint32_t i = 0; i < 256; ++i) {
      for (int s = 1; s < 8; ++s) table_[s][i] = (table_[s - 1][i] >> 8) ^ table_[0][table_[s - 1][i] & 0xff];
    }
  }

  std::uint32_t operator()(const std::uint8_t* p, std::size_t n) const {
    std::uint32_t c = 0xffffffffu;
    while (n >= 8) {
      std::uint32_t lo, hi;
      std::memcpy(&lo, p, 4);
      std::memcpy(&hi, p + 4, 4);
      lo ^= c;
      c = table_[7][lo & 0xff] ^ table_[6][(lo >> 8) & 0xff] ^ table_[5][(lo >> 16) & 0xff] ^ table_[4][lo >> 24] ^
          table_[3][hi & 0xff] ^ table_[2][(hi >> 8) & 0xff] ^ table_[1][(hi >> 16) & 0xff] ^ table_[0][hi >> 24];
      p += 8;
      n -= 8;
    }
    while (n--) c = table_[0][(c ^ *p++) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
  }

 private:
  std::array<std::array<std::uint32_t, 256>, 8> table_;
};

const Crc32& crc32() {
  static const Crc32 crc;
  return crc;
}

std::string hex32(std::uint32_t v) {
  char buf[11];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

// Little-endian fields of one record's content, bounds-checked.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::uint64_t size) : p_(data), n_(size) {}
  std::uint8_t u8(const char* what) { return get<std::uint8_t>(what); }
  std::uint16_t u16(const char* what) { return get<std::uint16_t>(what); }
  std::uint32_t u32(const char* what) { return get<std::uint32_t>(what); }
  std::uint64_t u64(const char* what) { return get<std::uint64_t>(what); }
  std::string string(const char* what) {
    const std::uint32_t len = u32(what);
    const auto* s = reinterpret_cast<const char*>(bytes(len, what));
    return std::string(s, len);
  }
  const std::uint8_t* bytes(std::uint64_t len, const char* what) {
    need(len, what);
    const std::uint8_t* at = p_ + pos_;
    pos_ += len;
    return at;
  }
  std::uint64_t left() const { return n_ - pos_; }
  std::uint64_t pos() const { return pos_; }

 private:
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, p_ + pos_, sizeof(T));  // MCAP is little endian, as every host navtune builds on
    pos_ += sizeof(T);
    return v;
  }
  void need(std::uint64_t len, const char* what) const {
    if (len > n_ - pos_) {
      throw DecodeFailure(std::string("field '") + what + "' needs " + std::to_string(len) + " bytes at offset " +
                          std::to_string(pos_) + " of the record's " + std::to_string(n_) + ", only " +
                          std::to_string(n_ - pos_) + " are left");
    }
  }
  const std::uint8_t* p_;
  std::uint64_t n_;
  std::uint64_t pos_ = 0;
};

enum class Compression { None, Zstd, Lz4 };

struct Chunk {
  std::uint64_t offset = 0;          // of the chunk record in the file
  std::uint64_t records_offset = 0;  // of its (compressed) records in the file
  std::uint64_t records_size = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t crc = 0;
  Compression compression = Compression::None;
};

struct Entry {
  std::int64_t log_time;
  std::uint64_t offset;  // of the message's data: in the file (top level) or in its chunk
  std::uint64_t size;
  std::uint32_t chunk;  // kTopLevel, or an index into chunks_
  std::uint32_t topic;
};

struct Channel {
  std::uint16_t schema = 0;
  std::string topic;
  std::string encoding;
};

class Mcap final : public Backend {
 public:
  explicit Mcap(const std::filesystem::path& path) : file_(path.string()), map_(file_) {
    scan();
    order_entries();
  }

  const std::vector<TopicInfo>& topics() const override { return topics_; }

  bool next(RawMessage& out) override {
    if (next_ >= entries_.size()) return false;
    const Entry& e = entries_[next_++];
    out.topic = e.topic;
    out.time_ns = e.log_time;
    if (e.chunk == kTopLevel) {
      out.data = Bytes{map_.data() + e.offset, e.size};
    } else {
      const std::uint8_t* records = nullptr;
      try {
        records = chunk_records(e.chunk);
      } catch (const DecodeFailure& failure) {  // it decompressed when opened: the file changed
        fail_record(kChunk, chunks_[e.chunk].offset, failure.what());
      }
      out.data = Bytes{records + e.offset, e.size};
    }
    return true;
  }

  void decode(std::size_t topic, Bytes data, Payload& out) override {
    decode_cdr(topics_[topic].decoded_as, data, out);
  }

  std::string current_file() const override { return file_; }

 private:
  [[noreturn]] void fail(const std::string& problem) const { throw RecordingError(file_, "", std::nullopt, problem); }

  [[noreturn]] void fail_record(std::uint8_t op, std::uint64_t offset, const std::string& problem,
                                const char* where = "") const {
    fail(std::string("MCAP ") + opcode_name(op) + " record at offset " + std::to_string(offset) + where + ": " +
         problem);
  }

  void scan() {
    const std::uint8_t* d = map_.data();
    const std::uint64_t n = map_.size();
    if (n < 8 || std::memcmp(d, kMagic, 8) != 0) fail("expected the MCAP magic \\x89MCAP0\\r\\n at the start");
    std::uint64_t pos = 8;
    bool footer = false;
    bool data_end = false;
    while (pos < n) {
      if (n - pos < 9) {
        fail("truncated: " + std::to_string(n - pos) + " bytes at offset " + std::to_string(pos) +
             " are too few for a record's opcode and length (expected a Footer record and the closing magic)");
      }
      const std::uint8_t op = d[pos];
      std::uint64_t len;
      std::memcpy(&len, d + pos + 1, 8);
      if (len > n - pos - 9) {
        fail_record(op, pos,
                    "its length " + std::to_string(len) + " runs past the end of the file (" + std::to_string(n) +
                        " bytes): the file is truncated or corrupt");
      }
      const std::uint8_t* content = d + pos + 9;
      try {
        Cursor c(content, len);
        switch (op) {
          case kFooter: {
            const std::uint64_t summary_start = c.u64("summary_start");
            const std::uint64_t summary_offset_start = c.u64("summary_offset_start");
            const std::uint32_t summary_crc = c.u32("summary_crc");
            if (summary_start > pos || summary_offset_start > pos ||
                (summary_offset_start != 0 && summary_offset_start < summary_start)) {
              fail_record(op, pos,
                          "summary_start " + std::to_string(summary_start) + " or summary_offset_start " +
                              std::to_string(summary_offset_start) + " does not lie in the summary section");
            }
            if (summary_crc != 0) {
              // From the summary section's start (the footer's, when there is none) through the
              // footer's summary_offset_start field.
              const std::uint64_t from = summary_start != 0 ? summary_start : pos;
              const std::uint32_t actual = crc32()(d + from, pos + 9 + 16 - from);
              if (actual != summary_crc) {
                fail_record(op, pos, "summary CRC is " + hex32(actual) + ", the footer says " + hex32(summary_crc));
              }
            }
            footer = true;
            break;
          }
          case kSchema:
            read_schema(c);
            break;
          case kChannel:
            read_channel(c);
            break;
          case kMessage:
            read_message(c, pos + 9, kTopLevel);
            break;
          case kChunk:
            read_chunk(c, pos);
            break;
          case kDataEnd: {
            data_end = true;
            const std::uint32_t data_crc = c.u32("data_section_crc");
            if (data_crc != 0) {
              const std::uint32_t actual = crc32()(d, pos);
              if (actual != data_crc) {
                fail_record(op, pos, "data section CRC is " + hex32(actual) + ", the record says " + hex32(data_crc));
              }
            }
            break;
          }
          default:
            break;  // Header, indexes, statistics, attachments, metadata: not needed
        }
      } catch (const DecodeFailure& e) {
        fail_record(op, pos, e.what());
      }
      pos += 9 + len;
      if (footer) break;
    }
    if (!footer) fail("truncated: no Footer record (expected a Footer record and the closing magic)");
    if (!data_end) fail("no Data End record before the Footer (expected one at the end of the data section)");
    if (n - pos != 8 || std::memcmp(d + pos, kMagic, 8) != 0) {
      fail("expected the closing MCAP magic right after the Footer record, at offset " + std::to_string(pos) +
           " (the file has " + std::to_string(n) + " bytes)");
    }
    finish_topics();
  }

  void read_schema(Cursor& c) {
    const std::uint16_t id = c.u16("id");
    std::string name = c.string("name");
    c.string("encoding");
    const std::uint32_t len = c.u32("data");
    c.bytes(len, "data");
    if (id == 0) throw DecodeFailure("schema id 0 is reserved");
    schemas_.try_emplace(id, std::move(name));
  }

  void read_channel(Cursor& c) {
    const std::uint16_t id = c.u16("id");
    Channel ch;
    ch.schema = c.u16("schema_id");
    ch.topic = c.string("topic");
    ch.encoding = c.string("message_encoding");
    const std::uint32_t metadata = c.u32("metadata");
    c.bytes(metadata, "metadata");
    channels_.try_emplace(id, std::move(ch));
  }

  // A message record's content starts at `offset` (in the file, or in chunk `chunk`).
  void read_message(Cursor& c, std::uint64_t offset, std::uint32_t chunk) {
    const std::uint16_t channel = c.u16("channel_id");
    c.u32("sequence");
    const std::uint64_t log_time = c.u64("log_time");
    c.u64("publish_time");
    entries_.push_back({static_cast<std::int64_t>(log_time), offset + c.pos(), c.left(), chunk, channel});
  }

  void read_chunk(Cursor& c, std::uint64_t record_pos) {
    Chunk chunk;
    chunk.offset = record_pos;
    c.u64("message_start_time");
    c.u64("message_end_time");
    chunk.uncompressed_size = c.u64("uncompressed_size");
    chunk.crc = c.u32("uncompressed_crc");
    const std::string compression = c.string("compression");
    if (compression.empty()) {
      chunk.compression = Compression::None;
    } else if (compression == "zstd") {
      chunk.compression = Compression::Zstd;
    } else if (compression == "lz4") {
      chunk.compression = Compression::Lz4;
    } else {
      throw DecodeFailure("unsupported chunk compression '" + compression + "' (expected '', 'zstd' or 'lz4')");
    }
    chunk.records_size = c.u64("records");
    chunk.records_offset = record_pos + 9 + c.pos();
    c.bytes(chunk.records_size, "records");
    if (chunk.compression != Compression::None &&
        chunk.uncompressed_size / limits::kMaxDecompressionRatio > chunk.records_size)
      throw DecodeFailure(compression + " chunk claims " + std::to_string(chunk.uncompressed_size) +
                          " bytes uncompressed from " + std::to_string(chunk.records_size) + ", more than " +
                          std::to_string(limits::kMaxDecompressionRatio) +
                          " times its size (the most navtune decompresses; see core/limits.hpp)");
    if (chunk.compression == Compression::None && chunk.uncompressed_size != chunk.records_size) {
      throw DecodeFailure("uncompressed chunk of " + std::to_string(chunk.records_size) + " bytes says it holds " +
                          std::to_string(chunk.uncompressed_size));
    }
    if (chunks_.size() >= kTopLevel) throw DecodeFailure("too many chunks");
    const auto index = static_cast<std::uint32_t>(chunks_.size());
    chunks_.push_back(chunk);
    const std::uint8_t* records = chunk_records(index);
    if (chunk.crc != 0) {
      const std::uint32_t actual = crc32()(records, chunk.uncompressed_size);
      if (actual != chunk.crc) {
        throw DecodeFailure("CRC of the uncompressed records is " + hex32(actual) + ", the chunk says " +
                            hex32(chunk.crc));
      }
    }
    std::uint64_t pos = 0;
    const std::uint64_t n = chunk.uncompressed_size;
    while (pos < n) {
      if (n - pos < 9) throw DecodeFailure("chunk records end inside a record's opcode and length");
      const std::uint8_t op = records[pos];
      std::uint64_t len;
      std::memcpy(&len, records + pos + 1, 8);
      if (len > n - pos - 9) {
        throw DecodeFailure(std::string("its ") + opcode_name(op) + " record at offset " + std::to_string(pos) +
                            " of the uncompressed records runs past their end (length " + std::to_string(len) + ", " +
                            std::to_string(n - pos - 9) + " bytes left)");
      }
      Cursor inner(records + pos + 9, len);
      try {
        switch (op) {
          case kSchema:
            read_schema(inner);
            break;
          case kChannel:
            read_channel(inner);
            break;
          case kMessage:
            read_message(inner, pos + 9, index);
            break;
          default:
            break;
        }
      } catch (const DecodeFailure& e) {
        throw DecodeFailure(std::string("its ") + opcode_name(op) + " record at offset " + std::to_string(pos) +
                            " of the uncompressed records: " + e.what());
      }
      pos += 9 + len;
    }
  }

  // The uncompressed records of a chunk: in the file, or decompressed into a small cache.
  const std::uint8_t* chunk_records(std::uint32_t index) {
    const Chunk& chunk = chunks_[index];
    if (chunk.compression == Compression::None) return map_.data() + chunk.records_offset;
    for (auto& slot : cache_) {
      if (slot.chunk == index && slot.data) {
        slot.used = ++clock_;
        return slot.data.get();
      }
    }
    auto victim = std::min_element(cache_.begin(), cache_.end(),
                                   [](const CacheSlot& a, const CacheSlot& b) { return a.used < b.used; });
    victim->data.reset();
    victim->chunk = kTopLevel;
    if (chunk.uncompressed_size > kMaxChunk) {
      throw DecodeFailure("chunk claims " + std::to_string(chunk.uncompressed_size) +
                          " bytes uncompressed, more than navtune reads (1 GiB)");
    }
    const std::uint8_t* src = map_.data() + chunk.records_offset;
    const std::uint64_t src_size = chunk.records_size;
    const std::uint64_t size = chunk.uncompressed_size;
    if (chunk.compression == Compression::Zstd) {
      const unsigned long long declared = ZSTD_getFrameContentSize(src, src_size);
      if (declared == ZSTD_CONTENTSIZE_ERROR) throw DecodeFailure("chunk records are not a zstd frame");
      if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != size) {
        throw DecodeFailure("zstd frame holds " + std::to_string(declared) + " bytes, the chunk says " +
                            std::to_string(size));
      }
    } else if (size > src_size * 256 + 1024) {
      throw DecodeFailure("chunk claims " + std::to_string(size) + " bytes uncompressed from " +
                          std::to_string(src_size) + " lz4 bytes, more than lz4 can expand to");
    }
    std::unique_ptr<std::uint8_t[]> buffer(new std::uint8_t[std::max<std::uint64_t>(size, 1)]);
    if (chunk.compression == Compression::Zstd) {
      const std::size_t got = ZSTD_decompress(buffer.get(), size, src, src_size);
      if (ZSTD_isError(got)) throw DecodeFailure(std::string("zstd: ") + ZSTD_getErrorName(got));
      if (got != size) {
        throw DecodeFailure("zstd data decompress to " + std::to_string(got) + " bytes, the chunk says " +
                            std::to_string(size));
      }
    } else {
      lz4_decompress(src, src_size, buffer.get(), size);
    }
    victim->chunk = index;
    victim->data = std::move(buffer);
    victim->used = ++clock_;
    return victim->data.get();
  }

  static void lz4_decompress(const std::uint8_t* src, std::uint64_t src_size, std::uint8_t* dst,
                             std::uint64_t dst_size) {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) throw DecodeFailure("lz4: out of memory");
    std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> guard(ctx, LZ4F_freeDecompressionContext);
    std::uint64_t in = 0, out = 0;
    for (;;) {
      std::size_t in_size = src_size - in;
      std::size_t out_size = dst_size - out;
      const std::size_t hint = LZ4F_decompress(ctx, dst + out, &out_size, src + in, &in_size, nullptr);
      if (LZ4F_isError(hint)) throw DecodeFailure(std::string("lz4: ") + LZ4F_getErrorName(hint));
      in += in_size;
      out += out_size;
      if (hint == 0) break;  // the frame is complete
      if (in == src_size || (in_size == 0 && out_size == 0)) {
        throw DecodeFailure("lz4 frame ends before it is complete, or holds more than the chunk's " +
                            std::to_string(dst_size) + " bytes");
      }
    }
    if (out != dst_size) {
      throw DecodeFailure("lz4 frame decompresses to " + std::to_string(out) + " bytes, the chunk says " +
                          std::to_string(dst_size));
    }
  }

  void finish_topics() {
    std::map<std::tuple<std::string, std::string, std::string>, std::uint32_t> by_key;
    std::unordered_map<std::uint16_t, std::uint32_t> topic_of_channel;
    for (const auto& [id, ch] : channels_) {
      std::string type;
      if (ch.schema != 0) {
        const auto s = schemas_.find(ch.schema);
        if (s == schemas_.end()) {
          fail("channel " + std::to_string(id) + " (" + ch.topic + ") refers to schema " + std::to_string(ch.schema) +
               ", which the file does not define");
        }
        type = normalise_type(s->second);
      }
      auto [it, inserted] =
          by_key.try_emplace({ch.topic, type, ch.encoding}, static_cast<std::uint32_t>(topics_.size()));
      if (inserted) {
        TopicInfo t;
        t.name = ch.topic;
        t.type = type;
        t.serialization = ch.encoding;
        if (ch.encoding == "cdr") t.decoded_as = message_type_of(type);
        topics_.push_back(t);
      }
      topic_of_channel[id] = it->second;
    }
    for (auto& e : entries_) {
      const auto found = topic_of_channel.find(static_cast<std::uint16_t>(e.topic));
      if (found == topic_of_channel.end()) {
        fail("a message refers to channel " + std::to_string(e.topic) + ", which the file does not define");
      }
      e.topic = found->second;
      ++topics_[e.topic].message_count;
    }
  }

  void order_entries() {
    const auto by_time = [](const Entry& a, const Entry& b) { return a.log_time < b.log_time; };
    if (!std::is_sorted(entries_.begin(), entries_.end(), by_time)) {
      std::stable_sort(entries_.begin(), entries_.end(), by_time);
    }
  }

  struct CacheSlot {
    std::uint32_t chunk = kTopLevel;
    std::unique_ptr<std::uint8_t[]> data;
    std::uint64_t used = 0;
  };

  std::string file_;
  MappedFile map_;
  std::map<std::uint16_t, std::string> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<Chunk> chunks_;
  std::vector<Entry> entries_;
  std::vector<TopicInfo> topics_;
  std::array<CacheSlot, 4> cache_;
  std::uint64_t clock_ = 0;
  std::size_t next_ = 0;
};

}  // namespace

std::unique_ptr<Backend> open_mcap(const std::filesystem::path& file) { return std::make_unique<Mcap>(file); }

}  // namespace navtune::recording
