// logger_core without DDS: field table, file specs and log XML, rows, sequence tracking, ring, pipeline,
// run directories and the kst command.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <csignal>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "helix/logger/kst_session.hpp"
#include "helix/logger/pipeline.hpp"
#include "helix/logger/run_dir.hpp"
#include "process.hpp"

namespace helix::logger {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/logger_core_test.XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string error_of(const auto& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(LoggerFields, TablesMatchTheIdlFieldCounts) {
  // helix.idl: VehicleState 39 fields, PilotControls 8, SimStatus 16 of which last_error (char[]) is not numeric,
  // plus the 8 of its InputHealth group, 3 of its SnapshotStatus group (last_path is text), 5 of GroundStatus
  // and 3 of SystemsStatus.
  EXPECT_EQ(fields_of(Topic::VehicleState).size(), 39u);
  EXPECT_EQ(fields_of(Topic::PilotControls).size(), 8u);
  EXPECT_EQ(fields_of(Topic::SimStatus).size(), 34u);
}

TEST(LoggerFields, AccessorsReadTheirOwnField) {
  helix_VehicleState s{};
  s.q_radps = 0.25;
  s.frame = 1234;
  s.power_w = -7.5;
  const auto cols = resolve_columns(Topic::VehicleState, {"q_radps", "frame", "power_w"});
  EXPECT_EQ(cols[0]->get(&s), 0.25);
  EXPECT_EQ(cols[1]->get(&s), 1234.0);
  EXPECT_EQ(cols[2]->get(&s), -7.5);
  EXPECT_EQ(cols[0]->unit, "rad/s");
  helix_SimStatus st{};
  st.state = helix_SIM_ADVANCE;
  st.pilot_alive = true;
  EXPECT_EQ(resolve_columns(Topic::SimStatus, {"state"})[0]->get(&st), 1.0);
  EXPECT_EQ(resolve_columns(Topic::SimStatus, {"pilot_alive"})[0]->get(&st), 1.0);
}

TEST(LoggerFields, UnknownColumnListsEveryValidName) {
  const std::string e = error_of([] { resolve_columns(Topic::PilotControls, {"collective", "throttle"}); });
  EXPECT_EQ(e, "unknown column 'throttle' for PilotControls; valid columns: vehicle_id, source_id, sample, "
               "sim_time_s, collective, lateral_cyclic, longitudinal_cyclic, pedal");
  EXPECT_NE(error_of([] { resolve_columns(Topic::VehicleState, {"u_mps", "u_mps"}); }).find("listed twice"),
            std::string::npos);
  // The time column is implicit and never repeated.
  EXPECT_EQ(resolve_columns(Topic::VehicleState, {"sim_time_s", "u_mps"}).size(), 1u);
}

TEST(LoggerSpec, ParsesFileSpecAndTopicCaseInsensitively) {
  const FileSpec s = parse_file_spec("rates.csv:vehiclestate:p_radps,q_radps,r_radps");
  EXPECT_EQ(s.name, "rates.csv");
  EXPECT_EQ(s.topic, Topic::VehicleState);
  ASSERT_EQ(s.columns.size(), 3u);
  EXPECT_EQ(s.columns[2]->name, "r_radps");
}

TEST(LoggerSpec, DefaultSetIsThePapersPlusStatusAndTheCompleteRecord) {
  const auto specs = default_specs();
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(specs[0].name, "pilot_ctrls.csv");
  EXPECT_EQ(specs[0].columns.size(), 4u);  // kst2 -x 1 -y 2 -y 3 -y 4 -y 5
  EXPECT_EQ(specs[1].name, "states.csv");
  // The paper's 20, then airspeed, altitude, height above ground, rotor speed, engine power, on the ground.
  ASSERT_EQ(specs[1].columns.size(), 26u);
  EXPECT_EQ(specs[1].columns[19]->name, "power_w");
  EXPECT_EQ(specs[1].columns[20]->name, "airspeed_mps");
  EXPECT_EQ(specs[1].columns[21]->name, "altitude_m");
  EXPECT_EQ(specs[1].columns[22]->name, "height_agl_m");
  EXPECT_EQ(specs[1].columns[23]->name, "rotor_speed_radps");
  EXPECT_EQ(specs[1].columns[24]->name, "engine_power_w");
  EXPECT_EQ(specs[1].columns[25]->name, "on_ground");
  EXPECT_EQ(specs[2].name, "sim_status.csv");
  EXPECT_EQ(specs[2].topic, Topic::SimStatus);
  EXPECT_EQ(specs[2].columns.size(), fields_of(Topic::SimStatus).size() - 1);
  // The complete record (every field but the time column, which is column 1), without strip charts.
  EXPECT_EQ(specs[3].name, "vehicle_state_full.csv");
  EXPECT_EQ(specs[3].columns.size(), fields_of(Topic::VehicleState).size() - 1);
  EXPECT_FALSE(specs[3].strip_chart);
  EXPECT_EQ(specs[4].name, "pilot_controls_full.csv");
  EXPECT_EQ(specs[4].columns.size(), fields_of(Topic::PilotControls).size() - 1);
  EXPECT_TRUE(specs[0].strip_chart && specs[1].strip_chart && specs[2].strip_chart);
}

// A value read back from its row is the value written, bit for bit, through every field's setter.
TEST(LoggerFields, SettersWriteBackWhatTheRowHolds) {
  helix_VehicleState s{};
  s.frame = 123456789012ULL;
  s.q_radps = -0.1234567890123456789;
  s.rotor_speed_radps = 27.0;
  helix_VehicleState back{};
  for (const Field& f : fields_of(Topic::VehicleState)) f.set(&back, f.get(&s));
  EXPECT_EQ(std::memcmp(&s, &back, sizeof s), 0);
  helix_SimStatus st{};
  st.state = helix_SIM_ADVANCE;
  st.pilot_alive = true;
  st.snapshots.saved = 3;
  st.ground.last_event = helix_GROUND_LIFTOFF;
  st.systems.brake = 0.5;
  helix_SimStatus st_back{};
  for (const Field& f : fields_of(Topic::SimStatus)) f.set(&st_back, f.get(&st));
  EXPECT_EQ(st_back.state, helix_SIM_ADVANCE);
  EXPECT_TRUE(st_back.pilot_alive);
  EXPECT_EQ(st_back.snapshots.saved, 3u);
  EXPECT_EQ(st_back.ground.last_event, helix_GROUND_LIFTOFF);
  EXPECT_EQ(st_back.systems.brake, 0.5);
}

// The kst2 session: the CSV by its path, every column a vector with its name, one panel per column with
// "name (unit)" in kst's label syntax, the last N rows.
TEST(LoggerKst, SessionLabelsEveryPanelAndReadsTheLastRows) {
  const FileSpec s = default_specs()[1];
  const std::string x = kst_session("/r/states.csv", s, 2000);
  EXPECT_EQ(x.rfind("<?xml", 0), 0u);
  EXPECT_NE(x.find("<kst version=\"2.0\">"), std::string::npos);
  EXPECT_NE(x.find("file=\"/r/states.csv\""), std::string::npos);
  EXPECT_NE(x.find("field=\"Column 27\" start=\"-1\" count=\"2000\""), std::string::npos);
  EXPECT_EQ(x.find("Column 28"), std::string::npos);
  EXPECT_NE(x.find("overridetext=\"u\\_mps (m/s)\""), std::string::npos);
  EXPECT_NE(x.find("overridetext=\"height\\_agl\\_m (m)\""), std::string::npos);
  EXPECT_NE(x.find("overridetext=\"sim\\_time\\_s (s)\""), std::string::npos);
  EXPECT_NE(x.find("<relation tag=\"height_agl_m (C23)\"/>"), std::string::npos);
  EXPECT_EQ(kst_label_text("a_b^c[d]\\"), "a\\_b\\^c\\[d\\]\\\\");
  EXPECT_EQ(kst_session_path("/r", s), "/r/states.kst");
  // Two columns of panels, eight per view: the 23rd panel is the 7th of the third view, left column (x = 0);
  // the 26 panels fill four views.
  EXPECT_NE(x.find("name=\"height_agl_m\">\n        <position x=\"0\""), std::string::npos);
  EXPECT_NE(x.find("<view name=\"states-4\""), std::string::npos);
  EXPECT_EQ(x.find("<view name=\"states-5\""), std::string::npos);
  EXPECT_NE(kst_session("/r/p.csv", default_specs()[0], 2000).find("<view name=\"pilot_ctrls\""), std::string::npos);
}

TEST(LoggerSpec, LogXmlReadsFilesAndReportsEachErrorWithItsLine) {
  TempDir dir;
  const std::string good = dir.path + "/good.xml";
  std::ofstream(good) << "<log>\n  <file name=\"a.csv\" topic=\"VehicleState\">\n    <column name=\"u_mps\"/>\n"
                         "    <column name=\"w_mps\"/>\n  </file>\n  <file name=\"b.csv\" topic=\"SimStatus\">\n"
                         "    <column name=\"overruns\"/>\n  </file>\n</log>\n";
  const auto specs = load_log_xml(good);
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].columns[1]->name, "w_mps");
  EXPECT_EQ(specs[1].topic, Topic::SimStatus);

