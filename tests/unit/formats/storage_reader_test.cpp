// readStorage (formats/src/storage_reader.cpp): real OpenSim files and their quirks, then every refusal
// with its part, line and column.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>

#include "formats_fixtures.hpp"
#include "lemmm/formats/storage.hpp"

namespace lemmm::formats {
namespace {

using test::expectFormatError;
using test::readFixture;

// A small ID-like file: the header of OpenSim's Storage class, then rows.
std::string small(const std::string& rows, const std::string& columns = "time\tknee_angle_r_moment\tankle_angle_r_moment") {
  return "Inverse Dynamics Generalized Forces\nversion=1\ninDegrees=no\nendheader\n" + columns + "\n" + rows;
}

TEST(StorageReader, ReadsTheIkFixtureAsOpenSimWritesIt) {
  const StorageTable t = readStorage(readFixture("opensim/gait2392_ik.mot"), "kinematics");
  EXPECT_EQ(t.name, "Coordinates");
  EXPECT_TRUE(t.in_degrees);
  ASSERT_EQ(t.columns.size(), 36u);
  EXPECT_EQ(t.rows, 69u);
  EXPECT_EQ(t.values.size(), 36u * 69u);
  EXPECT_EQ(t.columns[0], "time");
  EXPECT_EQ(t.columns[7], "hip_flexion_r");
  EXPECT_EQ(t.columns[11], "knee_angle_r_beta");
  // The header: every key=value line kept in order, the two lines of free text as notes.
  ASSERT_EQ(t.header.size(), 4u);
  EXPECT_EQ(t.header[0], (std::pair<std::string, std::string>{"version", "1"}));
  EXPECT_EQ(t.header[3], (std::pair<std::string, std::string>{"inDegrees", "yes"}));
  ASSERT_EQ(t.notes.size(), 2u);
  EXPECT_EQ(t.notes[0], "Units are S.I. units (second, meters, Newtons, ...)");
  EXPECT_EQ(t.columns_line, 11u);
  EXPECT_EQ(t.rowLine(0), 12u);
  // "      0.00000000\t     -3.90895959\t...": the padded text reads as the nearest double.
  EXPECT_EQ(t.time(0), 0.0);
  EXPECT_EQ(t.time(68), 0.972);
  EXPECT_EQ(t.at(0, 1), -3.90895959);
  EXPECT_EQ(t.at(0, 7), -2.4001202);  // -0.04189 rad in degrees, 8 decimals
  EXPECT_EQ(t.columnIndex("mtp_angle_l"), std::optional<std::size_t>(22));
  EXPECT_EQ(t.columnIndex("nonexistent"), std::nullopt);
}

TEST(StorageReader, ReadsTheIdFixtureWithItsFloatNoiseTimes) {
  const StorageTable t = readStorage(readFixture("opensim/gait2392_id.sto"), "kinetics");
  EXPECT_EQ(t.name, "Inverse Dynamics Generalized Forces");
  EXPECT_FALSE(t.in_degrees);
  EXPECT_EQ(t.columns.size(), 24u);
  EXPECT_EQ(t.rows, 69u);
  EXPECT_TRUE(t.notes.empty());
  EXPECT_EQ(t.time(0), -0.0000005);   // "-0.00000050" for the IK's 0
  EXPECT_EQ(t.time(28), 0.39999934);  // for the IK's 0.4
  EXPECT_EQ(t.columns[7], "hip_flexion_r_moment");
  EXPECT_EQ(t.at(0, 7), 22.9);
}

TEST(StorageReader, CrlfTrailingBlanksAndBlankEndLinesReadAsTheLfFile) {
  for (const auto& [lf, crlf] :
       {std::pair{"opensim/gait2392_ik.mot", "opensim/gait2392_ik_crlf.mot"}, std::pair{"opensim/gait2392_id.sto", "opensim/gait2392_id_crlf.sto"}}) {
    const StorageTable a = readStorage(readFixture(lf), "a");
    const StorageTable b = readStorage(readFixture(crlf), "b");
    ASSERT_NE(readFixture(crlf).find("\r\n"), std::string::npos) << crlf;
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.header, b.header);
    EXPECT_EQ(a.notes, b.notes);
    EXPECT_EQ(a.columns, b.columns);
    EXPECT_EQ(a.rows, b.rows);
    EXPECT_EQ(a.values, b.values) << crlf;  // bit for bit
  }
}

TEST(StorageReader, FieldsAreSeparatedByAnyMixOfTabsAndSpaces) {
  const StorageTable t = readStorage(small("  0.0 \t  1.5\t\t-2.25   \n\t0.01\t+3\t1e-3\n0.02 4.5E+1 -0"), "kinetics");
  ASSERT_EQ(t.rows, 3u);  // the last line has no line end
  EXPECT_EQ(t.values, (std::vector<double>{0.0, 1.5, -2.25, 0.01, 3.0, 1e-3, 0.02, 45.0, -0.0}));
  EXPECT_TRUE(std::signbit(t.at(2, 2)));
}

TEST(StorageReader, ABlankLastLineWithoutALineEnd) {
  // Found by fuzz_storage: the blank last line made the reader look past the end of the text
  // (std::out_of_range); regression seed fuzz/corpus/storage/regression-blank-last-line.
  EXPECT_EQ(readStorage(small("0\t1\t2\n \t"), "p").rows, 1u);
  EXPECT_EQ(readStorage(small("0\t1\t2\r\n\r"), "p").rows, 1u);
}

TEST(StorageReader, AHeaderWithoutATitleLineHasNoName) {
  // OpenSim 4's STOFileAdapter starts with key=value lines.
  const StorageTable t = readStorage("version=1\nOpenSimVersion=4.1\nDataType=double\nnRows=1\nnColumns=2\nendheader\ntime\tx\n0\t1\n", "p");
  EXPECT_EQ(t.name, "");
  ASSERT_EQ(t.header.size(), 5u);
  EXPECT_EQ(t.header[1], (std::pair<std::string, std::string>{"OpenSimVersion", "4.1"}));
  EXPECT_FALSE(t.in_degrees);
  EXPECT_EQ(t.at(0, 1), 1.0);
}

TEST(StorageReader, FreeTextWithAnEqualsSignAfterABlankIsANote) {
  const StorageTable t = readStorage("title\nvalues are x = y\nendheader\ntime\n1\n", "p");
  EXPECT_TRUE(t.header.empty());
  EXPECT_EQ(t.notes, std::vector<std::string>{"values are x = y"});
}

TEST(StorageReader, CorrectlyRoundedNumbers) {
  const StorageTable t = readStorage(small("0.1\t0.30000000000000004\t2.2250738585072014e-308\n"), "p");
  EXPECT_EQ(t.at(0, 0), 0.1);
  EXPECT_EQ(t.at(0, 1), 0.1 + 0.2);
  EXPECT_EQ(t.at(0, 2), 2.2250738585072014e-308);
}

TEST(StorageReader, TheFastPathGivesFromCharsDoublesBitForBit) {
  // Plain decimals take a fast path (m / 10^d, formats/src/text.hpp); the others std::from_chars. Seeded
  // random decimals of 1-20 digits with 0-24 decimals, and the path's edges, must read as from_chars reads
  // them.
  std::vector<std::string> texts = {"9007199254740992",
                                    "9007199254740993",
                                    "0.9007199254740993",
                                    "1234567890123456789",
                                    "12345678901234567890",
                                    "0.0000000000000000000001",
                                    "0.00000000000000000000001",
                                    "-0.0",
                                    "0",
                                    ".5",
                                    "5.",
                                    "-.25",
                                    "+7.5",
                                    "1e-3",
                                    "179769313486231570000000000000"};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    const int digits = 1 + static_cast<int>(rng() % 20);
    const int decimals = static_cast<int>(rng() % 25);
    std::string d = rng() % 2 ? "-" : "";
    if (decimals >= digits) d.append("0.").append(static_cast<std::size_t>(decimals - digits), '0');
    for (int k = 0; k < digits; ++k) {
      if (decimals > 0 && decimals < digits && k == digits - decimals) d += '.';
      d += static_cast<char>('0' + rng() % 10);
    }
    texts.push_back(d);
  }
  std::string rows;
  for (std::size_t i = 0; i < texts.size(); ++i) rows += std::to_string(i) + "\t" + texts[i] + "\n";
  const StorageTable t = readStorage("n\nendheader\ntime\tx\n" + rows, "p");
  ASSERT_EQ(t.rows, texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    std::string_view s = texts[i];
    if (s.starts_with('+')) s.remove_prefix(1);
    double expected = 0.0;
    std::from_chars(s.data(), s.data() + s.size(), expected);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(t.at(i, 1)), std::bit_cast<std::uint64_t>(expected)) << texts[i];
  }
}

