# Helpers shared by the test areas: the child process of every multi-process test (child_process.hpp), the
# allocation counter (allocation_counter.hpp) and the first-error check of refused configurations
# (load_errors.hpp), the last two header only. Included as "../support/<file>".
find_package(Threads REQUIRED)
add_library(helix_test_child_process STATIC child_process.cpp)
target_link_libraries(helix_test_child_process PUBLIC Threads::Threads PRIVATE helix_common)
