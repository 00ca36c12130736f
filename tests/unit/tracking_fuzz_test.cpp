// Fuzzing the parsers and the recording reader with a fixed seed (docs/tracking.md, rejections): 100,000 random and
// mutated reports, and 100,000 lines of random and mutated recordings. Nothing may crash, hang or let a report
// through with values no Rift can send.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/diagnostics.hpp"
#include "tracking/fusion.hpp"
#include "tracking/recording.hpp"
#include "tracking/sensor_decoder.hpp"
#include "tracking_synthetic.hpp"

using namespace vrg::tracking;

namespace {

struct ReportFuzz {
  uint64_t reports = 0, accepted = 0;
  std::array<uint64_t, kRejectReasonCount> rejected{};
};

// Valid reports of a noisy motion, to mutate.
std::vector<std::vector<uint8_t>> seed_reports() {
  std::vector<std::vector<uint8_t>> out;
  const vrg::test::Motion motion = vrg::test::test_motion(2.0);
  const auto samples = vrg::test::synthesize(motion, vrg::test::ImuModel::mpu_class());
  for (SensorProtocol p : {SensorProtocol::dk1, SensorProtocol::dk2}) {
    vrg::test::RecordingPlan plan;
    plan.protocol = p;
    plan.samples_per_report = p == SensorProtocol::dk1 ? 3 : 2;
    for (const RecordedReport& r : vrg::test::make_recording(samples, plan).reports) out.push_back(r.bytes);
  }
  return out;
}

std::vector<uint8_t> fuzzed_report(std::mt19937& rng, const std::vector<std::vector<uint8_t>>& seeds) {
  std::uniform_int_distribution<int> byte(0, 255), percent(0, 99);
  std::vector<uint8_t> b;
  if (percent(rng) < 40) {
    // Random bytes of a random length, often with a sensor report's id.
    b.resize(size_t(std::uniform_int_distribution<int>(0, 80)(rng)));
    for (uint8_t& v : b) v = uint8_t(byte(rng));
    const int id = percent(rng);
    if (!b.empty() && id < 70) b[0] = id < 35 ? 1 : 11;
    if (b.size() > 1 && percent(rng) < 10) std::fill(b.begin() + 1, b.end(), 0);
    return b;
  }
  b = seeds[std::uniform_int_distribution<size_t>(0, seeds.size() - 1)(rng)];
  const int mutations = std::uniform_int_distribution<int>(1, 4)(rng);
  for (int m = 0; m < mutations; ++m) {
    const int kind = percent(rng);
    const size_t at = b.empty() ? 0 : std::uniform_int_distribution<size_t>(0, b.size() - 1)(rng);
    if (b.empty()) break;
    if (kind < 40) {
      b[at] ^= uint8_t(1u << std::uniform_int_distribution<int>(0, 7)(rng));  // a flipped bit
    } else if (kind < 60) {
      b[at] = uint8_t(byte(rng));
    } else if (kind < 70) {
      b.resize(at);  // truncated
    } else if (kind < 80) {
      b.resize(b.size() + size_t(std::uniform_int_distribution<int>(1, 8)(rng)), uint8_t(byte(rng)));
    } else if (kind < 90) {
      b[std::min<size_t>(b.size() - 1, b[0] == 1 ? 1 : 3)] = uint8_t(percent(rng) < 50 ? 0 : byte(rng));  // the count
    } else {
      for (size_t i = 2; i < std::min<size_t>(b.size(), 12); ++i) b[i] = uint8_t(byte(rng));  // the timestamp region
    }
  }
  return b;
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

ReportFuzz fuzz_reports(int count) {
  std::mt19937 rng(20261215);
  const std::vector<std::vector<uint8_t>> seeds = seed_reports();
  SensorDecoder dk1(SensorProtocol::dk1), dk2(SensorProtocol::dk2), unknown(std::nullopt);
  OrientationFilter filter;
  ReportFuzz out;
  for (int i = 0; i < count; ++i) {
    const std::vector<uint8_t> b = fuzzed_report(rng, seeds);
    for (SensorProtocol p : {SensorProtocol::dk1, SensorProtocol::dk2}) {
      const ParsedReport r = parse_sensor_report(p, b);
      if (!r.ok()) {
        REQUIRE_FALSE(r.rejection.detail.empty());
        continue;
      }
      REQUIRE(r.report->sample_count >= 1);
      REQUIRE(r.report->sample_count <= sample_slots(p));
      REQUIRE(b.size() <= 64);
    }
    REQUIRE(claimed_sample_count(b) <= 3);
    for (SensorDecoder* d : {&dk1, &dk2, &unknown}) {
      const DecodedReport r = d->decode(b);
      if (d != &dk2) continue;
      ++out.reports;
      if (!r.ok()) {
        ++out.rejected[size_t(r.rejection->reason)];
        continue;
      }
      ++out.accepted;
      for (int s = 0; s < r.sample_count; ++s) {
        const ImuSample& x = r.samples[size_t(s)];
        REQUIRE(std::isfinite(x.device_time_s));
        REQUIRE(finite(x.accel_m_s2));
        REQUIRE(glm::length(x.gyro_rad_s) < 200.0);  // 21 bits at 1e-4 rad/s
        filter.update(x);
      }
    }
  }
  for (const SensorDecoder* d : {&dk1, &dk2, &unknown}) REQUIRE(d->stats().reports == uint64_t(count));
  REQUIRE(dk2.stats().rejected_total() + out.accepted == uint64_t(count));
  const glm::dquat q = filter.orientation();
  REQUIRE(std::abs(glm::length(glm::dvec4(q.w, q.x, q.y, q.z)) - 1.0) < 1e-9);
  return out;
}

struct RecordingFuzz {
  uint64_t files = 0, lines = 0, parsed = 0, rejected = 0, errors = 0;
};

RecordingFuzz fuzz_recordings(int files, int lines_per_file) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> percent(0, 99);
  const char* alphabet = "0123456789abcdefABCDEFxg# =-\t\r";
  RecordingFuzz out;
  for (int f = 0; f < files; ++f) {
    std::string text = percent(rng) < 90 ? "# vrgraph-hid 1 vid=2833 pid=0021\n" : "";
    long long t = 1000;
    for (int l = 0; l < lines_per_file; ++l) {
      std::string line = std::to_string(t += std::uniform_int_distribution<int>(0, 2000)(rng)) + " 0b";
      for (int i = 0; i < 63; ++i) line += "0123456789abcdef"[std::uniform_int_distribution<int>(0, 15)(rng)], line += '0';
      // Mutate a few lines of each file: replaced characters, cut lines, joined lines.
      if (percent(rng) < 5) {
        const int kind = percent(rng);
        const size_t at = std::uniform_int_distribution<size_t>(0, line.size() - 1)(rng);
        if (kind < 50) line[at] = alphabet[std::uniform_int_distribution<int>(0, 30)(rng)];
        else if (kind < 75) line.resize(at);
        else line.insert(at, line.substr(0, at));
      }
      text += line + (percent(rng) < 99 ? "\n" : "");
      ++out.lines;
    }
    ++out.files;
    try {
      const Recording r = parse_recording(text, "fuzz");
      ++out.parsed;
      for (size_t i = 1; i < r.reports.size(); ++i) REQUIRE(r.reports[i].host_time_us >= r.reports[i - 1].host_time_us);
    } catch (const vrg::InputError& e) {
      ++out.rejected;
      REQUIRE(e.diagnostics().error_count() >= 1);
      REQUIRE(e.diagnostics().error_count() <= 20);
      out.errors += uint64_t(e.diagnostics().error_count());
      for (const vrg::Diagnostic& d : e.diagnostics().all()) REQUIRE(d.loc.line <= lines_per_file + 1);
    }
  }
  return out;
}

}  // namespace