// ---- files as labs and OpenSim's tutorials export them -------------------------------------------------

TEST(StorageReader, ReadsOpenSimsGrfFileWhoseHeaderLinesEndInTabs) {
  // The first 30 rows of opensim-models' subject01_walk_grf.mot (tests/data/README.md): every header line
  // ends in a run of 18 tabs.
  const std::string text = readFixture("opensim/subject01_walk_grf_30rows.mot");
  ASSERT_NE(text.find("endheader\t\t\t\t\t\t\t\t\t\t\t\t\t\t\t\t\t\t\n"), std::string::npos);
  const StorageTable t = readStorage(text, "ground_reactions");
  EXPECT_EQ(t.name, "subject01_walk1_grf.mot");  // the file's own title line (the file is subject01_walk_grf.mot)
  ASSERT_EQ(t.header.size(), 4u);
  EXPECT_EQ(t.header[2], (std::pair<std::string, std::string>{"nColumns", "19"}));
  EXPECT_EQ(t.header[3], (std::pair<std::string, std::string>{"inDegrees", "yes"}));
  EXPECT_TRUE(t.in_degrees);
  EXPECT_TRUE(t.notes.empty());
  ASSERT_EQ(t.columns.size(), 19u);
  EXPECT_EQ(t.columns[1], "ground_force_vx");
  EXPECT_EQ(t.columns[7], "1_ground_force_vx");
  EXPECT_EQ(t.columns[18], "1_ground_torque_z");
  EXPECT_TRUE(t.repeated_columns.empty());
  EXPECT_EQ(t.columns_line, 7u);
  ASSERT_EQ(t.rows, 30u);
  EXPECT_EQ(t.time(0), 0.0);
  EXPECT_EQ(t.at(0, 1), 101.5119767);
  EXPECT_EQ(t.at(0, 2), 745.4661142);
  EXPECT_EQ(t.at(0, 5), -0.0075);
  EXPECT_EQ(t.at(0, 18), 6.88030347);
  EXPECT_EQ(t.time(29), 0.0483);
  EXPECT_EQ(t.at(29, 9), -27.05081337);
  EXPECT_EQ(t.at(29, 17), 5.13158439);
}

