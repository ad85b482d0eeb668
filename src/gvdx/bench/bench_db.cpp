#include "gvdx/bench/bench_db.h"

#include <sqlite3.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <stdexcept>

namespace gvdx {
namespace {

// The tables as ompl_benchmark_statistics.py creates them; runs and progress get one column per
// metric below (OMPL adds a column per property of its log with ALTER TABLE).
constexpr const char* kSchema = R"(PRAGMA foreign_keys = ON;
CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
  totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128),
  hostname VARCHAR(1024), cpuinfo TEXT, date DATETIME, seed INTEGER, setup TEXT);
CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT,
  name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT,
  PRIMARY KEY (name, value));
CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
  trial INTEGER, seed INTEGER, start_x REAL, start_y REAL, start_yaw REAL,
  status ENUM, solved BOOLEAN, time REAL, path_m REAL, coverage REAL, known_coverage REAL,
  t90_s REAL, t95_s REAL, t99_s REAL, decisions INTEGER, goals_failed INTEGER,
  collisions INTEGER, wall_s REAL, error TEXT,
  FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
  FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE progress (runid INTEGER, time REAL, coverage REAL, entropy_bits REAL, path_m REAL,
  PRIMARY KEY (runid, time), FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
)";

// One open database; every call checks SQLite's answer and throws naming the file.
class Db {
 public:
  explicit Db(const std::string& path) : path_(path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) fail("cannot open");
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  void exec(const char* sql) {
    if (sqlite3_exec(db_, sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(sql);
  }
  sqlite3_stmt* prepare(const char* sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK) fail(sql);
    return s;
  }
  // Runs a prepared insert once and resets it for the next row.
  void step(sqlite3_stmt* s) {
    if (sqlite3_step(s) != SQLITE_DONE) fail(sqlite3_sql(s));
    sqlite3_reset(s);
    sqlite3_clear_bindings(s);
  }
  sqlite3_int64 lastId() const { return sqlite3_last_insert_rowid(db_); }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": " + what + ": " + sqlite3_errmsg(db_));
  }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

// A prepared statement, finalized when it goes out of scope.
struct Statement {
  sqlite3_stmt* s;
  ~Statement() { sqlite3_finalize(s); }
};

void bindText(sqlite3_stmt* s, int i, const std::string& text) {
  sqlite3_bind_text(s, i, text.c_str(), int(text.size()), SQLITE_TRANSIENT);
}

void bindOptional(sqlite3_stmt* s, int i, const std::optional<double>& v) {
  if (v)
    sqlite3_bind_double(s, i, *v);
  else
    sqlite3_bind_null(s, i);
}

int terminationValue(const std::string& termination) {
  for (std::size_t i = 0; i < std::size(kTerminationEnum); ++i)
    if (termination == kTerminationEnum[i]) return int(i);
  return int(std::size(kTerminationEnum)) - 1;  // anything else is an error row
}

// A map's experiment row: the bench's identity, the map, and its runs' total wall time.
void insertExperiment(Db& db, const BenchResults& r, const BenchMap& map) {
  Statement st{
      db.prepare("INSERT INTO experiments (name, totaltime, timelimit, memorylimit, "
                 "runcount, version, hostname, cpuinfo, date, seed, setup) "
                 "VALUES (?,?,?,?,?,?,?,?,?,?,?)")};
  double total_s = 0.0;
  for (const BenchRun& run : r.runs) total_s += run.map == map.name ? run.wall_s : 0.0;
  const nlohmann::json& h = r.header;
  nlohmann::json setup = {{"map", map.map_file},
                          {"size_m", {map.width_m, map.height_m}},
                          {"load_error", map.load_error},
                          {"command", h.value("command", "")},
                          {"config_hash", h.value("config_hash", "")}};
  bindText(st.s, 1, map.name);
  sqlite3_bind_double(st.s, 2, total_s);
  sqlite3_bind_double(st.s, 3, h.at("config").at("sim").value("max_time_s", 0.0));
  sqlite3_bind_double(st.s, 4, 0.0);  // the bench sets no memory limit
  sqlite3_bind_int(st.s, 5, r.options.trials);
  bindText(st.s, 6, "gvdx " + h.value("gvdx_version", "") + " " + h.value("git_revision", ""));
  bindText(st.s, 7, h.value("host", ""));
  bindText(st.s, 8, h.value("compiler", ""));
  bindText(st.s, 9, h.value("date_utc", ""));
  sqlite3_bind_int64(st.s, 10, sqlite3_int64(r.options.seed));
  bindText(st.s, 11, setup.dump());
  db.step(st.s);
}

