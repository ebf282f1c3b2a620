find_package(GTest REQUIRED)
include(GoogleTest)

# Real mocap for the data-hungry tests: unpacked from ../shared/data into the build tree
# (../shared is read-only in CI). Where ../shared is absent those tests skip with a message.
set(MOMASK_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "The shared data folder (optional)")
set(MOMASK_MOCAP_DIR "")
if(EXISTS "${MOMASK_SHARED_DATA}/extract.sh")
  execute_process(COMMAND bash "${MOMASK_SHARED_DATA}/extract.sh" "${CMAKE_BINARY_DIR}/mocap"
                  RESULT_VARIABLE extract_rc OUTPUT_QUIET)
  if(extract_rc EQUAL 0)
    set(MOMASK_MOCAP_DIR "${CMAKE_BINARY_DIR}/mocap")
  else()
    message(WARNING "could not unpack ${MOMASK_SHARED_DATA}; data tests will skip")
  endif()
endif()
set(MOMASK_TEST_ENV "MOMASK_MOCAP_DIR=${MOMASK_MOCAP_DIR};MOMASK_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp")

add_library(momask_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/TestData.cpp)
target_include_directories(momask_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(momask_test_support PUBLIC GTest::gtest)

# One test executable per room; tests/<room>/*.cpp are globbed.
function(momask_test_suite room)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${room}_tests ${sources})
  target_link_libraries(${room}_tests PRIVATE ${ARGN} momask_test_support GTest::gtest_main momask_warnings)
  gtest_discover_tests(${room}_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "${MOMASK_TEST_ENV}")
endfunction()

momask_test_suite(engine momask_engine)
if(TARGET momask_model)
  momask_test_suite(model momask_model)
endif()
