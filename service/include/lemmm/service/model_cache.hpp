#pragma once
// Derived models of subjects, built once per distinct set of factors: an LRU cache keyed by the subject's
// factors (Subject::key), so that a request with a subject seen before never rebuilds its model.
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "lemmm/service/api.hpp"

namespace lemmm::service {

class ModelCache {
 public:
  // `base`: the model every subject is derived from (it must outlive the cache).
  explicit ModelCache(const Model& base, std::size_t capacity = 32);

  // The model scaled by `scales`, from the cache or built (scaleModel) and kept. Thread-safe; two requests
  // for the same new subject may both build it, and the first kept wins.
  std::shared_ptr<const Model> get(const SegmentScales& scales, const std::string& key);

  // The model of `subject`'s leg `side` (that side's own factors, keyed by the subject and the side).
  std::shared_ptr<const Model> get(const Subject& subject, Side side);

  // Sets each side's model of a request with a subject; nothing without one.
  void resolve(Request& request);

  [[nodiscard]] std::size_t builds() const noexcept;  // models built since start (tests)
  [[nodiscard]] std::size_t size() const;

 private:
  const Model& base_;
  const std::size_t capacity_;
  mutable std::mutex mu_;
  std::list<std::pair<std::string, std::shared_ptr<const Model>>> lru_;  // most recent first
  std::unordered_map<std::string, decltype(lru_)::iterator> index_;
  std::size_t builds_ = 0;
};

}  // namespace lemmm::service