TEST(StorageReader, HeaderLinesEndingInTabsAndSpaces) {
  const StorageTable t = readStorage(
      "Visual3D export\t\t\t\nversion=1 \t\nnRows=2\t\t\nnColumns=3  \ninDegrees=no\t \nsome "
      "words\t\t\nendheader\t\t\t\ntime\tx\ty\t\n0\t1\t2\t\n0.5\t3\t4\t\n",
      "p");
  EXPECT_EQ(t.name, "Visual3D export");
  ASSERT_EQ(t.header.size(), 4u);
  EXPECT_EQ(t.header[0], (std::pair<std::string, std::string>{"version", "1"}));
  EXPECT_EQ(t.header[1], (std::pair<std::string, std::string>{"nRows", "2"}));
  EXPECT_EQ(t.header[2], (std::pair<std::string, std::string>{"nColumns", "3"}));
  EXPECT_FALSE(t.in_degrees);
  EXPECT_EQ(t.notes, std::vector<std::string>{"some words"});
  EXPECT_EQ(t.columns, (std::vector<std::string>{"time", "x", "y"}));
  EXPECT_EQ(t.values, (std::vector<double>{0.0, 1.0, 2.0, 0.5, 3.0, 4.0}));
}

TEST(StorageReader, TheOlderSimmHeader) {
  // "Form (1) of a motion header" of OpenSim's documentation of .mot files, as the Gait2354 example's
  // subject01_walk1_grf.mot has it: the name, datacolumns, datarows, range, no nRows or nColumns.
  const StorageTable t = readStorage(
      "name subject01_walk1_grf.mot\ndatacolumns 4\ndatarows 3\nrange 0.000000 0.016667\nendheader\n"
      "time\tground_force_vx\tground_force_vy\tground_force_vz\n"
      "0.000000\t-2.5\t700.25\t1.0\n0.008333\t-2.75\t701.5\t1.25\n0.016667\t-3.0\t702.75\t1.5\n",
      "ground_reactions");
  EXPECT_EQ(t.name, "name subject01_walk1_grf.mot");  // the title line as it is, as OpenSim's Storage keeps it
  EXPECT_TRUE(t.header.empty());
  EXPECT_EQ(t.notes, (std::vector<std::string>{"datacolumns 4", "datarows 3", "range 0.000000 0.016667"}));
  EXPECT_FALSE(t.in_degrees);
  ASSERT_EQ(t.rows, 3u);
  EXPECT_EQ(t.columns.size(), 4u);
  EXPECT_EQ(t.at(1, 0), 0.008333);
  EXPECT_EQ(t.at(1, 2), 701.5);
  EXPECT_EQ(t.at(2, 3), 1.5);
  // The documentation's own example has version=1 too; tabs may separate the keyword and its count.
  const StorageTable u =
      readStorage("subject01_walk1_grf.mot\nversion=1\ndatacolumns\t2\t\ndatarows 1\nrange 0 0\nendheader\ntime\tx\n0\t7.5\n", "p");
  EXPECT_EQ(u.name, "subject01_walk1_grf.mot");
  EXPECT_EQ(u.notes, (std::vector<std::string>{"datacolumns\t2", "datarows 1", "range 0 0"}));
  EXPECT_EQ(u.at(0, 1), 7.5);
  // On the first line, datarows is the name (the first line is the name unless it reads key=value).
  EXPECT_EQ(readStorage("datarows 9\nendheader\ntime\n0\n", "p").name, "datarows 9");
}

