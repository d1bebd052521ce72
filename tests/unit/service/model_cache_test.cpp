// ModelCache (service/src/model_cache.cpp): a subject seen before is never rebuilt (issue 13), each leg takes
// its own side's factors, and the least recently used model goes when the cache is full.
#include "lemmm/service/model_cache.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace lemmm::service {
namespace {

Subject uniformSubject(double s) {
  Subject subject;
  subject.scales = {SegmentScales::uniform(s), SegmentScales::uniform(s)};
  subject.scales[index(Side::Left)][Body::Femur] = Vec3(s, 1.1 * s, s);
  finishSubject(subject);
  return subject;
}

TEST(ModelCache, ASubjectSeenBeforeIsNotRebuilt) {
  ModelCache cache(test::bundledModel(), 2);
  const Subject a = uniformSubject(0.9);
  const auto right = cache.get(a, Side::Right);
  EXPECT_EQ(cache.get(a, Side::Right), right);  // the same object: taken from the cache
  EXPECT_EQ(cache.builds(), 1u);
  // The left leg has factors of its own: another model, built once.
  const auto left = cache.get(a, Side::Left);
  EXPECT_NE(left, right);
  EXPECT_EQ(cache.get(a, Side::Left), left);
  EXPECT_EQ(cache.builds(), 2u);
  // Equal factors from another Subject object: the same key, no build.
  EXPECT_EQ(cache.get(uniformSubject(0.9), Side::Right), right);
  EXPECT_EQ(cache.builds(), 2u);
}

TEST(ModelCache, TheLeastRecentlyUsedModelGoesWhenFull) {
  ModelCache cache(test::bundledModel(), 2);
  const Subject a = uniformSubject(0.9), b = uniformSubject(1.1), c = uniformSubject(1.2);
  const auto ma = cache.get(a, Side::Right);
  (void)cache.get(b, Side::Right);
  EXPECT_EQ(cache.get(a, Side::Right), ma);  // a is now the most recent; b the least
  (void)cache.get(c, Side::Right);           // full: b goes
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.builds(), 3u);
  EXPECT_EQ(cache.get(a, Side::Right), ma);
  EXPECT_EQ(cache.builds(), 3u);
  (void)cache.get(b, Side::Right);  // rebuilt
  EXPECT_EQ(cache.builds(), 4u);
}

TEST(ModelCache, ResolveGivesEachSideItsOwnModelAndNothingWithoutASubject) {
  ModelCache cache(test::bundledModel());
  Request r;
  r.sides.resize(2);
  r.sides[0].side = Side::Right;
  r.sides[1].side = Side::Left;
  cache.resolve(r);
  EXPECT_EQ(r.sides[0].model, nullptr);
  r.subject = uniformSubject(0.95);
  cache.resolve(r);
  ASSERT_NE(r.sides[0].model, nullptr);
  EXPECT_EQ(r.sides[0].model, cache.get(*r.subject, Side::Right));
  EXPECT_EQ(r.sides[1].model, cache.get(*r.subject, Side::Left));
  EXPECT_NE(r.sides[0].model, r.sides[1].model);
}

}  // namespace
}  // namespace lemmm::service
