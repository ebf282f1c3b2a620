# One harness per reader, tests/fuzz/Fuzz<Name>.cpp, built two ways:
# - with MOMASK_FUZZ (see the top-level CMakeLists.txt): fuzz_<name>, a libFuzzer executable with
#   ASan and UBSan, run by scripts/fuzz.sh;
# - in the normal build: replay_<name> (ReplayMain.cpp), which ctest runs over the saved inputs in
#   regressions/<name>/ (the test fuzz_replay_<name>).
file(GLOB harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz*.cpp)
foreach(source ${harnesses})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "^Fuzz" "" name ${stem})
  string(TOLOWER ${name} name)
  if(MOMASK_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${source})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target replay_${name})
    add_executable(${target} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/ReplayMain.cpp)
    add_test(NAME fuzz_replay_${name} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  # The fuzz build has no ui library: the settings reader and its recent-files list are compiled into its harness (they need
  # only momask_engine's AtomicFile and nlohmann json; its header only plain ui/ headers).
  if(name STREQUAL "settings")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/ui/StudioSettings.cpp ${PROJECT_SOURCE_DIR}/ui/RecentFiles.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE momask_engine momask_warnings)
endforeach()
