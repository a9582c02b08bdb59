# libFuzzer targets, one per parser of a user's file (scripts/fuzz.sh builds, seeds and runs them).
# Each fuzz_*.cpp is one target; fuzz_input.hpp is their shared helper.
file(GLOB ERYTHRO_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${ERYTHRO_FUZZ_SOURCES})
  get_filename_component(target ${source} NAME_WE)
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/apps ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE erythro_cli erythro_lib erythro_options)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})  # build/fuzz/<target>
endforeach()