TEST(StorageReader, RepeatedColumnNamesAreListedNotRefused) {
  // This file was refused ("column name "knee_angle_r" repeats column 2") before repeats were listed;
  // assembleTrial now refuses it, since it would use the column (TrialAssembly.ARepeatedColumnTheTrialUsesIsRefused).
  const StorageTable once = readStorage(small("0\t1\t2\t3\n", "time\tknee_angle_r\tx\tknee_angle_r"), "kinematics");
  ASSERT_EQ(once.repeated_columns.size(), 1u);
  EXPECT_EQ(once.repeated_columns[0].index, 3u);
  EXPECT_EQ(once.repeated_columns[0].first_index, 1u);
  EXPECT_EQ(once.repeated_columns[0].name, "knee_angle_r");
  const StorageTable t = readStorage(small("0\t1\t2\t3\t4\t5\n", "time\tknee_angle_r\tx\tknee_angle_r\tx\tknee_angle_r"), "kinematics");
  ASSERT_EQ(t.repeated_columns.size(), 3u);
  EXPECT_EQ(t.repeated_columns[0].index, 3u);
  EXPECT_EQ(t.repeated_columns[0].first_index, 1u);
  EXPECT_EQ(t.repeated_columns[0].name, "knee_angle_r");
  EXPECT_EQ(t.repeated_columns[1].index, 4u);
  EXPECT_EQ(t.repeated_columns[1].first_index, 2u);
  EXPECT_EQ(t.repeated_columns[1].name, "x");
  EXPECT_EQ(t.repeated_columns[2].index, 5u);
  EXPECT_EQ(t.repeated_columns[2].first_index, 1u);  // every repeat points at the first of its name
  EXPECT_EQ(t.columnIndex("knee_angle_r"), std::optional<std::size_t>(1));
  EXPECT_EQ(t.values, (std::vector<double>{0, 1, 2, 3, 4, 5}));
}

TEST(StorageReader, AGroundReactionTableWithTwoPlatesUnderRepeatedLabels) {
  // As a Visual3D export writes two force plates: the same nine labels once per plate.
  const std::string plate =
      "ground_force_vx\tground_force_vy\tground_force_vz\tground_force_px\tground_force_py\tground_force_pz\t"
      "ground_torque_x\tground_torque_y\tground_torque_z";
  const StorageTable t = readStorage("grf\t\t\nversion=1\t\nnRows=2\t\nnColumns=19\t\nendheader\t\t\ntime\t" + plate + "\t" + plate +
                                         "\t\n0\t1\t2\t3\t4\t5\t6\t7\t8\t9\t-1\t-2\t-3\t-4\t-5\t-6\t-7\t-8\t-9\n"
                                         "0.001\t11\t12\t13\t14\t15\t16\t17\t18\t19\t-11\t-12\t-13\t-14\t-15\t-16\t-17\t-18\t-19\n",
                                     "ground_reactions");
  ASSERT_EQ(t.columns.size(), 19u);
  ASSERT_EQ(t.repeated_columns.size(), 9u);
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_EQ(t.repeated_columns[k].index, 10 + k);
    EXPECT_EQ(t.repeated_columns[k].first_index, 1 + k);
    EXPECT_EQ(t.repeated_columns[k].name, t.columns[1 + k]);
  }
  EXPECT_EQ(t.repeated_columns[0].name, "ground_force_vx");
  EXPECT_EQ(t.repeated_columns[8].name, "ground_torque_z");
  EXPECT_EQ(t.at(0, 10), -1.0);
  EXPECT_EQ(t.at(1, 18), -19.0);
  // writeStorage still writes only unique names.
  EXPECT_THROW((void)writeStorage(t), std::invalid_argument);
}

