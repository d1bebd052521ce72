// writeStorage and writeCsv (formats/src/storage_writer.cpp): the header OpenSim expects, and round trips
// that give back the same doubles bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "formats_fixtures.hpp"
#include "lemmm/formats/storage.hpp"

namespace lemmm::formats {
namespace {

using test::readFixture;

void expectSameBits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i])) << "value " << i << ": " << a[i] << " vs " << b[i];
}

StorageTable table(std::vector<std::string> columns, std::vector<double> values) {
  StorageTable t;
  t.name = "Inverse Dynamics Generalized Forces";
  t.columns = std::move(columns);
  t.values = std::move(values);
  t.rows = t.values.size() / t.columns.size();
  return t;
}

TEST(StorageWriter, WritesTheHeaderOpenSimsStorageClassReads) {
  StorageTable t = table({"time", "knee_angle_r_moment"}, {0.0, 1.5, 0.01, -2.0});
  t.header = {{"version", "7"}, {"nRows", "99"}, {"DataType", "double"}};
  t.notes = {"Units are S.I. units (second, meters, Newtons, ...)"};
  EXPECT_EQ(writeStorage(t),
            "Inverse Dynamics Generalized Forces\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nDataType=double\n"
            "Units are S.I. units (second, meters, Newtons, ...)\nendheader\n"
            "time\tknee_angle_r_moment\n0\t1.5\n0.01\t-2\n");
  t.in_degrees = true;
  EXPECT_NE(writeStorage(t).find("\ninDegrees=yes\n"), std::string::npos);
}

TEST(StorageWriter, ReadingWhatItWroteGivesTheFixturesBackBitForBit) {
  for (const char* f : {"opensim/gait2392_ik.mot", "opensim/gait2392_id.sto"}) {
    const StorageTable a = readStorage(readFixture(f), "a");
    const StorageTable b = readStorage(writeStorage(a), "b");
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.in_degrees, b.in_degrees);
    EXPECT_EQ(a.columns, b.columns);
    EXPECT_EQ(a.notes, b.notes);
    EXPECT_EQ(a.rows, b.rows);
    expectSameBits(a.values, b.values);
  }
}

TEST(StorageWriter, RoundTripOfAwkwardDoublesIsExact) {
  // Seeded random bit patterns (finite), the extremes, negative zero and subnormals.
  std::mt19937_64 rng(20240611);
  std::vector<double> values;
  const std::vector<double> special = {
      -0.0, 0.0, 5e-324, -2.2250738585072014e-308, 1.7976931348623157e308, 0.1, 1.0 / 3.0, -123456789.123456789, 1e-7, 0.39999934};
  for (std::size_t r = 0; r < 500; ++r) {
    values.push_back(static_cast<double>(r) * 0.01);  // time
    for (int c = 0; c < 3; ++c) {
      double v = 0.0;
      do v = std::bit_cast<double>(rng());
      while (!std::isfinite(v));
      values.push_back(r < special.size() && c == 0 ? special[r] : v);
    }
  }
  const StorageTable a = table({"time", "a", "b", "c"}, values);
  const StorageTable b = readStorage(writeStorage(a), "p");
  expectSameBits(a.values, b.values);
}

TEST(StorageWriter, CsvHasTheColumnNamesThenTheRows) {
  const StorageTable t = table({"time", "a,b", "say \"hi\"", "c"}, {0.0, 1.0, 0.1, -0.0, 0.5, 2.5, 1e-20, 3.0});
  EXPECT_EQ(writeCsv(t), "time,\"a,b\",\"say \"\"hi\"\"\",c\n0,1,0.1,-0\n0.5,2.5,1e-20,3\n");
}

TEST(StorageWriter, RefusesTablesItCannotWriteFaithfully) {
  const StorageTable good = table({"time", "x"}, {0.0, 1.0, 1.0, 2.0});
  EXPECT_NO_THROW(writeStorage(good));
  auto refused = [](StorageTable t) { EXPECT_THROW(writeStorage(t), std::invalid_argument); };
  StorageTable t = good;
  t.values.pop_back();
  refused(t);
  EXPECT_THROW(writeCsv(t), std::invalid_argument);
  t = good;
  t.values[1] = std::nan("");
  refused(t);
  EXPECT_THROW(writeCsv(t), std::invalid_argument);
  t = good;
  t.columns = {"t", "x"};
  refused(t);
  t = good;
  t.columns = {"time", "time"};
  refused(t);
  t = good;
  t.columns = {"time", "has blank"};
  refused(t);
  t = good;
  t.values[2] = 0.0;  // time 0, 0
  refused(t);
  for (const char* name : {"two\nlines", "endheader", "key=value", " padded"}) {
    t = good;
    t.name = name;
    refused(t);
  }
  t = good;
  t.header = {{"a=b", "c"}};
  refused(t);
  t = good;
  t.notes = {"looks=like a key"};
  refused(t);
  t = good;
  t.rows = 0;
  t.values.clear();
  refused(t);
}

}  // namespace
}  // namespace lemmm::formats
