#include "lemmm/service/model_cache.hpp"

namespace lemmm::service {

ModelCache::ModelCache(const Model& base, std::size_t capacity) : base_(base), capacity_(capacity == 0 ? 1 : capacity) {}

std::shared_ptr<const Model> ModelCache::get(const SegmentScales& scales, const std::string& key) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (const auto it = index_.find(key); it != index_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second);
      return it->second->second;
    }
  }
  std::shared_ptr<const Model> built = scaleModel(base_, scales);  // outside the lock: ~0.1 ms
  std::lock_guard<std::mutex> lock(mu_);
  ++builds_;
  if (const auto it = index_.find(key); it != index_.end()) return it->second->second;
  lru_.emplace_front(key, built);
  index_[key] = lru_.begin();
  if (lru_.size() > capacity_) {
    index_.erase(lru_.back().first);
    lru_.pop_back();
  }
  return built;
}

std::shared_ptr<const Model> ModelCache::get(const Subject& subject, Side side) {
  return get(subject.scales[index(side)], subject.key + std::string(sideKey(side)));
}

void ModelCache::resolve(Request& r) {
  if (!r.subject) return;
  for (SideRequest& side : r.sides) side.model = get(*r.subject, side.side);
}

std::size_t ModelCache::builds() const noexcept {
  std::lock_guard<std::mutex> lock(mu_);
  return builds_;
}

std::size_t ModelCache::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return lru_.size();
}

}  // namespace lemmm::service
