// A model of OpenCV 1.x CvSeq storage, so the `thesis` preset can reproduce the thesis's
// lowestTop defect exactly: the code reads a stale CvPoint* into sequence memory.
#pragma once

#include <algorithm>
#include <vector>

namespace lintel {

// Elements live in `memory`; the sequence is memory[start, start + total). Removal follows
// cvSeqRemove: the last or first element is popped; otherwise the shorter half is shifted
// (front half right then pop-front, or back half left then pop), leaving stale copies behind.
template <typename T>
class SeqModel {
 public:
  explicit SeqModel(std::vector<T> items) : memory_(std::move(items)), total_(memory_.size()) {}

  size_t size() const { return total_; }
  T& operator[](size_t i) { return memory_[start_ + i]; }
  const T& operator[](size_t i) const { return memory_[start_ + i]; }
  // The address (slot in memory) of element i, as a raw pointer would hold it.
  size_t Address(size_t i) const { return start_ + i; }
  const T& AtAddress(size_t address) const { return memory_[address]; }

  void Remove(size_t i) {
    if (i + 1 == total_) {
      --total_;
    } else if (i == 0) {
      ++start_;
      --total_;
    } else if (i < (total_ >> 1)) {
      for (size_t k = i; k > 0; --k) memory_[start_ + k] = memory_[start_ + k - 1];
      ++start_;
      --total_;
    } else {
      for (size_t k = i; k + 1 < total_; ++k) memory_[start_ + k] = memory_[start_ + k + 1];
      --total_;
    }
  }

  template <typename Less>
  void Sort(Less less) {
    std::stable_sort(memory_.begin() + static_cast<long>(start_),
                     memory_.begin() + static_cast<long>(start_ + total_), less);
  }

  std::vector<T> Items() const {
    return {memory_.begin() + static_cast<long>(start_),
            memory_.begin() + static_cast<long>(start_ + total_)};
  }

 private:
  std::vector<T> memory_;
  size_t start_ = 0;
  size_t total_ = 0;
};

}  // namespace lintel
