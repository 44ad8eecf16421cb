// SPDX-License-Identifier: GPL-3.0-or-later
#include "resetlab/study/landscape_cache.hpp"

namespace resetlab {

std::shared_ptr<const DesignLandscape> LandscapeCache::find(const std::string& key) {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (it->first != key) continue;
    entries_.splice(entries_.begin(), entries_, it);
    return entries_.front().second;
  }
  return nullptr;
}

void LandscapeCache::insert(const std::string& key, std::shared_ptr<const DesignLandscape> landscape) {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.remove_if([&](const auto& e) { return e.first == key; });
  entries_.emplace_front(key, std::move(landscape));
  while (entries_.size() > capacity_) entries_.pop_back();
}

std::size_t LandscapeCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

void LandscapeCache::clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

}  // namespace resetlab
