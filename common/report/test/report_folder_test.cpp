// The report folder's writer and reader: numbers rounded to what they mean, a folder read back
// equal to what was written, the page and the summary the same from either, and clear errors.
#include "report_files.hpp"
#include "report_format.hpp"
#include "report_html.hpp"
#include "report_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace uavcov {
namespace {

namespace fs = std::filesystem;

// A folder of its own under the system's temporary directory, removed afterwards.
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "uavcov-report-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// Replaces the first `from` in the file with `to`.
void edit_file(const fs::path& path, const std::string& from, const std::string& to) {
  std::string text = read_file(path);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << path;
  text.replace(at, from.size(), to);
  write_text(path, text);
}

// A report with every kind of field filled, and numbers as arithmetic leaves them
// (63.69999999999999 rather than 63.7).
MissionReport hand_made_report() {
  MissionReport r;
  r.scenario = "hand-made";
  r.algorithm = "voronoi";
  r.seed = 7;
  r.duration = 60.0;
  r.dt = 0.1;
  r.runner = "distributed";
  r.camera_altitude = 20.0;
  r.camera_fov = std::acos(0.0);  // pi / 2
  r.region_width = 100.0;
  r.region_height = 80.0;
  r.observed_from = 0.30000000000000004;
  r.observed_to = 60.0;
  r.ticks_recorded = 595;
  r.ticks_missed = {40, 41, 42, 77};
  r.max_revisit = 100.3 - 36.6;  // 63.69999999999999
  r.max_claimed_revisit = 61.049999999999997;
  r.occluded_moments = 12;
  TargetReport t1;
  t1.truth = {1, 3, 0.30000000000000004, 63.69999999999999, 20.033333333333335, 41.15, 3};
  t1.occluded_ticks = 12;
  t1.claimed = {1, 2, 0.4, 61.05, 30.5, 61.05, 2};
  TargetReport t2;
  t2.truth = {2, 0, std::nullopt, 59.7, 59.7, 59.7, 1};
  t2.claimed = {2, 0, std::nullopt, 59.7, 59.7, 59.7, 1};
  r.targets = {t1, t2};
  r.uavs = {{1, 41.234567, 0.30000000000000004, 2.05, 4, 596, 59.900000000000006},
            {2, 0.0, 0.0, 60.0, 0, 12, std::nullopt}};
  r.min_separation = 3.14159;
  r.close_moments = 7;
  r.visits = {{1, 0.30000000000000004, 1.2000000000000002, {1, 2}}, {1, 30.0, 31.5, {2}}};
  r.gaps = {{1, 1.2000000000000002, 30.0, GapKind::interior},
            {2, 0.30000000000000004, 60.0, GapKind::never_seen}};
  r.paths_known = false;
  r.loss_summary = {2, 1, 1, 4.3500000000000005, 20.1, 24.450000000000003};
  r.losses = {{2, 1, 10.100000000000001, 14.450000000000001, 2, 4.35},
              {1, 2, 39.9, std::nullopt, 0, 20.1}};
  r.trajectories = {{0.30000000000000004, true, 1, Vec3(10.123456789, 20.5, 20.0), 0.7853981633974483,
                     1.0, 1, UavMode::pursuing},
                    {0.30000000000000004, false, 1, Vec3(50.0, 50.0, 1.23456789), -3.14159265, 0.2,
                     0, UavMode::idle}};
  r.topics = {{"clock", {596, 595, 0}}, {"uav_state", {1192, 1190, 3}}};
  r.counters = {{"barrier_timeouts", 3.0}, {"wall_time_s", 0.12345678}, {"worst_state_age_s", 0.2}};
  return r;
}

TEST(ReportFormat, RoundsEachKindOfNumberToWhatItMeans) {
  // GIVEN a report with numbers as arithmetic leaves them WHEN it is made as written
  const MissionReport w = as_written(hand_made_report());
  // THEN times are to 0.1 s, distances to 0.1 m, the separation to 1 cm, the CSV rows to 1 ms,
  // and counts stay counts.
  EXPECT_EQ(w.max_revisit, 63.7);
  EXPECT_EQ(w.max_claimed_revisit, 61.0);  // 61.049999... is below the half
  EXPECT_EQ(w.observed_from, 0.3);
  EXPECT_EQ(w.targets[0].truth.mean_gap, 20.0);
  EXPECT_EQ(w.uavs[0].distance, 41.2);
  EXPECT_EQ(*w.min_separation, 3.14);
  EXPECT_EQ(w.camera_fov, 1.5708);
  EXPECT_EQ(w.visits[0].end, 1.2);
  EXPECT_EQ(w.losses[0].search_time, 4.35);
  EXPECT_EQ(w.trajectories[0].position.x(), 10.1235);
  EXPECT_EQ(w.counters.at("wall_time_s"), 0.123457);  // to the microsecond
  EXPECT_EQ(w.counters.at("barrier_timeouts"), 3.0);
  // AND rounding twice changes nothing.
  EXPECT_EQ(as_written(w), w);
}

TEST(ReportFormat, JsonCarriesRoundedNumbersAndIntegerCounts) {
  const std::string json = report_json(hand_made_report());
  EXPECT_NE(json.find("\"max_revisit_s\": 63.7,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"barrier_timeouts\": 3,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"wall_time_s\": 0.123457,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"missed_tick_ranges\": [\n    [\n      40,\n      42\n    ],\n    [\n      77,\n      77\n"),
            std::string::npos)
      << json;
  EXPECT_EQ(json.find("99999"), std::string::npos) << json;
  EXPECT_EQ(json.find("00000"), std::string::npos) << json;
}

TEST(ReportReader, AFolderReadBackIsTheReportAsWritten) {
  // GIVEN a report written to a folder
  const TempFolder tmp;
  const MissionReport original = hand_made_report();
  write_report_folder(tmp.path(), original);
  // WHEN it is read back THEN every field equals the written one (the defaulted ==).
  const MissionReport back = read_report_folder(tmp.path());
  EXPECT_EQ(back, as_written(original));
  // AND the summary-only read has everything but the rows of the CSVs.
  MissionReport summary = as_written(original);
  summary.visits.clear();
  summary.gaps.clear();
  summary.losses.clear();
  summary.trajectories.clear();
  EXPECT_EQ(read_report_folder(tmp.path(), ReportContent::summary), summary);
}

TEST(ReportReader, AFolderFromBeforeTheCloseMomentsReadsAsNotCounted) {
  // GIVEN a folder written before the count of close moments was kept (no such key)
  const TempFolder tmp;
  write_report_folder(tmp.path(), hand_made_report());
  edit_file(tmp.path() / "report.json", "\"close_moments\": 7,", "");
  // WHEN it is read back THEN the count is absent, not zero, and the other fields are as written.
  const MissionReport back = read_report_folder(tmp.path());
  EXPECT_FALSE(back.close_moments.has_value());
  MissionReport expected = as_written(hand_made_report());
  expected.close_moments.reset();
  EXPECT_EQ(back, expected);
  // AND the report written again from it says so instead of claiming no close moment.
  EXPECT_NE(report_json(back).find("\"close_moments\": null"), std::string::npos);
  EXPECT_NE(report_markdown(back).find("closer than d_safe | not counted"), std::string::npos);
}

TEST(ReportReader, PageAndSummaryAreTheSameFromTheFolder) {
  // GIVEN a folder written from a report in memory
  const TempFolder tmp;
  const MissionReport original = hand_made_report();
  write_report_folder(tmp.path(), original);
  const MissionReport back = read_report_folder(tmp.path());
  // THEN the page and the end-of-run summary made from the folder are those made from memory.
  const std::string page = read_file(tmp.path() / "report.html");
  EXPECT_EQ(run_report_html(back, run_page_files(tmp.path())), page);
  EXPECT_EQ(summary_text(back), summary_text(original));
  // AND the summary says what happened, at the precision of the report.
  const std::string summary = summary_text(original);
  EXPECT_NE(summary.find("max revisit time tau = 63.7 s, smallest separation 3.14 m"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("targets lost 2, found again 1, never found 1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("the monitor missed 4 ticks"), std::string::npos) << summary;
}

TEST(ReportHtml, LinksThePlotOnlyWhenTheFolderHasIt) {
  const MissionReport r = hand_made_report();
  RunPageFiles files;
  files.data_files = {"report.json"};
  const std::string without = run_report_html(r, files);
  EXPECT_EQ(without.find("<img"), std::string::npos);
  EXPECT_NE(without.find("No plots in this folder"), std::string::npos);
  files.snapshots_plot = true;
  const std::string with = run_report_html(r, files);
  EXPECT_NE(with.find("<img src=\"snapshots.png\""), std::string::npos);
  // The target that sets tau is marked, the open loss is marked, counts print as integers.
  EXPECT_NE(with.find("<tr class=\"worst\"><td>1</td>"), std::string::npos);
  EXPECT_NE(with.find("<td>barrier_timeouts</td><td>3</td>"), std::string::npos);
  EXPECT_NE(with.find("<td>never</td>"), std::string::npos);
}

class ReportReaderErrors : public ::testing::Test {
 protected:
  void SetUp() override { write_report_folder(tmp_.path(), hand_made_report()); }

  // The message of the error that reading the folder throws.
  std::string error_of_reading() {
    try {
      read_report_folder(tmp_.path());
    } catch (const ReportReadError& e) {
      return e.what();
    }
    ADD_FAILURE() << "the folder was read without error";
    return "";
  }

  TempFolder tmp_;
};

TEST_F(ReportReaderErrors, AMissingKeyIsNamedWithItsPath) {
  edit_file(tmp_.path() / "report.json", "\"p95_gap_s\": 59.7,", "");
  const std::string e = error_of_reading();
  EXPECT_NE(e.find("report.json: no key 'targets[1].p95_gap_s'"), std::string::npos) << e;
}

TEST_F(ReportReaderErrors, AWrongTypeSaysWhatWasExpectedAndFound) {
  edit_file(tmp_.path() / "report.json", "\"ticks_recorded\": 595", "\"ticks_recorded\": 595.5");
  const std::string e = error_of_reading();
  EXPECT_NE(e.find("key 'ticks_recorded': expected an integer, found 595.5"), std::string::npos) << e;
}

TEST_F(ReportReaderErrors, AnotherSchemaIsRefused) {
  edit_file(tmp_.path() / "report.json", kReportSchema, "uavcov.report/1");
  const std::string e = error_of_reading();
  EXPECT_NE(e.find("key 'schema': expected \"uavcov.report/2\", found \"uavcov.report/1\""),
            std::string::npos)
      << e;
}

TEST_F(ReportReaderErrors, MissedTicksMustMatchTheirRanges) {
  edit_file(tmp_.path() / "report.json", "\"ticks_missed\": 4", "\"ticks_missed\": 5");
  const std::string e = error_of_reading();
  EXPECT_NE(e.find("key 'ticks_missed': expected 4 (the ticks of missed_tick_ranges), found 5"),
            std::string::npos)
      << e;
}

TEST_F(ReportReaderErrors, ABadCsvFieldIsNamedByLineAndColumn) {
  edit_file(tmp_.path() / "gaps.csv", "1,1.200,30.000", "1,1.200,thirty");
  const std::string e = error_of_reading();
  EXPECT_NE(e.find("gaps.csv line 2: column end_s: expected a number, found 'thirty'"),
            std::string::npos)
      << e;
}

TEST_F(ReportReaderErrors, AnUnknownModeListsTheKnownOnes) {
  edit_file(tmp_.path() / "trajectories.csv", "pursuing", "dancing");
  const std::string e = error_of_reading();
  EXPECT_NE(e.find("column mode: expected one of idle, pursuing, avoiding"), std::string::npos) << e;
}

TEST_F(ReportReaderErrors, AMissingFileAndBrokenJsonAreNamed) {
  fs::remove(tmp_.path() / "losses.csv");
  std::string e = error_of_reading();
  EXPECT_NE(e.find("losses.csv: cannot read"), std::string::npos) << e;
  write_text(tmp_.path() / "report.json", "{\"schema\": ");
  e = error_of_reading();
  EXPECT_NE(e.find("report.json: not JSON"), std::string::npos) << e;
}

}  // namespace
}  // namespace uavcov
