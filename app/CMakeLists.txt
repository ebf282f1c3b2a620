# The two executables. Thin: parse, wire, run.
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(momask ${CLI_SOURCES})
target_include_directories(momask SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(momask PRIVATE momask_engine momask_warnings)
if(TARGET momask_model)
  target_link_libraries(momask PRIVATE momask_model)
  target_precompile_headers(momask REUSE_FROM momask_model)   # 7 commands include libtorch: parsed once
endif()

if(MOMASK_BUILD_APP)
  find_package(glfw3 3.3 REQUIRED)
  file(GLOB STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp)
  add_executable(momask-studio ${STUDIO_SOURCES})
  target_include_directories(momask-studio SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
  target_link_libraries(momask-studio PRIVATE momask_ui glfw momask_warnings)
endif()

# `cmake --install build --prefix P`: P/bin/momask and P/bin/momask-studio, P/lib/momask_spm.so
# (engine/model/spm), P/share/momask/ (the shipped models, character, prompts and configs, found
# there by engine/util/AssetPaths.h), the desktop entry and its icon.
install(TARGETS momask RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION share/momask)
if(MOMASK_BUILD_APP)
  install(TARGETS momask-studio RUNTIME DESTINATION bin)
  install(FILES studio/momask-studio.desktop DESTINATION share/applications)
  install(FILES studio/momask-studio.svg DESTINATION share/icons/hicolor/scalable/apps)
endif()