  const std::string bad = dir.path + "/bad.xml";
  std::ofstream(bad) << "<log>\n  <file name=\"a.csv\" topic=\"VehicleState\">\n    <column name=\"u_kt\"/>\n"
                        "    <column name=\"w_mps\"/>\n  </file>\n  <file name=\"b/c.csv\" topic=\"Nope\"/>\n</log>\n";
  const std::string e = error_of([&] { load_log_xml(bad); });
  EXPECT_NE(e.find(bad + ":3: column: unknown column 'u_kt' for VehicleState; valid columns:"), std::string::npos) << e;
  EXPECT_NE(e.find(bad + ":6: file: name: file name 'b/c.csv' must not contain '/'"), std::string::npos) << e;
  EXPECT_NE(e.find(bad + ":6: file: topic: unknown topic 'Nope'"), std::string::npos) << e;

  const std::string broken = dir.path + "/broken.xml";
  std::ofstream(broken) << "<log>\n<file name=\"a.csv\"\n</log>\n";
  EXPECT_EQ(error_of([&] { load_log_xml(broken); }).rfind(broken + ":", 0), 0u);
  EXPECT_EQ(error_of([&] { load_log_xml(broken); }).find('\n'), std::string::npos);
  // A missing file or a directory: the system's reason, one line.
  EXPECT_EQ(error_of([&] { load_log_xml(dir.path + "/none.xml"); }),
            dir.path + "/none.xml: cannot open the file: No such file or directory");
  EXPECT_EQ(error_of([&] { load_log_xml(dir.path); }), dir.path + ": not a regular file");
}

