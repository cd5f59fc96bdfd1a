# helix_model: the flight dynamics model. Depends on Eigen only (DESIGN.md §2): no I/O, no DDS, no libxml2.
file(GLOB helix_model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(helix_model_sources)
  add_library(helix_model STATIC ${helix_model_sources})
  target_include_directories(helix_model PUBLIC include)
  target_link_libraries(helix_model PUBLIC Eigen3::Eigen)
  # The blade-element loops are vectorized over azimuth stations with `#pragma omp simd` (no OpenMP runtime).
  # -fno-math-errno: sqrt is one instruction (the model never reads errno). -fno-trapping-math: the model
  # never enables floating-point traps, so the selects of the branchless loops may evaluate both sides;
  # without it GCC keeps branches wherever no masked instructions exist (the AVX2 clone ran 2.3x slower).
  # Neither option changes a computed value.
  target_compile_options(helix_model PRIVATE -fopenmp-simd -fno-math-errno -fno-trapping-math)
else()
  # Headers only until the first source lands (keeps the tree configurable).
  add_library(helix_model INTERFACE)
  target_include_directories(helix_model INTERFACE include)
  target_link_libraries(helix_model INTERFACE Eigen3::Eigen)
endif()
