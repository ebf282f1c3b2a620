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
# Where the tests find things (TestData.h): compiled in, because gtest_discover_tests passes only the
# first entry of a list-valued ENVIRONMENT property. The environment variables of the same names
# override them. Khronos' glTF validator: scripts/gltf-validate.js on the npm package that
# scripts/setup.sh installs into build/tools.
set(MOMASK_TEST_LOCATIONS
    MOMASK_MOCAP_DIR_DEFAULT="${MOMASK_MOCAP_DIR}" MOMASK_TEST_TMP_DEFAULT="${CMAKE_BINARY_DIR}/test-tmp"
    MOMASK_ASSETS_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/assets"
    MOMASK_GLTF_VALIDATOR_DEFAULT="${PROJECT_SOURCE_DIR}/scripts/gltf-validate.js"
    MOMASK_NODE_MODULES_DEFAULT="${CMAKE_BINARY_DIR}/tools/node_modules")

# Shared fixtures: scratch folders, the mocap location, synthetic motions made in code.
set(TEST_SUPPORT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/TestData.cpp ${CMAKE_CURRENT_SOURCE_DIR}/engine/SyntheticMotion.cpp)
add_library(momask_test_support STATIC ${TEST_SUPPORT_SOURCES})
target_include_directories(momask_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(momask_test_support PUBLIC GTest::gtest momask_engine)
target_compile_definitions(momask_test_support PRIVATE ${MOMASK_TEST_LOCATIONS})

# One test executable per room; tests/<room>/*.cpp are globbed.
function(momask_test_suite room)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  list(REMOVE_ITEM sources ${TEST_SUPPORT_SOURCES})
  if(NOT sources)
    return()
  endif()
  add_executable(${room}_tests ${sources})
  target_link_libraries(${room}_tests PRIVATE ${ARGN} momask_test_support GTest::gtest_main momask_warnings)
  gtest_discover_tests(${room}_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

momask_test_suite(engine momask_engine)
add_subdirectory(fuzz)   # replay_<name>: the fuzz harnesses over their saved regression inputs
if(TARGET momask_model)
  momask_test_suite(model momask_model)
  # Nearly every model test includes libtorch. They share momask_model's precompiled <torch/torch.h>
  # instead of each parsing it again, and are compiled 8 files to a unit, so that libtorch's inline
  # code is instantiated and optimised once per unit instead of once per file.
  target_precompile_headers(model_tests REUSE_FROM momask_model)
  set_target_properties(model_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # Starts ranks as processes (POSIX spawn and sockets): a unit of its own.
  set_source_files_properties(model/DataParallelTest.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

# The executables, driven as a user would: the CLI's exit codes and messages, the app under Xvfb.
if(TARGET momask-studio)
  momask_test_suite(app momask_ui)
  if(TARGET app_tests)
    target_compile_definitions(app_tests PRIVATE MOMASK_STUDIO_EXE="$<TARGET_FILE:momask-studio>"
                                                 MOMASK_CLI_EXE="$<TARGET_FILE:momask>")
    add_dependencies(app_tests momask-studio momask)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(STB_TESTS REQUIRED IMPORTED_TARGET stb)
    target_link_libraries(app_tests PRIVATE PkgConfig::STB_TESTS)
    set(OpenGL_GL_PREFERENCE GLVND)
    find_package(OpenGL REQUIRED COMPONENTS EGL)   # HeadlessGl: StudioApp in-process without a display
    target_link_libraries(app_tests PRIVATE OpenGL::EGL)
    pkg_check_modules(DBUS_TESTS REQUIRED IMPORTED_TARGET dbus-1)   # FileChooserTest's stand-in desktop portal
    target_link_libraries(app_tests PRIVATE PkgConfig::DBUS_TESTS)
  endif()
  add_test(NAME Install.APrefixHasAWorkingCliAndApp
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install-test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR})
endif()