TEST(LoggerSpec, ExampleLogFilesLoadAndTheDefaultOneIsTheDefaultSet) {
  for (const auto& entry : fs::directory_iterator(std::string(HELIX_SOURCE_DIR) + "/config")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("log_", 0) == 0 && entry.path().extension() == ".xml") {
      EXPECT_EQ(error_of([&] { load_log_xml(entry.path().string()); }), "") << name;
    }
  }
  const auto xml = load_log_xml(std::string(HELIX_SOURCE_DIR) + "/config/log_default.xml");
  const auto def = default_specs();
  ASSERT_EQ(xml.size(), def.size());
  for (std::size_t i = 0; i < def.size(); ++i) {
    EXPECT_EQ(xml[i].name, def[i].name);
    EXPECT_EQ(xml[i].topic, def[i].topic);
    EXPECT_EQ(xml[i].columns, def[i].columns);
  }
}

TEST(LoggerCsv, RowRoundTripsEveryNumberExactly) {
  helix_VehicleState s{};
  s.sim_time_s = 12.345;
  s.u_mps = 1.0 / 3.0;
  s.psi_rad = -3.0e-300;
  s.power_w = 1.5e6;
  const auto cols = resolve_columns(Topic::VehicleState, {"u_mps", "psi_rad", "power_w"});
  char buf[kMaxRowChars];
  const std::string row(buf, format_row(buf, Topic::VehicleState, &s, cols));
  ASSERT_EQ(row.back(), '\n');
  std::vector<double> cells;
  ASSERT_TRUE(test::parse_row(row.substr(0, row.size() - 1), cells)) << row;
  EXPECT_EQ(cells, (std::vector<double>{12.345, 1.0 / 3.0, -3.0e-300, 1.5e6}));
}

