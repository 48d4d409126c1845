#pragma once
// Type-erased, copyable values stored in a State's realization cache. Each
// value is allocated once when the State is made and updated in place.
#include <memory>

namespace sinew {

class CacheEntryBase {
 public:
  virtual ~CacheEntryBase() = default;
  virtual std::unique_ptr<CacheEntryBase> clone() const = 0;
  /// Copies the value of `other`, an entry of the same type, into this one.
  virtual void assign(const CacheEntryBase& other) = 0;
};

template <class T>
class CacheValue final : public CacheEntryBase {
 public:
  explicit CacheValue(T v) : value(std::move(v)) {}
  std::unique_ptr<CacheEntryBase> clone() const override {
    return std::make_unique<CacheValue<T>>(value);
  }
  void assign(const CacheEntryBase& other) override {
    value = static_cast<const CacheValue<T>&>(other).value;
  }
  T value;
};

/// Typed handle to a cache entry.
template <class T>
struct CacheIndex {
  int index = -1;
  bool isValid() const { return index >= 0; }
};

}  // namespace sinew