TEST_CASE("100,000 random and mutated reports never crash the parsers and none gets through malformed") {
  const ReportFuzz r = fuzz_reports(100000);
  CHECK(r.reports == 100000);
  // Each class of rejection is met, and some mutated reports are still good ones.
  for (int i = 0; i < kRejectReasonCount; ++i) CHECK(r.rejected[size_t(i)] > 0);
  CHECK(r.accepted > 1000);
}

TEST_CASE("100,000 lines of random and mutated recordings are read or rejected with their errors") {
  const RecordingFuzz r = fuzz_recordings(2000, 50);
  CHECK(r.lines == 100000);
  CHECK(r.parsed > 0);
  CHECK(r.rejected > 0);
}

// Prints the counts docs/tracking.md quotes.
TEST_CASE("fuzz figures", "[.figures]") {
  const ReportFuzz r = fuzz_reports(100000);
  std::printf("reports %llu: accepted %llu", (unsigned long long)r.reports, (unsigned long long)r.accepted);
  for (int i = 0; i < kRejectReasonCount; ++i)
    std::printf(", %s %llu", reject_reason_name(RejectReason(i)), (unsigned long long)r.rejected[size_t(i)]);
  const RecordingFuzz f = fuzz_recordings(2000, 50);
  std::printf("\nrecordings %llu (%llu lines): read %llu, rejected %llu with %llu errors\n", (unsigned long long)f.files,
              (unsigned long long)f.lines, (unsigned long long)f.parsed, (unsigned long long)f.rejected,
              (unsigned long long)f.errors);
}