void insertRun(Db& db, sqlite3_stmt* s, sqlite3_int64 experiment, sqlite3_int64 planner,
               const BenchRun& run) {
  sqlite3_bind_int64(s, 1, experiment);
  sqlite3_bind_int64(s, 2, planner);
  sqlite3_bind_int(s, 3, run.trial);
  sqlite3_bind_int64(s, 4, sqlite3_int64(run.seed));
  if (run.start) {
    sqlite3_bind_double(s, 5, run.start->x);
    sqlite3_bind_double(s, 6, run.start->y);
    sqlite3_bind_double(s, 7, run.start->yaw);
  }
  sqlite3_bind_int(s, 8, terminationValue(run.termination));
  sqlite3_bind_int(s, 9, run.termination == "finished");
  bindText(s, 21, run.error);
  if (!run.ok()) return db.step(s);  // an error row has no metrics
  sqlite3_bind_double(s, 10, run.time_s);
  sqlite3_bind_double(s, 11, run.path_m);
  sqlite3_bind_double(s, 12, run.coverage);
  sqlite3_bind_double(s, 13, run.known_coverage);
  bindOptional(s, 14, run.t90_s);
  bindOptional(s, 15, run.t95_s);
  bindOptional(s, 16, run.t99_s);
  sqlite3_bind_int(s, 17, run.decisions);
  sqlite3_bind_int(s, 18, run.goals_failed);
  sqlite3_bind_int(s, 19, run.collisions);
  sqlite3_bind_double(s, 20, run.wall_s);
  db.step(s);
}

// v as curves.csv prints it (run_record.cpp's curvesCsv) and a reader parses it back: a merge
// and a resumed bench have only curves.csv, so a fresh run's database holds the same numbers.
double asPrinted(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return std::strtod(text, nullptr);
}

void insertProgress(Db& db, sqlite3_stmt* s, sqlite3_int64 run_id, const BenchRun& run) {
  double last_t = -1.0;
  for (const CurveSample& c : run.curves) {
    const double t = asPrinted("%.3f", c.t_s);
    if (t <= last_t) continue;  // (runid, time) is the key: one sample per time
    last_t = t;
    sqlite3_bind_int64(s, 1, run_id);
    sqlite3_bind_double(s, 2, t);
    sqlite3_bind_double(s, 3, asPrinted("%.6f", c.coverage));
    sqlite3_bind_double(s, 4, asPrinted("%.1f", c.entropy_bits));
    sqlite3_bind_double(s, 5, asPrinted("%.3f", c.path_m));
    db.step(s);
  }
}

void fill(Db& db, const BenchResults& r) {
  db.exec(kSchema);
  db.exec("BEGIN");
  {
    Statement e{db.prepare("INSERT INTO enums (name, value, description) VALUES (?,?,?)")};
    for (std::size_t i = 0; i < std::size(kTerminationEnum); ++i) {
      bindText(e.s, 1, "status");
      sqlite3_bind_int(e.s, 2, int(i));
      bindText(e.s, 3, kTerminationEnum[i]);
      db.step(e.s);
    }
  }
  std::vector<sqlite3_int64> experiments, planners;
  for (const BenchMap& m : r.maps) {
    insertExperiment(db, r, m);
    experiments.push_back(db.lastId());
  }
  Statement p{db.prepare("INSERT INTO plannerConfigs (name, settings) VALUES (?,?)")};
  for (const std::string& method : r.methods) {
    bindText(p.s, 1, method);
    bindText(p.s, 2, nlohmann::json{{"method", method}, {"config", r.header.at("config")}}.dump());
    db.step(p.s);
    planners.push_back(db.lastId());
  }
  Statement run{db.prepare(
      "INSERT INTO runs (experimentid, plannerid, trial, seed, start_x, start_y, start_yaw, "
      "status, solved, time, path_m, coverage, known_coverage, t90_s, t95_s, t99_s, decisions, "
      "goals_failed, collisions, wall_s, error) VALUES "
      "(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)")};
  Statement progress{db.prepare(
      "INSERT INTO progress (runid, time, coverage, entropy_bits, path_m) VALUES (?,?,?,?,?)")};
  for (const BenchRun& b : r.runs) {
    std::size_t m = 0, k = 0;
    while (m < r.maps.size() && r.maps[m].name != b.map) ++m;
    while (k < r.methods.size() && r.methods[k] != b.method) ++k;
    insertRun(db, run.s, experiments.at(m), planners.at(k), b);
    insertProgress(db, progress.s, db.lastId(), b);
  }
  db.exec("COMMIT");
}

}  // namespace

void writeBenchDatabase(const BenchResults& results, const std::string& path) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  std::filesystem::remove(tmp, ec);  // a database left by a run that was killed
  {
    Db db(tmp);
    fill(db, results);
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot write the file: " + ec.message());
}

}  // namespace gvdx
