# logger_node: CSV strip-chart files of VehicleState / PilotControls / SimStatus for kst2.
#   logger_core: fields, specs (+ log XML), rows, gaps, ring, run dir — no DDS calls (helix_dds is linked
#                only for the idlc-generated struct definitions in helix.h), tested without DDS traffic.
#   logger_node: the DDS node (reader thread -> ring -> writer thread).
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(LibXml2 REQUIRED)
find_package(Threads REQUIRED)

add_library(logger_core STATIC
  core/src/fields.cpp
  core/src/spec.cpp
  core/src/log_xml.cpp
  core/src/csv.cpp
  core/src/sequence.cpp
  core/src/pipeline.cpp
  core/src/run_dir.cpp
  core/src/kst_session.cpp)
target_include_directories(logger_core PUBLIC core/include)
target_link_libraries(logger_core PUBLIC helix_dds PRIVATE helix_common LibXml2::LibXml2)

add_executable(logger_node
  src/main.cpp
  src/node.cpp)
target_link_libraries(logger_node PRIVATE logger_core helix_dds helix_common Boost::program_options
                                          Threads::Threads)

# Benchmark of the writer path (rows/s of the default states file, CPU via getrusage).
if(HELIX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(logger_bench bench/logger_bench.cpp)
  target_link_libraries(logger_bench PRIVATE logger_core benchmark::benchmark)
endif()
