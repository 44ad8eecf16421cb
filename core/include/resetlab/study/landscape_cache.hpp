// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file landscape_cache.hpp
/// The last few design landscapes, by landscapeCacheKey, so that the window does not sweep the
/// same grid again when an edit comes back to a design it has seen. Its owner passes it to
/// runStudy (StudyRequest::landscapeCache); there is no cache behind the caller's back.
/// Thread-safe.
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

namespace resetlab {

struct DesignLandscape;

class LandscapeCache {
public:
  static constexpr std::size_t kDefaultCapacity = 8;

  explicit LandscapeCache(std::size_t capacity = kDefaultCapacity) : capacity_(capacity) {}

  /// The landscape stored under `key` (made the most recent), or null.
  std::shared_ptr<const DesignLandscape> find(const std::string& key);
  /// Stores a landscape under `key`, dropping the least recent beyond the capacity.
  void insert(const std::string& key, std::shared_ptr<const DesignLandscape> landscape);
  std::size_t size() const;
  void clear();

private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<const DesignLandscape>>> entries_;  // most recent first
};

}  // namespace resetlab