TEST(LoggerCsv, LongestRowFitsTheBuffer) {
  // Every field of the largest topic at the longest shortest-form double.
  helix_VehicleState s{};
  std::vector<const Field*> all;
  for (const Field& f : fields_of(Topic::VehicleState))
    if (f.name != "sim_time_s") all.push_back(&f);
  double* p = &s.sim_time_s;
  for (double* q = p; q != &s.power_w + 1; ++q) *q = -2.2250738585072014e-308;
  char buf[kMaxRowChars];
  EXPECT_LT(format_row(buf, Topic::VehicleState, &s, all), kMaxRowChars);
}

TEST(LoggerCsv, RowFileWritesOnlyWholeRowsAcrossBufferBoundaries) {
  TempDir dir;
  const auto cols = resolve_columns(Topic::VehicleState, {"frame"});
  {
    RowFile f(dir.path + "/x.csv", 1);  // smallest buffer: a write every few rows
    helix_VehicleState s{};
    for (int i = 0; i < 5000; ++i) {
      s.frame = static_cast<std::uint64_t>(i);
      ASSERT_TRUE(f.append(Topic::VehicleState, &s, cols));
    }
    ASSERT_TRUE(f.flush());
    EXPECT_EQ(f.rows(), 5000);
    EXPECT_EQ(f.rows_lost(), 0);
  }
  bool complete = false;
  const auto lines = test::read_lines(dir.path + "/x.csv", &complete);
  EXPECT_TRUE(complete);
  ASSERT_EQ(lines.size(), 5000u);
  EXPECT_EQ(lines[4999], "0, 4999");
  EXPECT_NE(error_of([&] { RowFile again(dir.path + "/x.csv"); }).find("File exists"), std::string::npos);
}

// A disk that fills up in the middle of a write: RLIMIT_FSIZE makes write(2) stop at the limit (a short
// write inside a row) and fail afterwards, as a full file system does. The file must end on a whole row,
// every row that reached it must be whole and in order, and every other row is counted as lost.
TEST(LoggerCsv, FullDiskCutsThePartialRowAndCountsTheLostRows) {
  TempDir dir;
  const std::string path = dir.path + "/full.csv";
  constexpr int kRows = 2000;
  constexpr rlim_t kFileLimit = 10'000;  // bytes: a few hundred rows, not a multiple of a row
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Child: the writes beyond the limit fail with EFBIG instead of killing it with SIGXFSZ.
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{kFileLimit, kFileLimit};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(10);
    const auto cols = resolve_columns(Topic::VehicleState, {"frame", "u_mps"});
    RowFile f(path, 4096, 0);  // retry at once: every flush tries the disk again
    helix_VehicleState s{};
    for (int i = 1; i <= kRows; ++i) {
      s.frame = static_cast<std::uint64_t>(i);
      s.u_mps = i / 8.0;
      f.append(Topic::VehicleState, &s, cols);
    }
    f.close_out();
    if (!f.failing() || f.error().find("too large") == std::string::npos) _exit(11);
    if (f.rows() + f.rows_lost() != kRows || f.rows() == 0 || f.rows_lost() == 0) _exit(12);
    if (f.write_errors() == 0) _exit(13);
    std::FILE* out = std::fopen((path + ".rows").c_str(), "w");
    std::fprintf(out, "%lld %lld\n", f.rows(), f.rows_lost());
    std::fclose(out);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << "10: setrlimit, 11: no error seen, 12: rows do not add up, 13: no failed write";
  long long on_disk = 0, lost = 0;
  std::ifstream(path + ".rows") >> on_disk >> lost;
  bool complete = false;
  const auto lines = test::read_lines(path, &complete);
  EXPECT_TRUE(complete) << "the file ends inside a row";
  EXPECT_LE(fs::file_size(path), kFileLimit);
  ASSERT_EQ(static_cast<long long>(lines.size()), on_disk);
  EXPECT_EQ(on_disk + lost, kRows);
  std::vector<double> cells;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_TRUE(test::parse_row(lines[i], cells)) << lines[i];
    ASSERT_EQ(cells.size(), 3u) << lines[i];
    EXPECT_EQ(cells[1], static_cast<double>(i + 1));
    EXPECT_EQ(cells[2], (i + 1) / 8.0);
  }
  std::printf("file limit %llu bytes: %lld whole rows on disk, %lld counted as lost\n",
              static_cast<unsigned long long>(kFileLimit), on_disk, lost);
}