// ---- refusals -------------------------------------------------------------------------------------------

TEST(StorageReaderErrors, WhatNamesPartLineAndColumn) {
  const std::string what =
      expectFormatError([] { readStorage(small("0\t1\t2\n0.1\t1\t2\n0.2\t3\tabc\n"), "kinetics"); }, "kinetics", 8, 3, "\"abc\" is not a number");
  EXPECT_EQ(what, "kinetics: line 8, column 3: \"abc\" is not a number");
}

TEST(StorageReaderErrors, EmptyText) {
  expectFormatError([] { readStorage("", "kinematics"); }, "kinematics", 1, 0, "empty");
  expectFormatError([] { readStorage(" \r\n\t\n", "kinematics"); }, "kinematics", 1, 0, "empty");
}

TEST(StorageReaderErrors, NoEndheader) {
  expectFormatError([] { readStorage("Coordinates\nversion=1\nnRows=2\ntime\tx\n0\t1\n", "kinematics"); }, "kinematics", 5, 0, "no endheader");
}

TEST(StorageReaderErrors, NoColumnNamesOrNoRows) {
  expectFormatError([] { readStorage("name\nendheader\n\n", "p"); }, "p", 3, 0, "no row of column names");
  expectFormatError([] { readStorage("name\nendheader\ntime\tx\n\n\n", "p"); }, "p", 4, 0, "no data rows");
}

TEST(StorageReaderErrors, FirstColumnMustBeTime) {
  expectFormatError([] { readStorage("name\nendheader\nTime\tx\n0\t1\n", "p"); }, "p", 3, 1, "\"Time\", it must be time");
}

TEST(StorageReaderErrors, NonFiniteAndOutOfRange) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "+inf"})
    expectFormatError([&] { readStorage(small(std::string("0\t1\t") + bad + "\n"), "p"); }, "p", 6, 3, "is not a finite number");
  expectFormatError([] { readStorage(small("0\t1e999\t1\n"), "p"); }, "p", 6, 2, "\"1e999\" is out of the range");
  for (const char* bad : {"1.0.0", "0x10", "1,5", "--1", "+-1", "1e", "."})
    expectFormatError([&] { readStorage(small(std::string("0\t") + bad + "\t1\n"), "p"); }, "p", 6, 2, "is not a number");
}

TEST(StorageReaderErrors, WrongValueCountOnARow) {
  expectFormatError([] { readStorage(small("0\t1\t2\n0.1\t1\n"), "kinetics"); }, "kinetics", 7, 3,
                    "the row has 2 values, the column names call for 3");
  expectFormatError([] { readStorage(small("0\t1\t2\t3\n"), "kinetics"); }, "kinetics", 6, 4, "more than the 3 values");
}

TEST(StorageReaderErrors, TimeMustIncreaseStrictly) {
  expectFormatError([] { readStorage(small("0\t1\t2\n0.5\t1\t2\n0.5\t1\t2\n"), "p"); }, "p", 8, 1,
                    "time 0.5 is not greater than the previous row's 0.5");
  expectFormatError([] { readStorage(small("0\t1\t2\n-0.1\t1\t2\n"), "p"); }, "p", 7, 1, "time -0.1 is not greater");
}

