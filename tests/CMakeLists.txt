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

file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
add_executable(engine_tests ${ENGINE_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/TestData.cpp)
target_include_directories(engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE momask_engine GTest::gtest_main momask_warnings)
gtest_discover_tests(engine_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "MOMASK_MOCAP_DIR=${MOMASK_MOCAP_DIR};MOMASK_TEST_TMP=${CMAKE_BINARY_DIR}/test-tmp")
