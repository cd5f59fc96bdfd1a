# common.*: units, the input-script grammar of the pilot node and helix-analyze simulate, child environments,
# numbers from text, command-line ranges, input and output files and the safe XML reader.
add_executable(common_tests units_test.cpp input_script_test.cpp environment_test.cpp text_options_test.cpp
                            output_file_test.cpp input_file_test.cpp xml_input_test.cpp)
target_link_libraries(common_tests PRIVATE helix_common helix_xml GTest::gtest_main)
gtest_discover_tests(common_tests TEST_PREFIX "common.")