// Liveliness notes say what happened to the writer: joined, died or stalled (its lease ran out: not alive),
// left (deleted); a not-alive writer forgotten later is not reported again.
TEST(LoggerPipeline, LivelinessNotesSayJoinedDiedOrLeft) {
  TempDir dir;
  Ring ring(64);
  Intake intake(ring, 3);
  intake.note(Topic::VehicleState, {1, 0, 0, 1, 0});  // alive, not alive, lost, regained, stalled
  intake.note(Topic::VehicleState, {0, 1, 1, 0, 1});
  intake.note(Topic::VehicleState, {0, 0, 0, 0, 0});  // the dead writer forgotten
  intake.note(Topic::PilotControls, {1, 1, 0, 1, 0});  // a second pilot while a first one is not alive
  intake.note(Topic::PilotControls, {0, 1, 1, 0, 0});  // the live one left, the dead one is still known
  std::FILE* report = std::tmpfile();
  Sink sink(dir.path, {parse_file_spec("s.csv:VehicleState:frame")}, std::chrono::seconds(0), report);
  sink.drain(ring);
  sink.finish();
  std::rewind(report);
  std::vector<std::string> said;
  char line[256] = {};
  while (std::fgets(line, sizeof line, report) != nullptr) said.emplace_back(line);
  std::fclose(report);
  const std::vector<std::string> expected = {
      "logger_node: VehicleState writer joined: 1 alive, 0 not alive\n",
      "logger_node: VehicleState writer died or stalled: 0 alive, 1 not alive\n",
      "logger_node: PilotControls writer joined: 1 alive, 1 not alive\n",
      "logger_node: PilotControls writer left: 0 alive, 1 not alive\n"};
  ASSERT_GE(said.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(said[i], expected[i]) << i;
  EXPECT_EQ(intake.writers_died(), 1u);
  EXPECT_EQ(intake.writers_left(), 1u);
}

// Only the vehicle's first VehicleState writer is logged; a second one is reported once and counted.
TEST(LoggerPipeline, SecondVehicleStateWriterIsNotLogged) {
  TempDir dir;
  Ring ring(64);
  Intake intake(ring, 3);
  helix_VehicleState real{}, fake{};
  real.vehicle_id = fake.vehicle_id = 3;
  fake.altitude_m = -12345.0;
  const auto now = std::chrono::steady_clock::now();
  for (std::uint64_t f = 1; f <= 10; ++f) {
    real.frame = f;
    intake.offer(real, 101, now);
    fake.frame = 1000 + f;
    intake.offer(fake, 202, now);
  }
  EXPECT_EQ(intake.foreign_states(), 10u);
  std::FILE* report = std::tmpfile();
  Sink sink(dir.path, {parse_file_spec("s.csv:VehicleState:frame,altitude_m")}, std::chrono::seconds(0), report);
  sink.drain(ring);
  sink.finish();
  const auto lines = test::read_lines(dir.path + "/s.csv");
  ASSERT_EQ(lines.size(), 10u);
  for (const std::string& line : lines) EXPECT_EQ(line.find("-12345"), std::string::npos) << line;
  std::rewind(report);
  char line[256] = {};
  ASSERT_NE(std::fgets(line, sizeof line, report), nullptr);
  EXPECT_NE(std::string(line).find("a second VehicleState writer publishes this vehicle"), std::string::npos) << line;
  EXPECT_EQ(std::fgets(line, sizeof line, report), nullptr) << "reported once: " << line;
  std::fclose(report);
  // The first writer silent for the hand-over time: the second one becomes the source (an FDM restarted).
  fake.frame = 5000;
  intake.offer(fake, 202, now + std::chrono::seconds(2));
  EXPECT_EQ(intake.foreign_states(), 10u);
}

TEST(LoggerSequence, ClassifiesGapsDuplicatesBackwardAndSourceChanges) {
  SequenceTracker t;
  using Kind = SequenceEvent::Kind;
  EXPECT_EQ(t.observe(1200).kind, Kind::First);
  EXPECT_EQ(t.observe(1201).kind, Kind::InOrder);
  const SequenceEvent gap = t.observe(1212);
  EXPECT_EQ(describe(gap, "frames"), "gap: frames 1202..1211 missing (10)");
  EXPECT_EQ(t.observe(1212).kind, Kind::Duplicate);
  EXPECT_FALSE(t.observe(1212).keep());
  EXPECT_EQ(t.observe(1213).kind, Kind::InOrder);
  EXPECT_EQ(t.observe(5).kind, Kind::Backward);  // a reset: counting follows it
  EXPECT_EQ(t.observe(6).kind, Kind::InOrder);
  EXPECT_EQ(t.observe(100, 2).kind, Kind::SourceChange);
  EXPECT_EQ(t.observe(101, 2).kind, Kind::InOrder);
  const SequenceTotals& n = t.totals();
  EXPECT_EQ(n.received, 10u);
  EXPECT_EQ(n.gaps, 1u);
  EXPECT_EQ(n.missing, 10u);
  EXPECT_EQ(n.duplicates, 2u);
  EXPECT_EQ(n.backward, 1u);
  EXPECT_EQ(n.source_changes, 1u);
}

TEST(LoggerRing, RefusesWhenFullAndKeepsOrderAcrossWrap) {
  SpscRing<int> ring(5);  // rounded up to 8
  ASSERT_EQ(ring.capacity(), 8u);
  int out = 0;
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 8; ++i) ASSERT_TRUE(ring.push(round * 10 + i));
    EXPECT_FALSE(ring.push(99));
    for (int i = 0; i < 8; ++i) {
      ASSERT_TRUE(ring.pop(out));
      EXPECT_EQ(out, round * 10 + i);
    }
    EXPECT_FALSE(ring.pop(out));
  }
}

