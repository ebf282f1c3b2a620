# One libFuzzer executable per reader (fuzz_<name>), each from tests/fuzz/Fuzz<Name>.cpp; built only
# with MOMASK_FUZZ (see the top-level CMakeLists.txt) and run by scripts/fuzz.sh.
file(GLOB harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz*.cpp)
foreach(source ${harnesses})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "^Fuzz" "" name ${stem})
  string(TOLOWER ${name} name)
  add_executable(fuzz_${name} ${source})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE momask_engine momask_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# The fuzz build has no ui library: the settings reader is compiled into its harness (it needs only
# momask_engine's AtomicFile and nlohmann json; its header only plain ui/ headers).
if(TARGET fuzz_settings)
  target_sources(fuzz_settings PRIVATE ${PROJECT_SOURCE_DIR}/ui/StudioSettings.cpp)
endif()
