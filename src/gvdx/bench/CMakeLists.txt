find_package(Threads REQUIRED)
# runs.db (bench_db.cpp): SQLite from Debian's libsqlite3-dev. An installed gvdx::io links the
# plain library name, so that consumers need no SQLite CMake target of their own.
find_package(SQLite3 REQUIRED)
target_sources(gvdx_bench PRIVATE exploration_run.cpp run_record.cpp soak.cpp benchmark.cpp bench_report.cpp team_report.cpp bench_html.cpp team_methods.cpp planning.cpp
                               statistics.cpp
                               shard.cpp bench_shard.cpp bench_merge.cpp soak_shard.cpp bench_db.cpp
                               reference_tour.cpp)
target_link_libraries(gvdx_bench PUBLIC Threads::Threads
                      PRIVATE $<BUILD_INTERFACE:SQLite::SQLite3> $<INSTALL_INTERFACE:sqlite3>)
