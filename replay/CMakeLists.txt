# helix-replay: a recorded run republished over DDS. helix_replay reads the logger's complete record back
# (tested alone); the executable adds the DDS writers and the SimControl reader.
if(TARGET helix_dds AND TARGET logger_core)
  find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
  add_library(helix_replay STATIC src/recording.cpp)
  target_include_directories(helix_replay PUBLIC include)
  target_link_libraries(helix_replay PUBLIC logger_core helix_dds helix_common)

  add_executable(helix-replay src/main.cpp)
  target_link_libraries(helix-replay PRIVATE helix_replay helix_dds helix_common Boost::program_options)
endif()
