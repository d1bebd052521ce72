// Butterworth filters (core/src/signal.cpp) against SciPy's definition: the sections of
// scipy.signal.butter(..., output="sos", fs=fs) and sosfiltfilt's output with its default padding, from
// tests/data/signal/butterworth.json (made by make_butterworth.py with Debian 12's SciPy 1.10.1).
#include "lemmm/signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "lemmm/errors.hpp"

namespace lemmm {
namespace {

nlohmann::json fixture() {
  std::ifstream in(std::string(LEMMM_SOURCE_DIR) + "/tests/data/signal/butterworth.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

FilterBand bandOf(const std::string& b) {
  return b == "lowpass" ? FilterBand::LowPass : (b == "highpass" ? FilterBand::HighPass : FilterBand::BandPass);
}

TEST(Butterworth, SectionsAreSciPysToRounding) {
  const nlohmann::json f = fixture();
  ASSERT_EQ(f["cases"].size(), 5u);
  for (const auto& c : f["cases"]) {
    const std::vector<double> cutoff = c["cutoff_hz"].get<std::vector<double>>();
    const std::vector<SosSection> sos = butterworthSos(c["order"].get<int>(), cutoff, bandOf(c["band"]), c["fs_hz"].get<double>());
    ASSERT_EQ(sos.size(), c["sos"].size()) << c["name"];
    for (std::size_t s = 0; s < sos.size(); ++s)
      for (std::size_t i = 0; i < 6; ++i) {
        const double want = c["sos"][s][i].get<double>();
        // Coefficients agree to a few ulps: the same steps, rounded in the same order where it matters.
        EXPECT_NEAR(sos[s][i], want, 1e-13 * std::max(1.0, std::abs(want))) << c["name"] << " section " << s << " coefficient " << i;
      }
  }
}

TEST(Butterworth, ZeroLagFilteringEqualsSosfiltfiltToAPartInABillionOfThePeak) {
  const nlohmann::json f = fixture();
  for (const auto& c : f["cases"]) {
    const std::vector<double> cutoff = c["cutoff_hz"].get<std::vector<double>>();
    const std::vector<double> x = c["x"].get<std::vector<double>>(), want = c["y"].get<std::vector<double>>();
    const std::vector<SosSection> sos = butterworthSos(c["order"].get<int>(), cutoff, bandOf(c["band"]), c["fs_hz"].get<double>());
    const std::vector<double> y = sosFiltFilt(sos, x);
    ASSERT_EQ(y.size(), want.size()) << c["name"];
    double peak = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      peak = std::max(peak, std::abs(want[i]));
      worst = std::max(worst, std::abs(y[i] - want[i]));
    }
    EXPECT_LE(worst, 1e-9 * peak) << c["name"] << ": worst difference " << worst << ", peak " << peak;
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.3g", worst / peak);
    RecordProperty(c["name"].get<std::string>() + "_worst_over_peak", ratio);
  }
}

TEST(Butterworth, DefinitionsThatNeedNoSciPy) {
  // A constant passes a low-pass unchanged (unit DC gain, and filtfilt starts from the steady state).
  const std::vector<double> cutoff = {6.0};
  const std::vector<SosSection> lp = butterworthSos(4, cutoff, FilterBand::LowPass, 100.0);
  EXPECT_EQ(sosFiltFiltPadding(lp), 15u);  // 3 * (2 * 2 sections + 1)
  const std::vector<double> flat(40, 2.5);
  for (double v : sosFiltFilt(lp, flat)) EXPECT_NEAR(v, 2.5, 1e-12);
  // The cutoff is the -3 dB point: a sine at it comes out of filtfilt at |H|^2 = 1/2 of its amplitude.
  std::vector<double> sine(4000);
  for (std::size_t i = 0; i < sine.size(); ++i) sine[i] = std::sin(2 * std::numbers::pi * 6.0 * static_cast<double>(i) / 100.0);
  const std::vector<double> y = sosFiltFilt(lp, sine);
  double amp = 0.0;
  for (std::size_t i = 1000; i < 3000; ++i) amp = std::max(amp, std::abs(y[i]));
  EXPECT_NEAR(amp, 0.5, 1e-3);
  // A band-pass blocks a constant entirely.
  const std::vector<double> band = {20.0, 450.0};
  const std::vector<SosSection> bp = butterworthSos(4, band, FilterBand::BandPass, 2000.0);
  EXPECT_EQ(sosFiltFiltPadding(bp), 27u);
  for (double v : sosFiltFilt(bp, std::vector<double>(100, 1.0))) EXPECT_NEAR(v, 0.0, 1e-9);
  // Preconditions are the caller's: a cutoff at Nyquist, a signal shorter than the padding.
  const std::vector<double> nyquist = {50.0};
  EXPECT_THROW((void)butterworthSos(4, nyquist, FilterBand::LowPass, 100.0), InternalError);
  EXPECT_THROW((void)sosFiltFilt(lp, std::vector<double>(15, 0.0)), InternalError);
}

}  // namespace
}  // namespace lemmm