TEST(StorageReaderErrors, CountsThatDisagreeWithTheData) {
  expectFormatError([] { readStorage("Coordinates\nversion=1\nnRows=3\nnColumns=2\nendheader\ntime\tx\n0\t1\n1\t2\n", "kinematics"); }, "kinematics",
                    3, 0, "nRows=3 but the file has 2 data rows");
  expectFormatError([] { readStorage("Coordinates\nversion=1\nnRows=2\nnColumns=3\nendheader\ntime\tx\n0\t1\n1\t2\n", "kinematics"); }, "kinematics",
                    4, 0, "nColumns=3 but the row of column names (line 6) names 2 columns");
  expectFormatError([] { readStorage("n\nnRows=two\nendheader\ntime\n0\n", "p"); }, "p", 2, 0, "nRows \"two\" is not a count");
  expectFormatError([] { readStorage("n\nnRows=1\nnRows=1\nendheader\ntime\n0\n", "p"); }, "p", 3, 0, "given twice (also line 2)");
}

TEST(StorageReaderErrors, SimmCountsThatDisagreeWithTheData) {
  const std::string rows = "endheader\ntime\tx\n0\t1\n1\t2\n";
  expectFormatError([&] { readStorage("name a.mot\ndatacolumns 3\ndatarows 2\nrange 0 1\n" + rows, "ground_reactions"); }, "ground_reactions", 2, 0,
                    "datacolumns 3 but the row of column names (line 6) names 2 columns");
  expectFormatError([&] { readStorage("name a.mot\ndatacolumns 2\ndatarows 3\nrange 0 1\n" + rows, "ground_reactions"); }, "ground_reactions", 3, 0,
                    "datarows 3 but the file has 2 data rows");
  expectFormatError([&] { readStorage("name a.mot\ndatarows two\n" + rows, "p"); }, "p", 2, 0, "datarows \"two\" is not a count");
  expectFormatError([&] { readStorage("name a.mot\ndatacolumns -2\n" + rows, "p"); }, "p", 2, 0, "datacolumns \"-2\" is not a count");
  expectFormatError([&] { readStorage("name a.mot\ndatarows\n" + rows, "p"); }, "p", 2, 0, "datarows must be followed by one count");
  expectFormatError([&] { readStorage("name a.mot\ndatarows 2 3\n" + rows, "p"); }, "p", 2, 0, "datarows must be followed by one count");
  expectFormatError([&] { readStorage("name a.mot\ndatarows 2\ndatarows 2\n" + rows, "p"); }, "p", 3, 0, "datarows is given twice (also line 2)");
  // Both headers at once: each count is checked.
  expectFormatError([&] { readStorage("a\nnRows=2\ndatarows 5\n" + rows, "p"); }, "p", 3, 0, "datarows 5 but the file has 2 data rows");
  expectFormatError([&] { readStorage("a\nnColumns=2\ndatacolumns 19\n" + rows, "p"); }, "p", 3, 0, "datacolumns 19 but");
}

TEST(StorageReaderErrors, InDegreesMustBeYesOrNo) {
  expectFormatError([] { readStorage("n\ninDegrees=maybe\nendheader\ntime\n0\n", "p"); }, "p", 2, 0, "must be yes or no");
}

TEST(StorageReaderErrors, BlankLineInsideTheData) {
  expectFormatError([] { readStorage(small("0\t1\t2\n\n0.1\t1\t2\n"), "p"); }, "p", 7, 0, "blank line inside the data");
}

TEST(StorageReaderErrors, BytesInMessagesAreEscaped) {
  const std::string what = expectFormatError([] { readStorage(small(std::string("0\t\x01\xff\"\t2\n")), "p"); }, "p", 6, 2, "is not a number");
  EXPECT_NE(what.find("\"\\x01\\xff\\x22\""), std::string::npos) << what;
}

TEST(StorageReaderErrors, TooManyColumns) {
  std::string names = "time";
  for (std::size_t i = 1; i <= kMaxStorageColumns; ++i) names += "\tc" + std::to_string(i);
  expectFormatError([&] { readStorage("n\nendheader\n" + names + "\n", "p"); }, "p", 3, kMaxStorageColumns + 1, "more than 4096 columns");
}

TEST(StorageReaderErrors, TooManyRows) {
  std::string text = "n\nendheader\ntime\n";
  text.reserve(text.size() + (kMaxStorageRows + 1) * 8);
  for (std::size_t r = 0; r <= kMaxStorageRows; ++r) text += std::to_string(r) + "\n";
  expectFormatError([&] { readStorage(text, "p"); }, "p", 4 + kMaxStorageRows, 0, "more than 1000000 rows");
}

}  // namespace
}  // namespace lemmm::formats
