#pragma once
// What the filters' own steps leave behind for reverse mode. A filter given a Tape appends one
// record per initialise, predict or correct, written by the same code that computes the step;
// the step adjoints (filter/adjoint.hpp) read the records backwards. Nothing here knows the
// formulas: a record is a kind, the measured entries and a block of doubles.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace navtune::filter {

enum class TapeEntry : std::uint8_t {
  Initialize,  // the first measurement copied into x and P
  Predict,
  Correct,   // an accepted correction with at least one finite entry
  Unchanged  // a rejected or empty correction: x and P did not change (but for wrapping)
};

struct TapeRecord {
  TapeEntry kind = TapeEntry::Unchanged;
  std::uint16_t measured = 0;  // bit i: state i was measured (finite and masked)
  std::uint32_t size = 0;      // doubles of payload
  std::size_t offset = 0;      // into the tape's payload
};

class Tape {
 public:
  void clear() {
    records_.clear();
    data_.clear();
  }
  void reserve(std::size_t records, std::size_t doubles) {
    records_.reserve(records);
    data_.reserve(doubles);
  }
  /// Appends a record and returns its payload to be written (valid until the next append).
  double* append(TapeEntry kind, std::uint16_t measured, std::size_t doubles) {
    records_.push_back({kind, measured, static_cast<std::uint32_t>(doubles), data_.size()});
    data_.resize(data_.size() + doubles);
    return data_.data() + records_.back().offset;
  }
  std::size_t size() const { return records_.size(); }
  const TapeRecord& record(std::size_t i) const { return records_[i]; }
  const double* payload(const TapeRecord& r) const { return data_.data() + r.offset; }
  /// Bytes in use (records and payload).
  std::size_t bytes() const { return records_.size() * sizeof(TapeRecord) + data_.size() * sizeof(double); }
  /// Bytes allocated (what the tape holds in memory, whatever it uses).
  std::size_t capacity_bytes() const {
    return records_.capacity() * sizeof(TapeRecord) + data_.capacity() * sizeof(double);
  }

 private:
  std::vector<TapeRecord> records_;
  std::vector<double> data_;
};

}  // namespace navtune::filter
