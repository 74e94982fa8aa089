// A list of ids that keeps up to two of them inside itself and more on the heap: the members of a cut. Most cuts
// are overlap pairs, and a mesh may have millions of them, so a pair takes no allocation of its own.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <vector>

namespace ql {

class SmallIds {
public:
  using value_type = int;
  using size_type = size_t;
  using iterator = int*;
  using const_iterator = const int*;
  using reference = int&;
  using const_reference = const int&;

  SmallIds() = default;
  SmallIds(std::initializer_list<int> ids) { assign(ids.begin(), ids.end()); }
  SmallIds(const std::vector<int>& ids) { assign(ids.begin(), ids.end()); }
  template <class It, class = typename std::iterator_traits<It>::iterator_category>
  SmallIds(It first, It last) {
    assign(first, last);
  }
  SmallIds(const SmallIds& o) { assign(o.begin(), o.end()); }
  SmallIds(SmallIds&& o) noexcept { take(o); }
  SmallIds& operator=(const SmallIds& o) {
    if (this != &o) assign(o.begin(), o.end());
    return *this;
  }
  SmallIds& operator=(SmallIds&& o) noexcept {
    if (this != &o) {
      release();
      take(o);
    }
    return *this;
  }
  SmallIds& operator=(std::initializer_list<int> ids) {
    assign(ids.begin(), ids.end());
    return *this;
  }
  ~SmallIds() { release(); }

  int* data() { return onHeap() ? heap_ : inline_; }
  const int* data() const { return onHeap() ? heap_ : inline_; }
  iterator begin() { return data(); }
  iterator end() { return data() + size_; }
  const_iterator begin() const { return data(); }
  const_iterator end() const { return data() + size_; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  int& operator[](size_t k) { return data()[k]; }
  int operator[](size_t k) const { return data()[k]; }
  int front() const { return data()[0]; }
  int back() const { return data()[size_ - 1]; }

  void clear() { size_ = 0; }
  void reserve(size_t n) {
    if (n > capacity_) grow(n);
  }
  void push_back(int id) {
    if (size_ == capacity_) grow(2 * size_t(capacity_));
    data()[size_++] = id;
  }
  template <class It>
  void assign(It first, It last) {
    const size_t n = size_t(std::distance(first, last));
    size_ = 0;
    reserve(n);
    std::copy(first, last, data());
    size_ = uint32_t(n);
  }
  // Removes [first, last) and returns the position of the first id after them.
  iterator erase(const_iterator first, const_iterator last) {
    int* at = begin() + (first - begin());
    const int* from = begin() + (last - begin());
    std::copy(from, static_cast<const int*>(end()), at);
    size_ -= uint32_t(last - first);
    return at;
  }
  std::vector<int> toVector() const { return std::vector<int>(begin(), end()); }

  friend bool operator==(const SmallIds& a, const SmallIds& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator!=(const SmallIds& a, const SmallIds& b) { return !(a == b); }
  friend bool operator<(const SmallIds& a, const SmallIds& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  }
  friend bool operator==(const SmallIds& a, const std::vector<int>& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator==(const std::vector<int>& a, const SmallIds& b) { return b == a; }
  friend bool operator!=(const SmallIds& a, const std::vector<int>& b) { return !(a == b); }
  friend bool operator!=(const std::vector<int>& a, const SmallIds& b) { return !(b == a); }

private:
  static constexpr uint32_t kInline = 2;
  bool onHeap() const { return capacity_ > kInline; }
  void grow(size_t n) {
    n = std::max<size_t>(n, 2 * kInline);
    int* bigger = new int[n];
    std::copy(begin(), end(), bigger);
    release();
    heap_ = bigger;
    capacity_ = uint32_t(n);
  }
  void release() {
    if (onHeap()) delete[] heap_;
    capacity_ = kInline;
  }
  // Moves o's ids here (this holds none) and leaves o empty.
  void take(SmallIds& o) {
    size_ = o.size_;
    capacity_ = o.capacity_;
    if (o.onHeap())
      heap_ = o.heap_;
    else
      std::memcpy(inline_, o.inline_, sizeof inline_);
    o.size_ = 0;
    o.capacity_ = kInline;
  }

  uint32_t size_ = 0;
  uint32_t capacity_ = kInline;
  union {
    int inline_[kInline] = {0, 0};
    int* heap_;
  };
};

} // namespace ql
