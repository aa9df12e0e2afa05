// Plain bytes in and out for built geometry (contact tables, the elastic contact's
// profiles and minima), so that a caller can keep it on disk: trivially copyable values
// and vectors of them, in this machine's representation. A reader that runs short, or
// meets a length it cannot hold, says so and reads nothing more.
//
// The elements of a vector or string start at a multiple of kByteAlignment from the first
// byte written, so that bytes which stay where they are (a mapped cache entry) can be read
// in place (StoredArray) instead of copied: a megabyte copied costs a fresh process more
// than the mapping (design/input/geometry_cache.cpp).
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace truckopt {

inline constexpr std::size_t kByteAlignment = 8;

// Bytes and whatever keeps them valid (a string of their own, a mapped file).
struct SharedBytes {
  std::string_view view;
  std::shared_ptr<const void> keeper;

  static SharedBytes copy_of(std::string bytes) {
    auto held = std::make_shared<const std::string>(std::move(bytes));
    return {std::string_view(*held), held};
  }
};

// A read-only array held in a vector of its own, or lying in bytes another object keeps
// (StoredArray::in_place); copies and moves keep pointing at the right elements. In place,
// the elements are the bytes another process wrote for this build of the program (the
// types are trivially copyable: the cache's reading of them as objects is that of
// memcpy, without the copy).
template <class T>
class StoredArray {
 public:
  StoredArray() = default;
  explicit StoredArray(std::vector<T> own) : own_(std::move(own)), data_(own_.data()), size_(own_.size()) {}
  static StoredArray in_place(const T* data, std::size_t size) {
    StoredArray a;
    a.data_ = data;
    a.size_ = size;
    return a;
  }
  StoredArray(const StoredArray& o) : own_(o.own_), data_(o.owns() ? own_.data() : o.data_), size_(o.size_) {}
  StoredArray(StoredArray&& o) noexcept : own_(std::move(o.own_)), data_(o.data_), size_(o.size_) {
    o.data_ = nullptr;  // empty, not a view of the elements it gave away
    o.size_ = 0;
  }
  StoredArray& operator=(StoredArray o) noexcept {
    own_.swap(o.own_);
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    return *this;
  }

  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  bool owns() const { return data_ == own_.data(); }
  std::vector<T> own_;  // a moved vector keeps its elements where they were
  const T* data_ = nullptr;
  std::size_t size_ = 0;
};

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put_array(v.data(), v.size());
  }
  template <class T>
  void put(const StoredArray<T>& v) {
    put_array(v.data(), v.size());
  }
  void put(std::string_view s) { put_array(s.data(), s.size()); }
  void put(const std::string& s) { put_array(s.data(), s.size()); }
  void put(const char*) = delete;  // a pointer's value, not its text: say string_view
  const std::string& bytes() const { return bytes_; }

 private:
  template <class T>
  void put_array(const T* data, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T> && alignof(T) <= kByteAlignment);
    put(static_cast<std::uint64_t>(n));
    bytes_.append((kByteAlignment - bytes_.size() % kByteAlignment) % kByteAlignment, '\0');
    bytes_.append(reinterpret_cast<const char*>(data), n * sizeof(T));
  }
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  bool get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (!take(sizeof v)) return false;
    std::memcpy(&v, bytes_.data() + at_ - sizeof v, sizeof v);
    return true;
  }
  template <class T>
  bool get(std::vector<T>& v) {
    const char* data = nullptr;
    std::size_t n = 0;
    if (!array<T>(data, n)) return false;
    v.resize(n);
    std::memcpy(v.data(), data, n * sizeof(T));
    return true;
  }
  bool get(std::string& s) {
    std::string_view view;
    if (!get_view(view)) return false;
    s.assign(view);
    return true;
  }
  bool get(std::string_view&) = delete;  // a pointer and a length as raw bytes: get_view
  // A string's bytes where they lie, uncopied (valid while the reader's bytes are).
  bool get_view(std::string_view& s) {
    const char* data = nullptr;
    std::size_t n = 0;
    if (!array<char>(data, n)) return false;
    s = std::string_view(data, n);
    return true;
  }
  // A vector's elements where they lie (valid while the reader's bytes are), or copied
  // when those bytes are not aligned for T.
  template <class T>
  bool get_in_place(StoredArray<T>& a) {
    const char* data = nullptr;
    std::size_t n = 0;
    if (!array<T>(data, n)) return false;
    if (reinterpret_cast<std::uintptr_t>(data) % alignof(T) == 0) {
      a = StoredArray<T>::in_place(reinterpret_cast<const T*>(data), n);
    } else {
      std::vector<T> copy(n);
      std::memcpy(copy.data(), data, n * sizeof(T));
      a = StoredArray<T>(std::move(copy));
    }
    return true;
  }
  // Everything read, and nothing left over.
  bool done() const { return ok_ && at_ == bytes_.size(); }

 private:
  bool take(std::size_t n) {
    if (!ok_ || n > bytes_.size() - at_) return ok_ = false;
    at_ += n;
    return true;
  }
  // An array's length, its padding and its elements; `data` points at them in the bytes
  // (not necessarily aligned for T: the caller copies or checks).
  template <class T>
  bool array(const char*& data, std::size_t& n) {
    static_assert(std::is_trivially_copyable_v<T> && alignof(T) <= kByteAlignment);
    std::uint64_t count = 0;
    if (!get(count) || !take((kByteAlignment - at_ % kByteAlignment) % kByteAlignment) ||
        count > (bytes_.size() - at_) / sizeof(T))
      return ok_ = false;
    data = bytes_.data() + at_;
    n = static_cast<std::size_t>(count);
    at_ += n * sizeof(T);
    return true;
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace truckopt