TEST(LoggerPipeline, FullRingCountsDropsAndGapsTravelWithTheSamples) {
  TempDir dir;
  Ring ring(8);
  Intake intake(ring, 3);
  helix_VehicleState s{};
  s.vehicle_id = 3;
  for (std::uint64_t f : {1, 2, 5}) {  // 3..4 missing: one event slot + three samples
    s.frame = f;
    intake.offer(s);
  }
  s.vehicle_id = 4;  // another vehicle: ignored
  intake.offer(s);
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_EQ(intake.other_vehicles(), 1u);
  s.vehicle_id = 3;
  for (std::uint64_t f = 6; f < 12; ++f) {
    s.frame = f;
    intake.offer(s);
  }
  EXPECT_EQ(intake.dropped(), 2u);  // 8 slots: 4 + 4 fit, two refused

  std::FILE* report = std::tmpfile();
  Sink sink(dir.path, {parse_file_spec("s.csv:VehicleState:frame")}, std::chrono::seconds(0), report);
  EXPECT_EQ(sink.drain(ring), 8u);
  EXPECT_EQ(sink.stats()[0].rows, 7);
  std::rewind(report);
  char line[256] = {};
  ASSERT_NE(std::fgets(line, sizeof line, report), nullptr);
  EXPECT_STREQ(line, "logger_node: gap: frames 3..4 missing (2)\n");
  std::fclose(report);
  EXPECT_EQ(test::slurp(dir.path + "/s.csv.columns"), "1 sim_time_s [s]\n2 frame [-]\n");
}

