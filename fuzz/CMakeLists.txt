# libFuzzer targets, built only with clang and -DGAIT_FUZZ=ON:
#   fuzz_description  the model-description parser (gaitgen::parse_description, then derive)
#   fuzz_gait_csv     the gait CSV reader (gait::load_gait_csv, then extract_cycle)
# The parser/reader sources are compiled into each target with -fsanitize=fuzzer,address,undefined
# so they carry coverage instrumentation. Seeds: fuzz/corpus/<name>/. scripts/fuzz.sh builds and
# runs both without CMake; here:  ./build-fuzz/fuzz/fuzz_gait_csv -max_total_time=60 <corpus copy>
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GAIT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(GAIT_FUZZ_FLAGS -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_executable(fuzz_description fuzz_description.cpp
  ${CMAKE_SOURCE_DIR}/generator/description.cpp ${CMAKE_SOURCE_DIR}/generator/derivation.cpp
  ${CMAKE_SOURCE_DIR}/generator/cse.cpp)
target_include_directories(fuzz_description PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/generator)
target_link_libraries(fuzz_description PRIVATE PkgConfig::GINAC yaml-cpp)
target_compile_definitions(fuzz_description PRIVATE GAIT_FUZZ_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")

add_executable(fuzz_gait_csv fuzz_gait_csv.cpp
  ${CMAKE_SOURCE_DIR}/runtime/signals/gait_data.cpp ${CMAKE_SOURCE_DIR}/runtime/signals/csv_table.cpp
  ${CMAKE_SOURCE_DIR}/runtime/support/parameters.cpp ${CMAKE_SOURCE_DIR}/runtime/support/shared_files.cpp)
target_include_directories(fuzz_gait_csv PRIVATE ${CMAKE_SOURCE_DIR})
target_include_directories(fuzz_gait_csv SYSTEM PRIVATE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(fuzz_gait_csv PRIVATE yaml-cpp Eigen3::Eigen)

foreach(t fuzz_description fuzz_gait_csv)
  target_compile_options(${t} PRIVATE ${GAIT_FUZZ_FLAGS})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