TEST(LoggerPipeline, HeldFrameIsOneDuplicateReportAndOneRow) {
  // While the FDM holds it republishes its frame every period: one row, one report line when it advances.
  TempDir dir;
  Ring ring(64);
  Intake intake(ring, 1);
  helix_VehicleState s{};
  s.vehicle_id = 1;
  for (std::uint64_t f : {1, 2, 2, 2, 2, 3}) {
    s.frame = f;
    intake.offer(s);
  }
  std::FILE* report = std::tmpfile();
  Sink sink(dir.path, {parse_file_spec("s.csv:VehicleState:frame")}, std::chrono::seconds(0), report);
  sink.drain(ring);
  sink.finish();
  EXPECT_EQ(sink.stats()[0].rows, 3);
  EXPECT_EQ(intake.frames().duplicates, 3u);
  std::rewind(report);
  char line[256] = {};
  ASSERT_NE(std::fgets(line, sizeof line, report), nullptr);
  EXPECT_STREQ(line, "logger_node: duplicate: frames 2 received 3 more times (not written)\n");
  EXPECT_EQ(std::fgets(line, sizeof line, report), nullptr);
  std::fclose(report);
}

TEST(LoggerPipeline, HeldReplayIsOneDuplicateReportPerTopic) {
  // A replay that holds republishes its last VehicleState and its last PilotControls, interleaved: one line
  // for each topic's run, not one per sample.
  TempDir dir;
  Ring ring(64);
  Intake intake(ring, 1);
  helix_VehicleState s{};
  s.vehicle_id = 1;
  helix_PilotControls c{};
  c.vehicle_id = 1;
  c.source_id = 1;
  for (int k = 0; k < 5; ++k) {
    s.frame = 1000;
    c.sample = 99;
    intake.offer(s);
    intake.offer(c);
  }
  std::FILE* report = std::tmpfile();
  Sink sink(dir.path, {parse_file_spec("s.csv:VehicleState:frame"), parse_file_spec("c.csv:PilotControls:collective")},
            std::chrono::seconds(0), report);
  sink.drain(ring);
  sink.finish();
  EXPECT_EQ(sink.stats()[0].rows, 1);
  EXPECT_EQ(sink.stats()[1].rows, 1);
  std::rewind(report);
  std::vector<std::string> lines;
  char line[256] = {};
  while (std::fgets(line, sizeof line, report) != nullptr) lines.emplace_back(line);
  std::fclose(report);
  EXPECT_EQ(lines, (std::vector<std::string>{
                       "logger_node: duplicate: frames 1000 received 4 more times (not written)\n",
                       "logger_node: duplicate: PilotControls samples 99 received 4 more times (not written)\n"}));
}

TEST(LoggerPipeline, OptionalHeaderLineNamesEveryColumnWithItsUnit) {
  TempDir dir;
  Ring ring(8);
  Intake intake(ring, 1);
  helix_VehicleState s{};
  s.vehicle_id = 1;
  s.frame = 7;
  intake.offer(s);
  {
    Sink sink(dir.path, {parse_file_spec("s.csv:VehicleState:frame,u_mps")}, std::chrono::seconds(0), stderr, true);
    sink.drain(ring);
    sink.finish();
    EXPECT_EQ(sink.stats()[0].rows, 1);
  }
  EXPECT_EQ(test::slurp(dir.path + "/s.csv"), "# sim_time_s [s], frame [-], u_mps [m/s]\n0, 7, 0\n");
}

TEST(LoggerRunDir, NewDirectoryPerRunAndLatestLinkFollows) {
  TempDir dir;
  const std::string out = dir.path + "/runs";
  const std::time_t when = 1'800'000'000;
  const std::string a = make_run_dir(out, when);
  const std::string b = make_run_dir(out, when);
  EXPECT_EQ(b, a + "-1");
  update_latest(out, a);
  update_latest(out, b);
  EXPECT_EQ(fs::read_symlink(out + "/latest").string(), fs::path(b).filename().string());
  // A real directory called latest is never replaced.
  fs::remove(out + "/latest");
  fs::create_directories(out + "/latest/x");
  EXPECT_NE(error_of([&] { update_latest(out, a); }).find("latest"), std::string::npos);
}

TEST(LoggerRunDir, KstCommandHasASlidingWindowAndEveryColumn) {
  const FileSpec s = default_specs()[0];
  EXPECT_EQ(kst_command("runs/x/pilot_ctrls.csv", s, 2000),
            "kst2 runs/x/pilot_ctrls.csv -n 2000 -x 1 -y 2 -y 3 -y 4 -y 5");
}

}  // namespace
}  // namespace helix::logger
